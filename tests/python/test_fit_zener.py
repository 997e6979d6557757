"""examples/fit_zener.py: runs as a script, recovers the synthetic curve's parameters, writes its
PNG."""

import os
import subprocess
import sys

from conftest import EXAMPLES


def test_script_runs_and_fits(tmp_path):
    p = subprocess.run([sys.executable, str(EXAMPLES / "fit_zener.py"), "--out", str(tmp_path)],
                       check=True, capture_output=True, text=True)
    assert "k1 = " in p.stdout and "wrote" in p.stdout
    assert (tmp_path / "zener_fit.png").stat().st_size > 1000


def test_fit_recovers_parameters(tmp_path):
    import fit_zener

    p = fit_zener.main(str(tmp_path))
    for k, v in fit_zener.TRUE.items():
        assert abs(p[k] / v - 1.0) < 0.05, (k, p[k], v)
