"""subgrade.soft_contact against the soft-contact executable's CSV: every number equal at the
precision the CSV carries (each field re-formatted from the Python value as the file has it)."""

import os
import re
import subprocess

import numpy as np

import subgrade

DT, T_END = 1.0e-5, 1.0


def formatted_like(value, field):
    """value printed with the precision and notation of the CSV's field."""
    m = re.fullmatch(r"-?\d+(?:\.(\d+))?(e[-+]\d+)?", field)
    assert m, field
    decimals = len(m.group(1) or "")
    return f"{value:.{decimals}e}" if m.group(2) else f"{value:.{decimals}f}"


def test_equal_to_executable(tmp_path):
    exe = os.environ["SUBGRADE_SOFT_CONTACT"]
    subprocess.run([exe, "--dt", str(DT), "--t-end", str(T_END), "--out", str(tmp_path)],
                   check=True, capture_output=True)
    lines = (tmp_path / "soft_contact.csv").read_text().splitlines()
    header = lines[0].split(",")
    r = subgrade.soft_contact(dt=DT, t_end=T_END)
    assert list(r)[: len(header)] == header
    assert all(isinstance(r[h], np.ndarray) for h in header)
    assert len(lines) - 1 == len(r[header[0]])
    for i, line in enumerate(lines[1:]):
        fields = line.split(",")
        got = [formatted_like(r[h][i], f) for h, f in zip(header, fields)]
        assert got == fields, f"row {i}"
    assert abs(r["steps"] - round(T_END / DT)) <= 1
    assert r["episodes"] >= 1
