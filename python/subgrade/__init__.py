"""subgrade: DEM granular layers on a viscoelastic (Burgers) foundation, from Python.

The C++ library behind the plate-load and soft-contact commands: the Burgers element, the
soft-contact validation and the plate load test, with results as numpy arrays. Units are SI
throughout (m, s, N, Pa). Documentation: docs/python.md.
"""

import os as _os

# A short OpenMP spin before a waiting thread sleeps, as the plate-load command uses: libgomp's
# default spins for milliseconds and slows two threads several times over when another program
# competes for the cores (docs/performance.md, "Under load"). libgomp reads it when it is loaded,
# so it takes effect only if no module loaded libgomp before this one; a policy the user chose is
# left alone.
if "OMP_WAIT_POLICY" not in _os.environ and "GOMP_SPINCOUNT" not in _os.environ:
    _os.environ["GOMP_SPINCOUNT"] = "1000"

from ._subgrade import (  # noqa: E402, F401
    Burgers,
    BurgersState,
    InputError,
    IoError,
    SimulationError,
    SubgradeError,
    __version__,
    soft_contact,
)
from ._subgrade import _PlateLoad  # noqa: E402
from .results import Results, ScenarioResults, read_csv, read_results  # noqa: E402, F401

__all__ = [
    "Burgers",
    "BurgersState",
    "InputError",
    "IoError",
    "PlateLoad",
    "Results",
    "ScenarioResults",
    "SimulationError",
    "SubgradeError",
    "read_csv",
    "read_results",
    "soft_contact",
]


class PlateLoad(_PlateLoad):
    """A plate load test configuration: a preset ("paper", "quick", "tiny") or a TOML file, with
    overrides as plate-load's --set (``set={"loading.F_max": 10000.0}``). Raises InputError for
    an unknown preset, key or value, IoError for an unreadable file.

    ``.check(scenario="both", out=..., threads=None)`` runs plate-load --check's checks and
    returns a dict (particles, dt [s], dt_rayleigh [s], steps, estimated_wall_seconds [s],
    estimated_bytes, reuses_specimen); nothing is written.
    """

    def __init__(self, preset=None, config=None, set=None):
        if preset is None and config is None:
            preset = "quick"
        super().__init__(preset=preset, config=None if config is None else str(config), set=set)

    def run(self, scenario="both", out="out/plate-load", threads=None, progress=None,
            resume=False, force=False, stop_at=0.0, quiet=False):
        """Runs as plate-load does (without rendering figures) into ``out`` and returns its
        Results. The GIL is released while stepping. ``threads``: as --threads (0 = all cores,
        None = output.threads). ``progress(dict)`` is called from the stepping thread at the
        progress lines' cadence (output.progress_interval [s]) with label, t [s], t_end [s],
        fraction, eta [s], steps, done. Ctrl-C (or an exception in ``progress``) stops the run
        after the current step with a checkpoint, then is raised; ``resume=True`` continues.
        ``stop_at`` [s]: as --stop-at. ``quiet``: no progress lines on stderr."""
        info = self._run(scenario, str(out), threads, progress, resume, force, float(stop_at),
                         quiet)
        results = read_results(out)
        results.info = info
        return results
