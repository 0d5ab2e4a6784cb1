"""examples/python/plot_points.py runs and writes its picture. Skipped (and reported so by ctest)
when matplotlib is missing."""
import os
import subprocess
import sys

import pytest

pytest.importorskip("matplotlib")


def test_plot_points_writes_a_png(tmp_path):
    out = tmp_path / "points.png"
    run = subprocess.run([sys.executable, "examples/python/plot_points.py", "examples/specs/fig1.nile",
                          "--subspace", "bsdf", "--spp", "64", "--out", str(out)],
                         capture_output=True, text=True, env=dict(os.environ, MPLBACKEND="Agg"))
    assert run.returncode == 0, run.stderr
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert out.stat().st_size > 10000
