"""Packages whose public names load from their modules on first use (PEP 562), and one
import that every process of ``rotorlab serve`` skips. Standard library only: this runs
before anything heavy is imported.
"""

from __future__ import annotations

import importlib
import sys


def lazy_names(package: str, names: dict[str, str], namespace: dict):
    """``(__getattr__, __dir__)`` for ``package``, whose name ``n`` is found at ``names[n]``:
    ``"module"`` (its attribute ``n``), ``"module:attribute"`` or ``"module:"`` (the module
    itself); modules are relative to the package. A name, once loaded, is stored in
    ``namespace`` (the package's globals), so it is looked up only once."""

    def __getattr__(name: str):
        if name not in names:
            raise AttributeError(f"module {package!r} has no attribute {name!r}")
        module_name, _, attribute = names[name].partition(":")
        value = importlib.import_module(f".{module_name}", package)
        if attribute or not names[name].endswith(":"):
            value = getattr(value, attribute or name)
        namespace[name] = value
        return value

    def __dir__():
        return sorted(set(namespace) | set(names))

    return __getattr__, __dir__


def skip_iri_grammar() -> None:
    """Keep jsonschema from compiling its IRI format checker's grammar (rfc3987_syntax).

    jupyter_server (the server) and nbformat (imported by plotly's FigureWidget in a kernel)
    load jsonschema's format checkers; the one for IRIs compiles a grammar at import: ~1.4 s
    and 16 MB in every kernel, 2.6-3 s of the server's start, for a format no schema here
    uses. Blocked, jsonschema skips that one checker (it imports it under
    suppress(ImportError)). Call it before those imports.
    """
    sys.modules.setdefault("rfc3987_syntax", None)
