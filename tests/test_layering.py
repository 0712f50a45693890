"""The architecture's layers, enforced: nothing below plotting imports plotly or ipywidgets,
the computational layers never import the layers below them, and importing rotorlab stays
light (no plotly, ipywidgets or numba at import)."""

import ast
import subprocess
import sys
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parent.parent / "rotorlab"
GUI = {"plotly", "ipywidgets", "IPython", "anywidget"}
# a layer may import only from layers above it (architecture.md)
FORBIDDEN = {
    "bearing": {"rotor", "linear", "sim", "signal", "plotting", "ui"},
    "rotor": {"linear", "sim", "signal", "plotting", "ui"},
    "linear": {"sim", "signal", "plotting", "ui"},
    "plotting": {"ui"},
}


def imported_modules(path: Path):
    tree = ast.parse(path.read_text(encoding="utf-8"))
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for alias in node.names:
                yield alias.name, 0
        elif isinstance(node, ast.ImportFrom):
            yield node.module or "", node.level


def layer_of(path: Path) -> str:
    rel = path.relative_to(PACKAGE).parts
    return rel[0] if len(rel) > 1 else ""


def resolve(path: Path, module: str, level: int) -> str:
    """The absolute module a (possibly relative) import names, as 'rotorlab.x.y'."""
    if level == 0:
        return module
    base = list(path.relative_to(PACKAGE.parent).with_suffix("").parts)[:-level]
    return ".".join(base + ([module] if module else []))


SOURCES = sorted(PACKAGE.rglob("*.py"))


@pytest.mark.parametrize("path", SOURCES, ids=lambda p: str(p.relative_to(PACKAGE)))
def test_layers(path):
    layer = layer_of(path)
    for module, level in imported_modules(path):
        absolute = resolve(path, module, level)
        top = absolute.split(".")[0]
        if layer not in ("plotting", "ui") and path.name != "cli.py":
            assert top not in GUI, f"{path.name} imports {absolute}: GUI code below plotting"
        if layer == "plotting":
            assert top != "ipywidgets", f"{path.name} imports ipywidgets: widgets belong in ui"
        if absolute.startswith("rotorlab."):
            target = absolute.split(".")[1]
            assert target not in FORBIDDEN.get(layer, set()), (
                f"{path.relative_to(PACKAGE)} imports {absolute}: layer {layer!r} may not use "
                f"layer {target!r}")


def test_import_is_light_and_has_no_side_effects(tmp_path):
    code = (
        "import sys, time; t = time.perf_counter(); import rotorlab; "
        "dt = time.perf_counter() - t; "
        "heavy = sorted(m for m in ('plotly', 'ipywidgets', 'numba', 'IPython') "
        "if m in sys.modules); print(dt); print(heavy)"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         cwd=tmp_path, check=True)
    lines = out.stdout.split("\n")
    assert lines[1] == "[]", f"import rotorlab loaded {lines[1]}"
    assert not list(tmp_path.iterdir()), "import rotorlab wrote files into the working folder"


CLOSED_FORM_APPS = ("HertzContactApp", "BearingKinematicsApp", "JeffcottApp",
                    "LoadDistributionApp", "GyroscopicApp", "SupportModelsApp")


def test_closed_form_apps_leave_numba_and_the_signal_layer_unimported(tmp_path):
    # Every page view is a kernel (~200 MB, a few of them warm and waiting): the apps that
    # draw closed-form results must not load what only the simulation apps need — numba
    # (~70 MB) and the signal layer with scipy.signal (~26 MB, 0.5 s); rotorlab.ui and
    # rotorlab.plotting import their modules on first use for this.
    code = (
        "import sys; from rotorlab import ui; "
        f"[getattr(ui, name)() for name in {CLOSED_FORM_APPS!r}]; "
        "print(sorted(m for m in ('numba', 'scipy.signal', 'rotorlab.signal', 'rotorlab.sim') "
        "if m in sys.modules))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         cwd=tmp_path, check=True)
    assert out.stdout.strip().splitlines()[-1] == "[]"


def test_import_rotorlab_loads_no_layer_until_a_name_is_used(tmp_path):
    # the console script and the app server are modules of the package: `rotorlab serve`
    # waited ~0.9 s for numpy and scipy before it could start the server
    code = (
        "import sys, rotorlab; print(sorted(m for m in ('numpy', 'scipy', 'rotorlab.bearing') "
        "if m in sys.modules)); import rotorlab.bearing.kinematics; "
        "print(callable(rotorlab.bearing), rotorlab.bearing('6206').label()); "
        "print(rotorlab.campbell.__module__, rotorlab.simulate_bearing.__name__)"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         cwd=tmp_path, check=True).stdout.splitlines()
    assert out[0] == "[]"
    # `rotorlab.bearing` stays the catalogue function once the subpackage is imported
    assert out[1] == "True 6206"
    assert out[2] == "rotorlab.linear.campbell simulate_bearing"
