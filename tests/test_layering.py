"""The architecture's layers, enforced: nothing below plotting imports plotly or ipywidgets,
every module imports only the layers above it (docs/architecture.md), plotting and ui use no
private name of another layer, ui does no linear algebra of its own, and importing rotorlab
stays light (no plotly, ipywidgets or numba at import)."""

import ast
import subprocess
import sys
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parent.parent / "rotorlab"
GUI = {"plotly", "ipywidgets", "IPython", "anywidget"}
#: docs/architecture.md: bearing → rotor → linear | sim → signal → plotting → ui, the
#: canonical models (examples, and the thesis rig) between the analyses and the layers that
#: only read results
LAYERS = ("bearing", "rotor", "linear", "sim", "signal", "ema", "plotting", "ui")
#: the course's exercises and their reference answers: computed with any analysis layer
#: and model, drawn by none (notebooks show them); nothing in the package uses the course
COURSE = "course"
#: the package's own foundation at the top level: used by every layer, using none
FOUNDATION = ("units", "_validate", "_blas", "_dsp", "_lazy", "materials")
#: the entry points that put the layers together: the curated re-exports of ``rotorlab``
#: (lazy, by name), the console script and the app server; they may import any layer
ENTRY_POINTS = ("__init__", "cli", "_server")
_BELOW_EXAMPLES = {"signal", "ema", "plotting", "ui"}
#: the canonical models: textbook rotors (examples) and the thesis rig (rig), independent of
#: each other
MODELS = {"examples", "rig"}
_ENTRY = set(ENTRY_POINTS)
# a layer may import only from layers above it (docs/architecture.md); linear and sim sit side by
# side (both analyse the rotor model), so neither imports the other
_NO_COURSE = {COURSE}
FORBIDDEN = {
    **{name: set(LAYERS) | MODELS | _ENTRY | _NO_COURSE for name in FOUNDATION},
    "bearing": {"rotor", "linear", "sim", "signal", "ema", "plotting", "ui"} | MODELS | _ENTRY
               | _NO_COURSE,
    "rotor": {"linear", "sim", "signal", "ema", "plotting", "ui"} | MODELS | _ENTRY
             | _NO_COURSE,
    "linear": {"sim", "signal", "ema", "plotting", "ui"} | MODELS | _ENTRY | _NO_COURSE,
    "sim": {"linear", "signal", "ema", "plotting", "ui"} | MODELS | _ENTRY | _NO_COURSE,
    **{name: _BELOW_EXAMPLES | (MODELS - {name}) | _ENTRY | _NO_COURSE for name in MODELS},
    "signal": {"ema", "plotting", "ui"} | _ENTRY | _NO_COURSE,
    # the virtual modal test: a linear model's response, the processing of its records
    "ema": {"sim", "plotting", "ui"} | _ENTRY | _NO_COURSE,
    "plotting": {"ui"} | _ENTRY | _NO_COURSE,
    "ui": _ENTRY | _NO_COURSE,
    COURSE: {"plotting", "ui"} | _ENTRY,
    **{name: _NO_COURSE for name in ENTRY_POINTS},
}


def imported_modules(path: Path):
    """(module, level) of every import in ``path``; ``from pkg import name`` yields
    ``pkg.name`` too, since the name may be a module (``from .. import examples``)."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for alias in node.names:
                yield alias.name, 0
        elif isinstance(node, ast.ImportFrom):
            yield node.module or "", node.level
            for alias in node.names:
                yield ".".join(filter(None, (node.module, alias.name))), node.level


def layer_of(path: Path) -> str:
    """The subpackage of a module inside one, else the top-level module's own name."""
    rel = path.relative_to(PACKAGE).parts
    return rel[0] if len(rel) > 1 else path.stem


def resolve(path: Path, module: str, level: int) -> str:
    """The absolute module a (possibly relative) import names, as 'rotorlab.x.y'."""
    if level == 0:
        return module
    base = list(path.relative_to(PACKAGE.parent).with_suffix("").parts)[:-level]
    return ".".join(base + ([module] if module else []))


SOURCES = sorted(PACKAGE.rglob("*.py"))
_IDS = {"ids": lambda p: str(p.relative_to(PACKAGE))}


def test_every_module_belongs_to_a_layer():
    # a new subpackage or top-level module must be given its place in FORBIDDEN
    assert {layer_of(p) for p in SOURCES} <= set(FORBIDDEN)


@pytest.mark.parametrize("path", SOURCES, **_IDS)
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
            assert target not in FORBIDDEN[layer], (
                f"{path.relative_to(PACKAGE)} imports {absolute}: layer {layer!r} may not use "
                f"layer {target!r}")


def test_the_rows_follow_the_architecture():
    # each layer is forbidden every layer below it and none itself, so the table cannot
    # drift from the picture
    order = {name: i for i, name in enumerate(("bearing", "rotor", "linear", "signal", "ema",
                                                "plotting", "ui"))}
    order["sim"] = order["linear"]
    for upper, i in order.items():
        below = {lower for lower, j in order.items() if j > i}
        assert below <= FORBIDDEN[upper], upper
        assert upper not in FORBIDDEN[upper]
    assert "sim" in FORBIDDEN["linear"] and "linear" in FORBIDDEN["sim"]
    # the canonical models are built from the model layers and the analyses
    for layer in ("bearing", "rotor", "linear", "sim"):
        assert MODELS <= FORBIDDEN[layer], layer


#: the top-level helper modules every layer shares (argument checks, BLAS threads, the
#: anti-aliasing filter, lazy exports): private to the package, public to its layers
SHARED_PRIVATE = {"rotorlab._validate", "rotorlab._blas", "rotorlab._dsp", "rotorlab._lazy"}


def private_imports(path: Path, source: str) -> list[str]:
    """Each name or module with a leading underscore that ``source`` (the text of the module
    at ``path``) imports from another subpackage of rotorlab, as 'rotorlab.x._y'."""
    layer = layer_of(path)
    found = []
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.ImportFrom):
            base = resolve(path, node.module or "", node.level)
            names = [".".join(filter(None, (base, alias.name))) for alias in node.names]
        elif isinstance(node, ast.Import):
            names = [alias.name for alias in node.names]
        else:
            continue
        for full in names:
            parts = full.split(".")
            if parts[0] != "rotorlab" or len(parts) < 2 or parts[1] == layer:
                continue
            if any(full == shared or full.startswith(shared + ".") for shared in SHARED_PRIVATE):
                continue
            if any(part.startswith("_") for part in parts[1:]):
                found.append(full)
    return found


PRESENTATION = [p for p in SOURCES if layer_of(p) in ("plotting", "ui")]


@pytest.mark.parametrize("path", PRESENTATION, **_IDS)
def test_plotting_and_ui_use_no_private_name_of_another_layer(path):
    # a private name (_critical_speeds, sim._kernels, ...) may change under its layer at any
    # time: what plotting and ui need from a layer is part of its public interface
    found = private_imports(path, path.read_text(encoding="utf-8"))
    assert not found, f"{path.relative_to(PACKAGE)} imports the private {found}"


def test_the_private_name_check_can_fail():
    source = ("from ..linear.campbell import _critical_speeds, CampbellResult\n"
              "from ..sim import _kernels\nimport rotorlab.linear._common\n"
              "from .. import _validate\nfrom .theme import _private\n")
    found = private_imports(PACKAGE / "plotting" / "probe.py", source)
    assert found == ["rotorlab.linear.campbell._critical_speeds", "rotorlab.sim._kernels",
                     "rotorlab.linear._common"]


#: what "linear algebra" means here: the numpy and scipy linear-algebra namespaces
LINALG_MODULES = ("numpy.linalg", "scipy.linalg", "scipy.sparse.linalg")


def linear_algebra_uses(source: str) -> list[str]:
    """Each import of a linear-algebra module and each ``<anything>.linalg`` attribute in
    ``source`` (``np.linalg.svd``, ``numpy.linalg.norm``, ``sla.eigh`` after ``import
    scipy.linalg as sla``), as text with its line."""
    found = []
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Import):
            found += [f"{node.lineno}: import {a.name}" for a in node.names
                      if a.name.startswith(LINALG_MODULES)]
        elif isinstance(node, ast.ImportFrom):
            module = node.module or ""
            if module.startswith(LINALG_MODULES) or any(
                    f"{module}.{a.name}".startswith(LINALG_MODULES) for a in node.names):
                found.append(f"{node.lineno}: from {module} import "
                             + ", ".join(a.name for a in node.names))
        elif isinstance(node, ast.Attribute) and node.attr == "linalg":
            found.append(f"{node.lineno}: {ast.unparse(node)}")
    return found


UI = [p for p in SOURCES if layer_of(p) == "ui"]


@pytest.mark.parametrize("path", UI, **_IDS)
def test_ui_does_no_linear_algebra_of_its_own(path):
    # ui turns controls into calls of the library and results into figures and text; a
    # decomposition there is an analysis the library lacks (and that no test of it checks)
    uses = linear_algebra_uses(path.read_text(encoding="utf-8"))
    assert not uses, f"{path.relative_to(PACKAGE)} does linear algebra: {uses}"


def test_the_linear_algebra_check_can_fail():
    source = ("import numpy as np\nimport scipy.linalg as sla\nfrom numpy import linalg\n"
              "from scipy.linalg import eigh\nu = np.linalg.svd(a)\n")
    assert [u.split(":")[0] for u in linear_algebra_uses(source)] == ["2", "3", "4", "5"]
    assert linear_algebra_uses("import numpy as np\nx = np.dot(a, b)\n") == []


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
