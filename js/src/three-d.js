// The lazily loaded chunk: the 3-D scatter trace (WebGL), for the gyroscopic app's mode shape.
import scatter3d from "plotly.js/lib/scatter3d";

export default scatter3d;
