"""``quatkit resample`` / ``quatkit convert`` on several files: serially, on a local
dask.distributed cluster (--workers 2) and on an existing one (--scheduler ADDRESS), with one
bad file among good ones. Reference: the single-file command's own output, byte for byte."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from pipeline_files import bvh_text

from quatkit import Rotation
from quatkit.cli import main
from quatkit.io import write_tracks
from quatkit.tracks import Track

distributed = pytest.importorskip("distributed")


@pytest.fixture(scope="module")
def cluster():
    c = distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address=":0"
    )
    yield c
    c.close()


@pytest.fixture()
def clips(tmp_path):
    src = tmp_path / "in"
    src.mkdir()
    for i, n in enumerate((31, 45, 60)):
        (src / f"clip{i}.bvh").write_text(bvh_text(n))
    (src / "broken.bvh").write_text("HIERARCHY\nROOT Hips\n{\n")  # cut short
    return src


def _single(tmp_path, name, argv):
    out = tmp_path / "single" / name
    out.parent.mkdir(exist_ok=True)
    assert main(argv + ["-o", str(out)]) == 0
    return out.read_bytes()


@pytest.mark.parametrize("mode", ["serial", "workers", "scheduler"])
def test_resample_collection_with_one_bad_file(tmp_path, clips, capsys, mode, cluster):
    outdir = tmp_path / "out"
    extra = {"serial": [], "workers": ["--workers", "2"]}.get(
        mode, ["--scheduler", cluster.scheduler_address]
    )
    argv = ["resample", str(clips / "*.bvh"), "--fps", "50", "--method", "squad"]
    status = main(argv + ["-o", str(outdir), "--suffix", ".json"] + extra)
    captured = capsys.readouterr()
    assert status == 1
    errors = [line for line in captured.err.splitlines() if "error" in line]
    assert len(errors) == 1 and "broken.bvh" in errors[0], captured.err
    assert "\n" not in errors[0].strip()
    assert "3 of 4 file(s) written" in captured.out and "1 failed" in captured.out
    assert sorted(p.name for p in outdir.iterdir()) == ["clip0.json", "clip1.json", "clip2.json"]
    for i in range(3):
        want = _single(
            tmp_path,
            f"clip{i}.json",
            ["resample", str(clips / f"clip{i}.bvh"), "--fps", "50", "--method", "squad"],
        )
        assert (outdir / f"clip{i}.json").read_bytes() == want


def test_convert_collection(tmp_path, capsys):
    src = tmp_path / "keys"
    src.mkdir()
    names = []
    for i in range(3):
        rot = Rotation.from_rotvec(np.random.default_rng(i).normal(size=(5, 3)))
        path = src / f"k{i}.json"
        write_tracks(path, [Track("a", np.arange(5.0), rot)])
        names.append(path)
    (src / "bad.json").write_text("{not json")
    outdir = tmp_path / "mat"
    status = main(
        [
            "convert",
            *map(str, names),
            str(src / "bad.json"),
            "--to",
            "matrix",
            "-o",
            str(outdir),
            "--suffix",
            ".csv",
        ]
    )
    captured = capsys.readouterr()
    assert status == 1
    assert "bad.json" in captured.err and "3 of 4" in captured.out
    for p in names:
        want = _single(tmp_path, p.stem + ".csv", ["convert", str(p), "--to", "matrix"])
        assert (outdir / (p.stem + ".csv")).read_bytes() == want


def test_all_good_files_exit_zero_and_one_input_works_as_before(tmp_path, clips, capsys):
    (clips / "broken.bvh").unlink()
    assert (
        main(["resample", str(clips / "clip*.bvh"), "--fps", "30", "-o", str(tmp_path / "o")]) == 0
    )
    assert "3 of 3 file(s) written" in capsys.readouterr().out
    assert sorted(p.name for p in (tmp_path / "o").iterdir()) == [
        "clip0.bvh",
        "clip1.bvh",
        "clip2.bvh",
    ]
    # one input: -o is the output file, as before
    one = tmp_path / "one.bvh"
    assert main(["resample", str(clips / "clip0.bvh"), "--fps", "30", "-o", str(one)]) == 0
    assert one.read_bytes() == (tmp_path / "o" / "clip0.bvh").read_bytes()


def test_collection_mistakes_are_one_line(tmp_path, clips, capsys):
    cases = [
        (["resample", str(clips / "*.nothing"), "--fps", "30", "-o", str(tmp_path)], "no file"),
        (
            [
                "resample",
                str(clips / "clip0.bvh"),
                str(clips / "clip1.bvh"),
                "--fps",
                "30",
                "-o",
                str(clips / "clip0.bvh"),
            ],
            "names a directory",
        ),
        (
            [
                "resample",
                str(clips / "clip0.bvh"),
                "--fps",
                "30",
                "-o",
                str(tmp_path / "d"),
                "--workers",
                "0",
            ],
            "at least 1",
        ),
        (
            [
                "resample",
                str(clips / "clip0.bvh"),
                "--fps",
                "30",
                "-o",
                str(tmp_path / "d"),
                "--workers",
                "2",
                "--scheduler",
                "tcp://127.0.0.1:1",
            ],
            "not both",
        ),
        (
            [
                "resample",
                str(clips / "clip0.bvh"),
                str(clips / "clip1.bvh"),
                "--fps",
                "30",
                "-o",
                str(tmp_path / "d"),
                "--suffix",
                "json",
            ],
            "--suffix",
        ),
    ]
    for argv, text in cases:
        assert main(argv) == 2, argv
        err = capsys.readouterr().err.strip()
        assert text in err and "\n" not in err, err


def test_same_stem_and_overwriting_the_input_are_reported(tmp_path, capsys):
    a, b = tmp_path / "a", tmp_path / "b"
    a.mkdir()
    b.mkdir()
    (a / "x.bvh").write_text(bvh_text(20))
    (b / "x.bvh").write_text(bvh_text(25))
    status = main(["resample", str(a / "x.bvh"), str(b / "x.bvh"), "--fps", "30", "-o", str(a)])
    captured = capsys.readouterr()
    assert status == 1
    # a/x.bvh would overwrite itself, b/x.bvh would overwrite a/x.bvh: neither runs
    assert "overwrite the input" in captured.err and f"overwrite {a / 'x.bvh'}" in captured.err
    assert (a / "x.bvh").read_text() == bvh_text(20)  # untouched
    status = main(
        ["resample", str(a / "x.bvh"), str(b / "x.bvh"), "--fps", "30", "-o", str(tmp_path / "o")]
    )
    assert status == 1 and "also the output of" in capsys.readouterr().err
    assert Path(tmp_path / "o" / "x.bvh").exists()
