"""Every public callable of the layers documents its parameters and its result (numpydoc).

Checked: every function and class in the ``__all__`` of rotorlab.bearing, rotor, linear, sim,
signal, plotting and ui (the lazy tables of plotting and ui included), and every public
method of those classes (defined in rotorlab; an inherited one is checked once, where it is
defined). Properties are attributes: a one-line docstring, no sections.

* ``Parameters``: required when the callable takes parameters other than self/cls. For a
  class these are its constructor's, documented in the class docstring or in ``__init__``'s;
  a dataclass or a named tuple, whose constructor takes its fields, may document them as
  ``Attributes`` (the house style of result objects) instead.
* ``Returns``: required for a function or method that returns something: a return
  annotation other than None, or, without one, a ``return <value>`` in its own body (nested
  functions and lambdas left out).

In sim and ui, whose docstrings are complete, the check is stricter: the section must name
every parameter (every field), and the public functions and classes of the modules
bearing_sim, rotor_sim, profiles, defects, pack, ui._base, ui._controls and ui._figure
that ``__all__`` leaves out (the packers, the app scaffolding) are checked too.

Known gaps in the other layers are listed in KNOWN_GAPS and marked
``xfail(strict=True)``: the test passes while they are open and fails once one is fixed, so
that its entry is removed.
"""

from __future__ import annotations

import ast
import dataclasses
import importlib
import inspect
import re
import textwrap

import pytest

#: The layers whose ``__all__`` is checked (plotting and ui: their lazy-name tables).
LAYERS = ("bearing", "rotor", "linear", "sim", "signal", "plotting", "ui")
#: The layers held to the stricter check (every parameter named).
COMPLETE = ("rotorlab.sim", "rotorlab.ui")
#: Modules of sim and ui whose public names outside ``__all__`` are checked too, and the
#: modules of ema (held to the stricter check).
EXTRA_MODULES = (
    "rotorlab.ema.measurement",
    "rotorlab.ema.frf",
    "rotorlab.ema.identify",
    "rotorlab.ema.correlate",
    "rotorlab.sim.bearing_sim",
    "rotorlab.sim.rotor_sim",
    "rotorlab.sim.profiles",
    "rotorlab.sim.defects",
    "rotorlab.sim.pack",
    "rotorlab.ui._base",
    "rotorlab.ui._controls",
    "rotorlab.ui._figure",
)

_NO_SECTIONS = "neither a Parameters nor a Returns section"
_NO_RETURNS = "returns a value but has no Returns section"
_NO_PARAMETERS = "takes parameters but has no Parameters section"
_BARE_FIELDS = ("a dataclass whose fields are listed without an Attributes (or Parameters) "
                "header")

#: Open gaps outside sim and ui: check id -> what is missing. Remove an entry when its
#: docstring is fixed (the strict xfail then fails, as a reminder).
KNOWN_GAPS: dict[str, str] = {}


# ------------------------------------------------------------------ reading docstrings
def _header(name: str) -> re.Pattern:
    return re.compile(rf"^{name}[ \t]*\n-{{3,}}[ \t]*$", re.MULTILINE)


_ANY_HEADER = re.compile(r"^[A-Z][A-Za-z ]*[ \t]*\n-{3,}[ \t]*$", re.MULTILINE)


def section(doc: str | None, name: str) -> str | None:
    """The body of section ``name`` of a cleaned docstring, or None if it has none."""
    if not doc:
        return None
    m = _header(name).search(doc)
    if m is None:
        return None
    rest = doc[m.end():]
    following = _ANY_HEADER.search(rest)
    return rest[: following.start()] if following else rest


def documented_names(body: str) -> set[str]:
    """The names a numpydoc section documents: its unindented entry lines, ``a, b : type``,
    ``*args``, ``**kwargs``."""
    names = set()
    for line in body.splitlines():
        if not line.strip() or line[0].isspace():
            continue
        head = line.split(" : ", 1)[0]
        names.update(n.strip().lstrip("*") for n in head.split(","))
    return names


def _doc(obj) -> str:
    return inspect.cleandoc(obj.__doc__) if obj.__doc__ else ""


# ------------------------------------------------------------------ what a callable takes
def _own_body_returns_value(fn) -> bool:
    """A ``return <value>`` (not ``return`` or ``return None``) in ``fn``'s own body."""
    try:
        source = textwrap.dedent(inspect.getsource(fn))
    except (OSError, TypeError):
        return False
    tree = ast.parse(source).body[0]
    todo = list(ast.iter_child_nodes(tree))
    while todo:
        node = todo.pop()
        if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef | ast.Lambda | ast.ClassDef):
            continue
        if isinstance(node, ast.Return) and node.value is not None and not (
                isinstance(node.value, ast.Constant) and node.value.value is None):
            return True
        todo.extend(ast.iter_child_nodes(node))
    return False


def returns_value(fn) -> bool:
    """By its return annotation, or without one by its source."""
    annotation = inspect.signature(fn).return_annotation
    if annotation is not inspect.Signature.empty:
        return annotation not in (None, "None")
    return _own_body_returns_value(fn)


def _is_record(cls) -> bool:
    """A dataclass or a named tuple: its constructor takes its fields."""
    return dataclasses.is_dataclass(cls) or (issubclass(cls, tuple) and hasattr(cls, "_fields"))


# ------------------------------------------------------------------ the checks
@dataclasses.dataclass(frozen=True)
class Check:
    """One required section of one callable."""

    id: str  # "<module>.<qualname>:<Section>"
    obj: object
    kind: str  # "function", "method" or "class"
    section: str  # "Parameters" or "Returns"
    parameters: tuple  # the names it takes (for Parameters)
    complete: bool  # every parameter must be named (sim and ui)


def _qualified(obj) -> str:
    return f"{obj.__module__}.{obj.__qualname__}"


def _parameters(fn, drop_first: bool) -> tuple:
    names = tuple(inspect.signature(fn).parameters)
    return names[1:] if drop_first else names


def _checks_of(obj, kind: str, params: tuple, returns: bool, complete: bool):
    name = _qualified(obj)
    if params:
        yield Check(f"{name}:Parameters", obj, kind, "Parameters", params, complete)
    if returns:
        yield Check(f"{name}:Returns", obj, kind, "Returns", (), complete)


def _methods(cls):
    """(function, parameters) of the public methods of ``cls`` and its rotorlab bases."""
    for klass in inspect.getmro(cls):
        if not klass.__module__.startswith("rotorlab."):
            continue
        for name, member in vars(klass).items():
            if name.startswith("_"):
                continue
            if isinstance(member, staticmethod):
                yield member.__func__, _parameters(member.__func__, False)
            elif isinstance(member, classmethod):
                yield member.__func__, _parameters(member.__func__, True)
            elif inspect.isfunction(member):
                yield member, _parameters(member, True)


def _exported():
    """(object, complete) of every public callable to check, once each."""
    for layer in LAYERS:
        module = importlib.import_module(f"rotorlab.{layer}")
        for name in module.__all__:
            yield getattr(module, name), module.__name__ in COMPLETE
    for module_name in EXTRA_MODULES:
        module = importlib.import_module(module_name)
        for name, obj in vars(module).items():
            if (not name.startswith("_") and (inspect.isfunction(obj) or inspect.isclass(obj))
                    and obj.__module__ == module_name):
                yield obj, True


def collect() -> list[Check]:
    checks, seen = [], set()

    def add(found):
        for check in found:
            if check.id not in seen:
                seen.add(check.id)
                checks.append(check)

    for obj, complete in _exported():
        if inspect.isclass(obj):
            try:
                params = tuple(inspect.signature(obj).parameters)
            except (TypeError, ValueError):  # no signature to document
                params = ()
            add(_checks_of(obj, "class", params, False, complete))
            for method, method_params in _methods(obj):
                add(_checks_of(method, "method", method_params, returns_value(method),
                               complete))
        elif inspect.isfunction(obj):
            add(_checks_of(obj, "function", _parameters(obj, False), returns_value(obj),
                           complete))
    return checks


CHECKS = collect()


def _params(checks):
    out = []
    for check in checks:
        marks = ()
        if check.id in KNOWN_GAPS:
            marks = pytest.mark.xfail(strict=True, reason=f"known gap: {KNOWN_GAPS[check.id]}")
        out.append(pytest.param(check, id=check.id, marks=marks))
    return out


def _section_bodies(check: Check) -> list[str]:
    """The bodies of the sections that may hold ``check``'s documentation."""
    obj = check.obj
    if check.kind != "class":
        body = section(_doc(obj), check.section)
        return [] if body is None else [body]
    docs = [_doc(obj)]
    init = vars(obj).get("__init__")
    if init is not None:
        docs.append(_doc(init))
    names = ("Parameters", "Attributes") if _is_record(obj) else ("Parameters",)
    return [body for doc in docs for name in names
            if (body := section(doc, name)) is not None]


@pytest.mark.parametrize("check", _params(CHECKS))
def test_docstring_has_section(check: Check):
    bodies = _section_bodies(check)
    where = ("Parameters (or, for a dataclass or named tuple, Attributes)"
             if check.kind == "class" else check.section)
    assert bodies, f"{check.id.rsplit(':', 1)[0]} has no {where} section"
    if check.complete and check.section == "Parameters":
        named = set().union(*(documented_names(b) for b in bodies))
        missing = [p for p in check.parameters if p not in named]
        assert not missing, f"{check.id}: not documented: {missing}"


def test_the_checks_cover_every_layer():
    # a broken collection (an empty __all__, a renamed module) must not pass vacuously
    layers = {c.id.split(".")[1] for c in CHECKS}
    assert set(LAYERS) <= layers, sorted(set(LAYERS) - layers)
    assert len(CHECKS) > 200, len(CHECKS)


def test_every_known_gap_names_a_check():
    # an entry whose callable was renamed or removed would otherwise linger unnoticed
    ids = {c.id for c in CHECKS}
    stale = sorted(set(KNOWN_GAPS) - ids)
    assert not stale, f"KNOWN_GAPS entries that match no check: {stale}"


def test_known_gaps_lie_outside_sim_and_ui():
    # sim and ui are complete: a gap there is fixed, not listed
    inside = sorted(g for g in KNOWN_GAPS if g.startswith(COMPLETE))
    assert not inside, inside
