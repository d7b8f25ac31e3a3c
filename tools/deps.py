"""The one list of Python dependencies is pyproject.toml; this prints it for pip.

Usage::

    python tools/deps.py [--build] EXTRA ...   # requirement lines, one per line
    python tools/deps.py --pins [PATH]         # rewrite constraints.txt (make pins)

``EXTRA`` names are ``[project.optional-dependencies]`` keys. An extra may name others of
this project (``quatkit[test,docs]``); they are expanded here, so nothing is installed from
a build of the package itself (the Makefile builds it with maturin). ``--build`` adds
``[build-system].requires`` and ``[project].dependencies``.

``--pins`` resolves every extra, the build requirements and the run-time dependencies against
the package index with ``pip install --dry-run --ignore-installed --report`` (nothing is
installed) and writes the resolved versions to constraints.txt. Run it deliberately, then run
the tests with the new pins before committing them.

>>> reqs = requirements(load(), ["all"], build=False)
>>> "matplotlib>=3.5" in reqs and not any(r.startswith("quatkit") for r in reqs)
True
"""

from __future__ import annotations

import json
import re
import subprocess
import sys
from pathlib import Path

try:
    import tomllib
except ModuleNotFoundError:  # Python < 3.11: the Makefile installs tomli first
    import tomli as tomllib

ROOT = Path(__file__).resolve().parent.parent
NAME = "quatkit"
SELF = re.compile(rf"^{NAME}\[(?P<extras>[^\]]+)\]\s*$")


def load(path: Path = ROOT / "pyproject.toml") -> dict:
    """Reads pyproject.toml."""
    with path.open("rb") as f:
        return tomllib.load(f)


def requirements(pyproject: dict, extras: list[str], build: bool) -> list[str]:
    """Requirement strings of ``extras`` (self-references expanded), in first-seen order."""
    table = pyproject["project"].get("optional-dependencies", {})
    out: list[str] = []
    if build:
        out += pyproject["build-system"]["requires"]
        out += pyproject["project"].get("dependencies", [])
    seen: set[str] = set()

    def visit(extra: str) -> None:
        if extra in seen:
            return
        if extra not in table:
            raise SystemExit(f"tools/deps.py: no extra {extra!r} in pyproject.toml")
        seen.add(extra)
        for req in table[extra]:
            m = SELF.match(req)
            if m:
                for e in m["extras"].split(","):
                    visit(e.strip())
            else:
                out.append(req)

    for e in extras:
        visit(e)
    return list(dict.fromkeys(out))


def pins(pyproject: dict, target: Path) -> None:
    """Resolves everything against the index and writes ``target`` (name==version lines)."""
    reqs = requirements(pyproject, list(pyproject["project"]["optional-dependencies"]), True)
    cmd = [sys.executable, "-m", "pip", "install", "--quiet", "--dry-run", "--ignore-installed"]
    cmd += ["--report", "-", *reqs]
    report = json.loads(subprocess.run(cmd, check=True, capture_output=True, text=True).stdout)
    resolved = sorted(
        (item["metadata"]["name"], item["metadata"]["version"]) for item in report["install"]
    )
    lines = [
        "# Pinned versions of every Python dependency listed in pyproject.toml (build-system,",
        "# dependencies and all extras, with what they pull in). Only versions live here: the",
        "# lists are in pyproject.toml. Regenerate deliberately with `make pins`, then test.",
        f"# Resolved for Python {sys.version_info.major}.{sys.version_info.minor}.",
    ]
    lines += [f"{name}=={version}" for name, version in resolved if name.lower() != NAME]
    target.write_text("\n".join(lines) + "\n")
    print(f"{target}: {len(resolved)} pins")


def main(argv: list[str]) -> int:
    pyproject = load()
    if argv[:1] == ["--pins"]:
        pins(pyproject, Path(argv[1]) if len(argv) > 1 else ROOT / "constraints.txt")
        return 0
    build = "--build" in argv
    extras = [a for a in argv if a != "--build"]
    if not extras and not build:
        raise SystemExit(__doc__)
    print("\n".join(requirements(pyproject, extras, build)))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
