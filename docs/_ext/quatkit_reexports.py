"""Documentation comments of re-exported data.

A constant defined with its ``#:`` comment in a private module (``quatkit.io._common``) and
re-exported by a public one (``quatkit.io.WIDTH``) would be documented without its comment:
autodoc reads ``#:`` comments from the public module's source only. For a data entry with
no documentation, this finds the package module that defines the same object under the same
name and takes its comment from there.
"""

from __future__ import annotations

import inspect
import sys

from sphinx.errors import PycodeError
from sphinx.pycode import ModuleAnalyzer


def _comment(name: str, obj) -> list[str]:
    module, _, attr = name.rpartition(".")
    package = module.split(".")[0]
    for other, mod in sorted(sys.modules.items()):
        if (
            other == module
            or not other.startswith(package + ".")
            or mod is None
        ):
            continue
        if getattr(mod, attr, None) is not obj:
            continue
        try:
            docs = ModuleAnalyzer.for_module(other).find_attr_docs()
        except PycodeError:
            continue
        if ("", attr) in docs:
            return list(docs[("", attr)])
    return []


def fill(app, what, name, obj, options, lines):
    """Before numpydoc (priority 400 < its 500) sees the lines: a data entry whose text is
    empty or only its type's docstring (autodoc's fallback: "Built-in immutable sequence"
    for a tuple) gets the defining module's comment."""
    if what != "data":
        return
    text = "\n".join(lines).strip()
    if text and text != inspect.cleandoc(type(obj).__doc__ or ""):
        return
    comment = _comment(name, obj)
    if comment:
        lines[:] = comment


def setup(app):
    app.connect("autodoc-process-docstring", fill, priority=400)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
