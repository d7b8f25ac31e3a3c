"""Release hygiene: one version source, one dependency list (pyproject.toml) whose every
package is pinned in constraints.txt, the licence stated the same way everywhere."""

from __future__ import annotations

import importlib.metadata
import importlib.util
import re
from pathlib import Path

import pytest

import quatkit
import quatkit._core

ROOT = Path(__file__).resolve().parents[1]


def _tool(name: str):
    spec = importlib.util.spec_from_file_location(name, ROOT / "tools" / f"{name}.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


deps = _tool("deps")
PYPROJECT = deps.load(ROOT / "pyproject.toml")
CARGO = deps.load(ROOT / "Cargo.toml")


def _name(requirement: str) -> str:
    """PEP 503 normalized project name of a requirement string."""
    m = re.match(r"\s*([A-Za-z0-9][A-Za-z0-9._-]*)", requirement)
    assert m, requirement
    return re.sub(r"[-_.]+", "-", m[1]).lower()


def _pins() -> dict[str, str]:
    pins = {}
    for n, line in enumerate((ROOT / "constraints.txt").read_text().splitlines(), 1):
        if not line.strip() or line.startswith("#"):
            continue
        m = re.fullmatch(r"([A-Za-z0-9][A-Za-z0-9._-]*)==([A-Za-z0-9.+!-]+)", line.strip())
        assert m, f"constraints.txt:{n}: not a `name==version` pin: {line!r}"
        assert _name(m[1]) not in pins, f"constraints.txt:{n}: {m[1]} pinned twice"
        pins[_name(m[1])] = m[2]
    return pins


def test_version_comes_from_cargo_only():
    assert "version" not in PYPROJECT["project"]
    assert "version" in PYPROJECT["project"]["dynamic"]
    crate = CARGO["workspace"]["package"]["version"]
    assert importlib.metadata.version("quatkit") == crate
    assert quatkit.__version__ == crate
    assert quatkit._core.__version__ == crate
    assert "__version__" in quatkit.__all__


def test_every_listed_dependency_is_pinned():
    pins = _pins()
    extras = list(PYPROJECT["project"]["optional-dependencies"])
    listed = {_name(r) for r in deps.requirements(PYPROJECT, extras, build=True)}
    assert "quatkit" not in listed  # self-references are expanded, not installed
    missing = sorted(listed - set(pins))
    assert not missing, f"listed in pyproject.toml but not pinned in constraints.txt: {missing}"


def test_extras_expand_self_references():
    test = deps.requirements(PYPROJECT, ["test"], build=False)
    names = {_name(r) for r in test}
    # quatkit[all,dask] inside `test` brings the optional extras' packages
    assert {"matplotlib", "pygltflib", "tqdm", "dask", "zarr", "pytest"} <= names
    dev = {_name(r) for r in deps.requirements(PYPROJECT, ["dev"], build=True)}
    assert {"maturin", "numpy", "ruff", "sphinx"} <= dev and names <= dev
    with pytest.raises(SystemExit, match="no extra 'nope'"):
        deps.requirements(PYPROJECT, ["nope"], build=False)


def test_makefile_names_no_packages():
    """The Makefile installs from pyproject.toml (through tools/deps.py), never a list of its
    own: every pip call reads a requirements file, apart from tomli for old Pythons."""
    lines = [ln.strip() for ln in (ROOT / "Makefile").read_text().splitlines()]
    calls = [ln for ln in lines if ln.startswith("$(PIP)") or " $(PIP) " in ln]
    assert calls
    for ln in calls:
        args = ln.split("$(PIP)", 1)[1].split("&&")[0].split()
        assert args[0] == "-r" or args == ["'tomli;", "python_version", "<", '"3.11"\''], ln


def test_licence_stated_once_and_shipped():
    expr = "MIT OR Apache-2.0"
    assert PYPROJECT["project"]["license"] == expr
    assert CARGO["workspace"]["package"]["license"] == expr
    assert set(PYPROJECT["project"]["license-files"]) == {"LICENSE-MIT", "LICENSE-APACHE"}
    assert "Permission is hereby granted, free of charge" in (ROOT / "LICENSE-MIT").read_text()
    apache = (ROOT / "LICENSE-APACHE").read_text()
    assert "Apache License" in apache and "Version 2.0, January 2004" in apache
    for name in ("LICENSE-MIT", "LICENSE-APACHE"):
        crate_copy = ROOT / "crates" / "quatkit" / name
        assert crate_copy.read_text() == (ROOT / name).read_text()
    meta = importlib.metadata.metadata("quatkit")
    assert meta["License-Expression"] == expr
    assert "MIT OR Apache-2.0" in (ROOT / "README.md").read_text()


def test_changelog_has_this_version():
    text = (ROOT / "CHANGELOG.md").read_text()
    assert "## [Unreleased]" in text
    assert re.search(rf"^## \[{re.escape(quatkit.__version__)}\]", text, re.M)


def test_deps_tool_doctest():
    import doctest

    failures, tried = doctest.testmod(deps)
    assert tried > 0 and failures == 0
