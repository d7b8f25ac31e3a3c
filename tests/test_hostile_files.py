"""The hostile-file corpus through the CLI, in subprocesses under a memory limit (issue 12):
every crafted file and argument ends with exit status 2 and one line naming the file and
the place, no traceback, no output left, nothing opened outside the case's folder, the
secret never echoed. Case modules: tests/hostile/text_cases.py (BVH, CSV, JSON, arguments)
and tests/hostile/gltf_cases.py when present (glTF)."""

from __future__ import annotations

import importlib
import json
import sys
from pathlib import Path

import pytest
from hostile import harness, text_cases

MODULES = [text_cases]
try:  # the glTF cases live in their own module, written alongside
    MODULES.append(importlib.import_module("hostile.gltf_cases"))
except ImportError:  # pragma: no cover - until that module exists
    pass


@pytest.fixture(scope="module")
def corpus(tmp_path_factory):
    parent = tmp_path_factory.mktemp("hostile")
    (parent / "secret.bin").write_bytes(harness.SECRET)
    work = tmp_path_factory.mktemp("hostile-work")
    lists = []
    for module in MODULES:
        folder = parent / module.__name__.rsplit(".", 1)[-1]
        folder.mkdir()
        lists.append((folder, module.cases(folder)))
    results = harness.run_all(lists, work, jobs=2)
    return parent, lists, results


def test_case_lists_are_well_formed(corpus):
    _, lists, _ = corpus
    names = [name for _, cases in lists for name, _, _ in cases]
    assert len(names) == len(set(names)), "case names must be unique"
    assert len(lists[0][1]) >= 60
    for _, cases in lists:
        for name, argv, must_name in cases:
            assert isinstance(argv, list) and all(isinstance(a, str) for a in argv), name
            assert str(must_name), name


def test_every_hostile_case_fails_cleanly(corpus):
    _, _, results = corpus
    failing = [r for r in results if r.problems]
    assert not failing, f"{len(failing)} of {len(results)} cases:\n" + harness.report(results)


def test_bad_input_doc_names_only_existing_passing_cases(corpus):
    from hostile import formats_doc

    _, _, results = corpus
    status = {r.name: not r.problems for r in results}
    named = formats_doc.case_names()
    if len(MODULES) == 1:  # without the glTF module its rows cannot be checked
        named = {n for n in named if not n.startswith(("gltf_", "glb_"))}
    missing = sorted(n for n in named if n not in status)
    assert not missing, missing
    assert all(status[n] for n in named)


def test_the_secret_is_untouched(corpus):
    parent, _, _ = corpus
    assert (parent / "secret.bin").read_bytes() == harness.SECRET


def test_hostile_run_summary(corpus, capsys):
    """Not an assertion on time (timings are never asserted): the slowest cases, printed for
    the report."""
    _, _, results = corpus
    slowest = sorted(results, key=lambda r: -r.seconds)[:5]
    with capsys.disabled():
        total = sum(r.seconds for r in results)
        print(f"\nhostile cases: {len(results)}, {total:.1f} s of subprocess time; slowest:")
        for r in slowest:
            print(f"  {r.seconds:5.2f} s  {r.name}")


# --- the harness itself must catch what it is meant to catch ---


def _fake(tmp_path, **kw) -> harness.Result:
    base = dict(
        name="x",
        argv=["convert", str(tmp_path / "in.json"), "-o", str(tmp_path / "out.json")],
        must_name=str(tmp_path / "in.json"),
        returncode=2,
        stdout=b"",
        stderr=f"quatkit convert: error: {tmp_path / 'in.json'}, line 3: bad\n".encode(),
        opened=[str(tmp_path / "in.json")],
        seconds=0.1,
    )
    base.update(kw)
    return harness.Result(**base)


def test_judge_accepts_a_clean_failure(tmp_path):
    assert harness.judge(_fake(tmp_path), tmp_path, set(), []) == []


@pytest.mark.parametrize(
    "change, problem",
    [
        (dict(returncode=1), "exit status 1"),
        (dict(returncode=-9), "exit status -9"),
        (dict(timed_out=True, returncode=None), "did not finish"),
        (
            dict(stderr=b"Traceback (most recent call last):\n  File x\nValueError: y\n"),
            "traceback",
        ),
        (dict(stderr=b"quatkit convert: error: something\n"), "does not name"),
        (dict(opened=["/etc/passwd"]), "outside the case folder"),
        (dict(opened=["../secret.bin"]), "outside the case folder"),
        (dict(stdout=harness.SECRET[:20]), "secret"),
    ],
)
def test_judge_catches_each_rule(tmp_path, change, problem):
    problems = harness.judge(_fake(tmp_path, **change), tmp_path, set(), [])
    assert any(problem in p for p in problems), problems


def test_judge_catches_a_left_output(tmp_path):
    (tmp_path / "out.json").write_text("{}")
    problems = harness.judge(_fake(tmp_path), tmp_path, set(), [])
    assert any("left behind" in p for p in problems)


def test_runner_records_opens_and_exit_status(tmp_path):
    """A valid conversion through the same runner: exit 0, and the audit hook saw the input
    (so an empty 'opened' list in the hostile run means nothing was opened, not a dead hook)."""
    src = tmp_path / "k.json"
    src.write_text(text_cases.JSON_OK)
    argv = ["convert", str(src), "--to", "matrix", "-o", str(tmp_path / "m.json")]
    env = {"PATH": "/usr/bin:/bin", "OPENBLAS_NUM_THREADS": "1", "MPLBACKEND": "Agg"}
    env.update({k: v for k, v in __import__("os").environ.items() if k.startswith("PYTHON")})
    res = harness.run_case("ok", argv, src, tmp_path, tmp_path, env)
    assert res.returncode == 0, res.stderr
    assert str(src) in res.opened
    assert (
        json.loads((tmp_path / "m.json").read_text())["tracks"][0]["rotation"]["type"] == "matrix"
    )
    assert sys.executable
    assert Path(res.opened[0]).is_absolute() or res.opened


def test_memory_error_is_one_line_naming_the_file(tmp_path, monkeypatch, capsys):
    """The net under the size checks: an allocation failure anywhere is exit 2 and one line
    naming the input, not a traceback."""
    from quatkit import cli
    from quatkit.io import bvh

    src = tmp_path / "k.bvh"
    src.write_text(text_cases.BVH_OK)

    def no_memory(*args, **kwargs):
        raise MemoryError

    monkeypatch.setattr(bvh, "loads", no_memory)
    code = cli.main(["resample", str(src), "--fps", "30", "-o", str(tmp_path / "o.bvh")])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and len(err) == 1
    assert str(src) in err[0] and "MemoryError: out of memory" in err[0]
