"""Sphinx configuration of the quatkit documentation site (``make docs``).

The build is strict: ``make docs`` runs ``sphinx-build -W --keep-going -n``, so every
warning, and every cross-reference that does not resolve (nitpicky mode), fails it. The few
targets that cannot resolve are listed in ``nitpick_ignore`` with the reason.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE / "_ext"))

import quatkit  # noqa: E402  (the installed extension; `make docs` builds it first)

project = "quatkit"
author = "the quatkit authors"
copyright = "the quatkit authors"  # noqa: A001 (Sphinx's name)
release = quatkit.__version__
version = release

extensions = [
    "sphinx.ext.autodoc",
    "sphinx.ext.autosummary",
    "sphinx.ext.mathjax",
    "sphinx.ext.intersphinx",
    "numpydoc",
    "myst_parser",
    "sphinx_gallery.gen_gallery",
    "quatkit_cli_help",
    "quatkit_xref",
    "quatkit_reexports",
]

# -- sources ---------------------------------------------------------------------------------
source_suffix = {".rst": "restructuredtext", ".md": "markdown"}
exclude_patterns = ["_build", "examples/README.rst", "**/GALLERY_HEADER.rst"]
templates_path = ["_templates"]
myst_heading_anchors = 3
myst_enable_extensions = ["dollarmath"]

# -- API reference -----------------------------------------------------------------------------
autodoc_member_order = "bysource"
# numpydoc's Parameters sections carry the types; signatures stay readable without them.
autodoc_typehints = "none"
autodoc_default_options = {"members": True}
# A table of each class's methods and properties (one line each, linking to the entries
# below it on the same page), as scipy's reference has.
numpydoc_show_class_members = True
numpydoc_show_inherited_class_members = False
numpydoc_class_members_toctree = False
numpydoc_xref_param_type = False

# No network at build time: intersphinx has no inventories, so external names (numpy,
# scipy, dask, the standard library) are rendered as text and listed in nitpick_ignore below.
intersphinx_mapping: dict = {}

nitpicky = True
nitpick_ignore_regex = [
    # Types of other libraries (no intersphinx inventory without network access).
    (
        "py:class",
        r"(numpy|np|npt|dask|da|scipy|pathlib|os|collections\.abc|typing)\..*",
    ),
    (
        "py:class",
        r"(ndarray|array_like|ArrayLike|NDArray|Path|PathLike|Any|Callable)",
    ),
    # Builtins named in docstrings' prose roles.
    (
        "py:(class|exc|func|obj)",
        r"(float|int|str|bool|list|tuple|dict|ValueError|TypeError)",
    ),
]

# -- gallery -------------------------------------------------------------------------------------
sphinx_gallery_conf = {
    "examples_dirs": "examples",
    "gallery_dirs": "auto_examples",
    "filename_pattern": r"/plot_",
    "download_all_examples": False,
    "remove_config_comments": True,
    "within_subsection_order": "FileNameSortKey",
    "matplotlib_animations": False,
    "abort_on_example_error": True,
    "show_memory": False,
    "reset_modules": ("matplotlib",),
    "only_warn_on_example_error": False,
    # no docs/sg_execution_times.rst in the source tree
    "write_computation_times": False,
}

# -- HTML ----------------------------------------------------------------------------------------
html_theme = "pydata_sphinx_theme"
html_title = f"quatkit {release}"
html_static_path = ["_static"]
html_css_files = ["quatkit.css"]
html_theme_options = {
    "navbar_end": ["navbar-icon-links"],
    "show_toc_level": 2,
    "navbar_align": "left",
    "navigation_with_keys": False,
    "footer_start": ["copyright"],
    "footer_end": [],
    # Pages of wide content (the gallery's code and figures, the measured tables, the
    # command-line help) give the right-hand contents column to the content.
    "secondary_sidebar_items": {
        "**": ["page-toc"],
        "guide/accuracy": [],
        "api/cli": [],
        "auto_examples/index": [],
        **{
            f"auto_examples/{p.stem}": []
            for p in (HERE / "examples").glob("plot_*.py")
        },
    },
}
html_show_sourcelink = False
# The theme follows the reader's light/dark preference (without a default its script logs
# "invalid theme mode" to the console on a first visit).
html_context = {"default_mode": "auto"}
html_last_updated_fmt = None
os.environ.setdefault("MPLBACKEND", "Agg")
