#!/usr/bin/env python3
"""Runs the tiny plate load test preset through subgrade.PlateLoad (about half a minute) and
plots, with matplotlib's Agg backend, the plate settlement against time of both scenarios
(settlement.png) and the map of the tile forces at the end (tile_forces.png).

  PYTHONPATH=build/python python3 examples/tiny_plate.py --out out/tiny-py
"""

import argparse
import os
import sys

import numpy as np

import subgrade


def progress(p):
    print(f"  [{p['label']}] t = {p['t']:.3f} s of {p['t_end']:.3f} s "
          f"({100 * p['fraction']:.0f} %, ETA {p['eta']:.0f} s)", file=sys.stderr)


def plot(results, out):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    os.makedirs(out, exist_ok=True)
    fig, ax = plt.subplots(figsize=(6, 4))
    for name, r in results.items():
        ts = r.timeseries
        t = ts["t_s"]  # column names carry their SI unit (docs/outputs.md)
        s = ts["plate_settlement_m"]  # positive down
        ax.plot(t, s * 1e3, label=name)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("plate settlement [mm]")
    ax.legend()
    fig.tight_layout()
    pngs = [os.path.join(out, "settlement.png")]
    fig.savefig(pngs[0], dpi=120)

    fig, axes = plt.subplots(1, len(results), figsize=(5 * len(results), 4), squeeze=False)
    for ax, (name, r) in zip(axes[0], results.items()):
        tiles = r.tiles
        i, j = tiles["i"].astype(int), tiles["j"].astype(int)
        f = tiles["force_N"]  # the layer's vertical force on each tile, positive down
        grid = np.full((j.max() + 1, i.max() + 1), np.nan)
        grid[j, i] = f
        im = ax.imshow(grid, origin="lower", cmap="viridis")
        ax.set_title(f"{name}: tile forces [N]")
        ax.set_xlabel("i")
        ax.set_ylabel("j")
        fig.colorbar(im, ax=ax)
    fig.tight_layout()
    pngs.append(os.path.join(out, "tile_forces.png"))
    fig.savefig(pngs[1], dpi=120)
    return pngs


def main(out, threads=None, progress=progress):
    sim = subgrade.PlateLoad(preset="tiny")
    info = sim.check(out=out, threads=threads)
    print(f"tiny: {info['particles']} particles, dt = {info['dt']:.4g} s")
    results = sim.run(out=out, threads=threads, progress=progress)
    for name, r in results.items():
        ts = r.timeseries
        s = ts["plate_settlement_m"]
        print(f"  {name:13s} final plate settlement {s[-1] * 1e3:.3f} mm")
    for p in plot(results, os.path.join(out, "plots")):
        print(f"wrote {p}")
    return results


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default="out/tiny-py", help="the result folder")
    ap.add_argument("--threads", type=int, default=None, help="as plate-load --threads")
    a = ap.parse_args()
    main(a.out, a.threads)
