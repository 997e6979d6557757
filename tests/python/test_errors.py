"""Every exception path: InputError (bad values, unknown preset, key, scenario), IoError
(unreadable config, missing folder), SimulationError (an unhealthy run), with the CLI's lines."""

import math
import os

import pytest

import subgrade


def test_hierarchy():
    assert issubclass(subgrade.InputError, subgrade.SubgradeError)
    assert issubclass(subgrade.InputError, ValueError)
    assert issubclass(subgrade.IoError, OSError)
    assert issubclass(subgrade.SimulationError, RuntimeError)


def test_burgers_bad_parameters_list_every_problem():
    with pytest.raises(subgrade.InputError) as e:
        subgrade.Burgers(-1.0, 0.0, 1e4, math.nan)
    assert len(e.value.problems) >= 2
    assert str(e.value) == "\n".join(e.value.problems)
    assert all("\n" not in p for p in e.value.problems)
    assert "c1" in str(e.value)
    with pytest.raises(subgrade.InputError, match="k1"):
        subgrade.Burgers(math.inf, -1.0, 1e4, -1.0)  # a rigid constraint
    b = subgrade.Burgers(1e4, -1.0, 1e4, 1e3)
    with pytest.raises(subgrade.InputError, match="dt"):
        b.step(1e-3, 0.0)


def test_soft_contact_bad_input():
    with pytest.raises(subgrade.InputError, match="dt"):
        subgrade.soft_contact(dt=-1.0, t_end=0.1)
    with pytest.raises(subgrade.InputError, match="t"):
        subgrade.soft_contact(dt=1e-5, t_end=math.nan)


def test_plate_load_input_errors(tmp_path):
    with pytest.raises(subgrade.InputError, match="preset nosuch is unknown: allowed paper, quick"):
        subgrade.PlateLoad(preset="nosuch")
    with pytest.raises(subgrade.InputError, match="both given"):
        subgrade.PlateLoad(preset="tiny", config="x.toml")
    with pytest.raises(subgrade.InputError, match="loading.F_maxx"):
        subgrade.PlateLoad(preset="tiny", set={"loading.F_maxx": 1.0})
    with pytest.raises(subgrade.InputError, match="loading.protocol"):
        subgrade.PlateLoad(preset="tiny", set={"loading.protocol": "astm"})
    sim = subgrade.PlateLoad(preset="tiny", set={"loading.F_max": -5.0})
    with pytest.raises(subgrade.InputError, match="F_max") as e:
        sim.check(out=str(tmp_path / "x"))
    assert e.value.problems
    ok = subgrade.PlateLoad(preset="tiny")
    with pytest.raises(subgrade.InputError, match="scenario sideways is unknown"):
        ok.run(scenario="sideways", out=str(tmp_path / "y"))
    with pytest.raises(subgrade.InputError, match="threads = -1 is invalid"):
        ok.check(threads=-1)
    with pytest.raises(subgrade.InputError, match="F_max"):
        sim.run(out=str(tmp_path / "z"), quiet=True)
    assert not (tmp_path / "z").exists()  # nothing written on bad input
    bad = tmp_path / "bad.toml"
    bad.write_text("[loading]\nF_max = = 3\n")
    with pytest.raises(subgrade.InputError, match="bad.toml"):
        subgrade.PlateLoad(config=str(bad))


def test_io_errors(tmp_path):
    with pytest.raises(subgrade.IoError, match="nothere.toml") as e:
        subgrade.PlateLoad(config=str(tmp_path / "nothere.toml"))
    assert isinstance(e.value, OSError)
    with pytest.raises(subgrade.IoError):
        subgrade.read_results(str(tmp_path / "nofolder"))


def test_simulation_error(tmp_path):
    # A plate load far beyond what the layer carries (0.9 MN, just under the largest F_max the
    # input check accepts), applied in 0.01 s: the plate sinks through the particles and the health
    # check stops the run, as plate-load's exit status 3.
    sim = subgrade.PlateLoad(preset="tiny", set={"loading.F_max": 9.0e5, "loading.ramp_time": 0.01})
    with pytest.raises(subgrade.SimulationError, match="unhealthy"):
        sim.run(out=str(tmp_path / "boom"), scenario="fixed", quiet=True)


def test_set_values_reach_the_config():
    import numpy as np

    sim = subgrade.PlateLoad(preset="tiny", set={"loading.F_max": np.float64(12345.5),
                                                 "output.threads": 1,
                                                 "loading.protocol": "din18134"})
    toml = sim.toml
    assert "F_max = 12345.5 " in toml
    assert "threads = 1 " in toml
    assert 'protocol = "din18134"' in toml
    info = sim.check(out="unused-folder")
    assert info["particles"] > 100 and info["dt"] > 0
    assert not os.path.exists("unused-folder")
