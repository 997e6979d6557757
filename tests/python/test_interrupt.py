"""Ctrl-C during PlateLoad.run: a real SIGINT, or an exception raised by the progress callable,
stops the run after the current step with the CLI's checkpoint, then is raised in Python."""

import os
import signal
import time

import pytest

import subgrade

FAST_PROGRESS = {"output.progress_interval": 0.01}  # [s] of wall time: a call within a second


def test_sigint_stops_with_checkpoint(tmp_path):
    out = tmp_path / "out"
    sim = subgrade.PlateLoad(preset="tiny", set=FAST_PROGRESS)
    seen = []

    def progress(p):
        seen.append(p)
        if len(seen) == 1:
            os.kill(os.getpid(), signal.SIGINT)  # as Ctrl-C in a terminal

    with pytest.raises(KeyboardInterrupt):
        sim.run(out=str(out), progress=progress, quiet=True)
    assert seen[0]["label"] == "settling"
    assert (out / "settling.ckpt").stat().st_size > 0
    assert not (out / "settled.ckpt").exists()


def test_exception_in_progress_stops_and_is_raised(tmp_path):
    out = tmp_path / "out"
    sim = subgrade.PlateLoad(preset="tiny", set=FAST_PROGRESS)

    def progress(p):
        raise ValueError("stop here")

    with pytest.raises(ValueError, match="stop here"):
        sim.run(out=str(out), progress=progress, quiet=True)
    assert (out / "settling.ckpt").exists()


def test_sigint_without_progress_callable(tmp_path):
    import threading

    out = tmp_path / "out"
    sim = subgrade.PlateLoad(preset="tiny")
    # SIGINT once the settling is stepping (its first ParaView frame is written), not after a
    # fixed delay: on a loaded machine the set-up alone can outlast any delay.
    stop = threading.Event()

    def interrupt_when_stepping():
        deadline = time.monotonic() + 120.0
        while not stop.is_set() and time.monotonic() < deadline:
            frames = out / "settling" / "frames"
            if frames.is_dir() and any(frames.iterdir()):
                time.sleep(0.2)
                os.kill(os.getpid(), signal.SIGINT)
                return
            time.sleep(0.05)

    watcher = threading.Thread(target=interrupt_when_stepping, daemon=True)
    watcher.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            sim.run(out=str(out), quiet=True)
    finally:
        stop.set()
        watcher.join()
    assert (out / "settling.ckpt").exists()
