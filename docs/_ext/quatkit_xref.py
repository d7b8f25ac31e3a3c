"""Cross-references as Python resolves the name in the docstring's own module.

A docstring in ``quatkit.io.bvh`` that says :class:`Track` or :meth:`Rotation.from_euler`
means the ``Track`` and ``Rotation`` that module imports; Sphinx's Python domain only looks
for ``quatkit.io.bvh.Track``. For a reference it could not resolve, this handler looks the
name up from the docstring's class and module outwards (``getattr`` on the imported module,
then up the package), takes the object's canonical ``__module__.__qualname__``, and links
to it when that object is documented. Anything that still does not resolve stays a
warning, so the build (``-W -n``) fails on it.
"""

from __future__ import annotations

import importlib

from sphinx.util.nodes import make_refnode


def _lookup(path: str):
    """The object named by a dotted ``path`` (a module, then attributes), or None."""
    parts = path.split(".")
    for cut in range(len(parts), 0, -1):
        try:
            obj = importlib.import_module(".".join(parts[:cut]))
        except ImportError:
            continue
        try:
            for name in parts[cut:]:
                obj = getattr(obj, name)
        except AttributeError:
            return None
        return obj
    return None


def _canonical(obj) -> str | None:
    module, qualname = (
        getattr(obj, "__module__", None),
        getattr(obj, "__qualname__", None),
    )
    if isinstance(module, str) and isinstance(qualname, str):
        return f"{module}.{qualname}"
    if isinstance(obj, property) and obj.fget is not None:
        return _canonical(obj.fget)
    return getattr(obj, "__name__", None) if hasattr(obj, "__path__") else None


def _scopes(module: str | None, cls: str | None) -> list[str]:
    """Where the name may live: the class, the module, then each enclosing package."""
    out = []
    if module:
        parts = module.split(".")
        if cls:
            out.append(f"{module}.{cls}")
        out += [".".join(parts[:k]) for k in range(len(parts), 0, -1)]
    return out + [""]


def resolve(app, env, node, contnode):
    if node.get("refdomain") != "py":
        return None
    target = node["reftarget"].lstrip("~.")
    objects = env.get_domain("py").objects
    for scope in _scopes(node.get("py:module"), node.get("py:class")):
        path = f"{scope}.{target}" if scope else target
        name = path if path in objects else None
        if name is None:
            obj = _lookup(path)
            if obj is None:
                continue
            name = _canonical(obj)
            if name not in objects:
                continue
        entry = objects[name]
        return make_refnode(
            app.builder,
            node["refdoc"],
            entry.docname,
            entry.node_id,
            contnode,
            name,
        )
    return None


def setup(app):
    app.connect("missing-reference", resolve)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
