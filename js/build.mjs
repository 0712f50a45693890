// Builds rotorlab's figure widget into the Voila template's static folder (committed, so that
// installing rotorlab needs no Node.js): `npm ci && npm run build`, from this folder.
//
// An ES module with code splitting: the entry (widget + plotly.js core + 2-D traces) and a
// chunk with the 3-D scatter that only a figure with a 3-D trace imports. Chunk names carry a
// content hash; the server adds the entry's hash to its URL, so browsers may cache all of it
// for good. The esbuild settings (aliases, the GLSL and environment plugins, defines) are the
// ones plotly.js builds its own bundles with. The build does not depend on where the clone
// lives (CI rebuilds it and requires the committed files).
import { mkdirSync, readFileSync, rmSync, writeFileSync } from "node:fs";
import path from "node:path";
import { fileURLToPath } from "node:url";
import * as esbuild from "esbuild";
import { environmentPlugin } from "esbuild-plugin-environment";
import { glsl } from "esbuild-plugin-glsl";

const here = path.dirname(fileURLToPath(import.meta.url));
const outdir = path.join(here, "..", "rotorlab", "templates", "voila", "templates", "rotorlab", "static", "figure");
const plotlyVersion = JSON.parse(readFileSync(path.join(here, "node_modules", "plotly.js", "package.json"))).version;

// plotly.js requires maplibre's stylesheet (83 kB) when a map trace registers, which none of
// ours is; a bundler includes it anyway. It is the one stylesheet plotly.js imports (plotly's
// own styles are JavaScript), so no CSS loader is needed once it is left out.
const withoutMapStyles = {
  name: "without-map-styles",
  setup(build) {
    build.onResolve({ filter: /maplibre-gl\.css$/ }, () => ({ path: "maplibre-gl.css", namespace: "empty" }));
    build.onLoad({ filter: /.*/, namespace: "empty" }, () => ({ contents: "", loader: "js" }));
  },
};

// The apps work offline: no address of a server on the internet ships in the bundle. plotly.js's
// configuration has two as defaults: the topojson folder of geo charts (none of ours) and
// the "send to Chart Studio" target (a modebar button that is off). Both become harmless
// local values; the build fails if plotly.js stops having them, so an upgrade is looked at.
const OFFLINE_DEFAULTS = [
  ["'https://cdn.plot.ly/un/'", "'topojson/'"],
  ["'https://cloud.plotly.com/newchart'", "''"],
  ["cdn.plot.ly", "a topojson server"], // the same default, named in its description
];
const offlineDefaults = {
  name: "offline-defaults",
  setup(build) {
    build.onLoad({ filter: /plot_api[\\/]plot_config\.js$/ }, (args) => {
      let contents = readFileSync(args.path, "utf8");
      for (const [online, local] of OFFLINE_DEFAULTS) {
        if (!contents.includes(online)) throw new Error(`plot_config.js no longer has ${online}`);
        contents = contents.replaceAll(online, local);
      }
      return { contents, loader: "js" };
    });
  },
};

rmSync(outdir, { recursive: true, force: true });
mkdirSync(outdir, { recursive: true });
const result = await esbuild.build({
  // paths relative to this folder: the output must not depend on where the clone lives
  absWorkingDir: here,
  entryPoints: { "figure-widget": "src/figure-widget.js" },
  bundle: true,
  format: "esm",
  splitting: true,
  outdir: path.relative(here, outdir),
  chunkNames: "[name]-[hash]",
  minify: process.env.MINIFY !== "0",
  legalComments: "none",
  banner: { js: `/* rotorlab figure widget; plotly.js v${plotlyVersion} (MIT, Plotly, Inc.), trace types: scatter bar barpolar heatmap scatterpolar table; scatter3d in a chunk */` },
  plugins: [withoutMapStyles, offlineDefaults, glsl({ minify: true }), environmentPlugin({ NODE_DEBUG: false })],
  alias: { regl: "@plotly/regl", stream: "stream-browserify" },
  define: { global: "window", "define.amd": "false" },
  target: "es2020",
  metafile: true,
  logLevel: "info",
});
writeFileSync(path.join(outdir, "VERSION"), `plotly.js ${plotlyVersion}\n`);

// The page asks for the entry and the chunk it imports while Voila's own scripts load (the
// widget manager would ask for them only once it creates the first figure, ~1.5 s later, and
// the chunk only after the entry was parsed). The entry's URL is Voila's versioned static URL,
// the very one the kernels' loader imports (rotorlab.cli.figure_bundle_url).
const entry = Object.entries(result.metafile.outputs).find(([, out]) => out.entryPoint);
const eager = entry[1].imports.filter((imp) => imp.kind === "import-statement").map((imp) => path.basename(imp.path));
const links = [
  `<link rel="modulepreload" href="{{ resources.include_url('static/figure/figure-widget.js') }}">`,
  ...eager.map((name) => `<link rel="modulepreload" href="{{ resources.base_url }}voila/templates/rotorlab/static/figure/${name}">`),
];
writeFileSync(
  path.join(outdir, "..", "..", "figure_preload.html.j2"),
  `{#- written by js/build.mjs: the figure widget's modules, fetched early -#}\n${links.join("\n")}\n`,
);
const sizes = Object.entries(result.metafile.outputs).map(([file, out]) => `${path.basename(file)} ${out.bytes}`);
console.log(sizes.join("\n"));
