"""The command line: ``quatkit demo`` prints the lecture's table; mistakes exit cleanly."""

from __future__ import annotations

import subprocess
import sys

import numpy as np

from quatkit.cli import main
from quatkit.demo import run


def test_demo_figures_show_lerp_is_not_uniform_and_slerp_is():
    lines = []
    figures = run(samples=51, echo=lines.append)
    assert figures["slerp"]["ratio"] < 1 + 1e-12
    assert figures["lerp"]["ratio"] > 1.5 and figures["nlerp"]["ratio"] > 1.5
    assert figures["lerp"]["off_sphere"] > 0.1
    assert figures["slerp"]["off_sphere"] < 1e-15
    assert figures["matrices"]["orthogonality"] < 1e-14
    text = "\n".join(lines)
    assert "max/min" in text and "slerp" in text and "rotation matrices" in text
    # slerp's uniform speed is the total angle: 160 degrees
    assert np.isclose(figures["slerp"]["min"], np.deg2rad(160))


def test_python_dash_m_quatkit_demo_runs(tmp_path):
    out = subprocess.run(
        [sys.executable, "-m", "quatkit", "demo", "--samples", "11", "--no-files"],
        capture_output=True,
        text=True,
        check=True,
        cwd=tmp_path,
    )
    assert "slerp" in out.stdout and "Shear example" in out.stdout and out.stderr == ""
    assert list(tmp_path.iterdir()) == []


def test_cli_errors_are_one_line_without_traceback(capsys):
    assert main(["demo", "--samples", "1"]) == 2
    err = capsys.readouterr().err
    assert "error: --samples must be at least 3" in err and "Traceback" not in err


def test_cli_help_lists_commands(capsys):
    assert main([]) == 0
    assert "demo" in capsys.readouterr().out


def test_spline_demo_table_ranks_the_methods(tmp_path):
    from quatkit.demo import run_splines

    lines = []
    png = tmp_path / "speed.png"
    figures = run_splines(echo=lines.append, png=str(png))
    assert figures["slerp (piecewise)"]["knot_jump"] > 0.5
    for name in (
        "Catmull-Rom",
        "squad",
        "min. acceleration",
        "RotationSpline",
        "B-spline (interp.)",
    ):
        assert figures[name]["knot_jump"] < 1e-8, name
    best = figures["min. acceleration"]["int_alpha2"]
    assert best < figures["Catmull-Rom"]["int_alpha2"] and best < figures["squad"]["int_alpha2"]
    assert png.exists() and png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert any("max |dw| at knots" in line for line in lines)


def test_shear_demo_shows_direct_interpolation_collapsing(tmp_path):
    from quatkit.demo import run_shear

    png = tmp_path / "shear.png"
    figures = run_shear(echo=lambda line: None, png=str(png))
    direct = figures["direct (element-wise)"]
    decomposed = figures["decomposed, S linear"]
    assert direct["min_area"] < 0.2 and decomposed["min_area"] > 0.99
    assert direct["max_anisotropy"] > decomposed["max_anisotropy"]
    assert png.exists()
