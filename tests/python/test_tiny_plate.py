"""The tiny preset from Python (examples/tiny_plate.py, once per session) equals the CLI's run of
the same preset (the ctest fixture python.tiny_cli, same thread count) byte for byte, every file
but summary.json's wall times; the results as numpy arrays equal read_results of the CLI's
folder; the progress callable saw every part of the run."""

import filecmp
import json
import os

import numpy as np
import pytest

import subgrade

CLI = os.environ.get("SUBGRADE_TINY_CLI")
pytestmark = pytest.mark.skipif(not CLI, reason="needs the CLI's tiny run (ctest python.tiny_cli)")


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    import tiny_plate

    out = tmp_path_factory.mktemp("tiny") / "out"
    calls = []

    def progress(p):
        calls.append(dict(p))
        tiny_plate.progress(p)

    results = tiny_plate.main(str(out), progress=progress)
    return out, results, calls


def files_below(root):
    out = set()
    for d, _, names in os.walk(root):
        for n in names:
            out.add(os.path.relpath(os.path.join(d, n), root))
    return out


def without_timings(obj):
    """summary.json without what a rerun changes: wall times, rates, phase timings."""
    if isinstance(obj, dict):
        return {k: without_timings(v) for k, v in obj.items()
                if not any(w in k for w in ("wall", "per_second", "phases", "performance"))}
    if isinstance(obj, list):
        return [without_timings(v) for v in obj]
    return obj


def test_same_files_byte_for_byte(run):
    out, _, _ = run
    cli = files_below(CLI)
    py = {f for f in files_below(out) if not f.startswith("plots" + os.sep)}
    assert py == cli
    compared = 0
    for f in sorted(cli):
        if os.path.basename(f) == "summary.json":
            a = json.load(open(os.path.join(CLI, f)))
            b = json.load(open(os.path.join(out, f)))
            assert without_timings(a) == without_timings(b), f
        else:
            assert filecmp.cmp(os.path.join(CLI, f), os.path.join(out, f), shallow=False), f
            compared += 1
    assert compared >= 8


def test_results_as_arrays(run):
    out, results, _ = run
    assert set(results) == {"fixed", "viscoelastic"}
    assert results.info["particles"] > 100 and not results.info["interrupted"]
    cli = subgrade.read_results(CLI)
    for name, r in results.items():
        header = open(os.path.join(CLI, name, "timeseries.csv")).readline().strip().split(",")
        assert list(r.timeseries) == header
        for table in ("timeseries", "tiles", "particles"):
            a, b = r.tables[table], cli[name].tables[table]
            assert list(a) == list(b)
            for k in a:
                assert np.array_equal(a[k], b[k]), (name, table, k)
        assert len(r.tiles[next(iter(r.tiles))]) == 400  # 20 x 20 tiles
        assert isinstance(r.summary, dict) and r.summary
        assert r.ev is None  # ramp protocol: no DIN 18134 evaluation
    assert "[loading]" in results.config


def test_progress_called(run):
    _, _, calls = run
    labels = {c["label"] for c in calls}
    assert labels == {"settling", "fixed", "viscoelastic"}
    for label in labels:
        assert any(c["done"] and c["label"] == label for c in calls)
    assert all(0.0 <= c["fraction"] <= 1.0 and c["t"] <= c["t_end"] + 1e-9 for c in calls)


def test_example_plots(run):
    out, _, _ = run
    for png in ("settlement.png", "tile_forces.png"):
        assert (out / "plots" / png).stat().st_size > 1000
