#!/usr/bin/env python3
"""Fits k1, k2, c2 of a Zener support (Burgers element with c1 < 0: Maxwell dashpot off) to a
settlement-time curve under a constant load, with scipy.optimize through subgrade.Burgers.

The curve is synthetic: a Zener element with known parameters stepped by subgrade.Burgers under
F0, plus 1 % noise (fixed seed); pass --csv FILE with columns t [s] and settlement [m] to fit a
curve of your own. Prints the fit and writes zener_fit.png.

  PYTHONPATH=build/python python3 examples/fit_zener.py --out out/fit-zener
"""

import argparse
import os

import numpy as np
from scipy.optimize import least_squares

import subgrade

F0 = 500.0  # constant force on the support [N]
DT = 2.0e-3  # time step of the element [s]
TRUE = {"k1": 2.0e4, "k2": 8.0e3, "c2": 4.0e3}  # [N/m, N/m, N s/m] of the synthetic curve


def creep_curve(k1, k2, c2, t_end, dt=DT, force=F0):
    """Settlement [m] at t = dt, 2 dt, ... t_end [s] of a Zener support under a constant force
    [N] applied at t = 0: each step solves the element's affine F(u) = force for u."""
    b = subgrade.Burgers(k1, -1.0, k2, c2)
    st = subgrade.BurgersState(0.0, 0.0, force / k1)  # the spring's instant response at t = 0+
    b.state = st
    n = int(round(t_end / dt))
    u = np.empty(n)
    for i in range(n):
        u[i] = (force - b.peek(0.0, dt)) / b.effective_stiffness(dt)
        b.step(u[i], dt)
    return dt * np.arange(1, n + 1), u


def synthetic_curve(t_end=2.0, noise=0.01, seed=1):
    """The curve of TRUE plus relative Gaussian noise: t [s], settlement [m]."""
    t, u = creep_curve(TRUE["k1"], TRUE["k2"], TRUE["c2"], t_end)
    rng = np.random.default_rng(seed)
    return t, u * (1.0 + noise * rng.standard_normal(u.size))


def fit(t, u, dt=DT, force=F0):
    """Least-squares k1, k2 [N/m], c2 [N s/m] (log-parameters, so all stay positive)."""
    n = int(round(t[-1] / dt))
    grid = dt * np.arange(1, n + 1)

    def residual(x):
        k1, k2, c2 = np.exp(x)
        _, model = creep_curve(k1, k2, c2, grid[-1], dt, force)
        return (np.interp(t, grid, model) - u) / np.max(np.abs(u))

    u_end = u[-1]
    guess = np.log([force / u[0], force / (u_end - u[0]), force / (u_end - u[0]) * 0.5])
    r = least_squares(residual, guess, x_scale=1.0)
    k1, k2, c2 = np.exp(r.x)
    return {"k1": k1, "k2": k2, "c2": c2, "cost": r.cost, "evaluations": r.nfev}


def main(out, csv=None):
    if csv:
        data = np.genfromtxt(csv, delimiter=",", names=True)
        t, u = data[data.dtype.names[0]], data[data.dtype.names[1]]
    else:
        t, u = synthetic_curve()
    p = fit(t, u)
    print(f"Zener fit to {len(t)} points under F0 = {F0:g} N ({p['evaluations']} evaluations):")
    for k, unit in (("k1", "N/m"), ("k2", "N/m"), ("c2", "N s/m")):
        true = f" (true {TRUE[k]:.6g})" if not csv else ""
        print(f"  {k} = {p[k]:.6g} {unit}{true}")
    print(f"  retardation time c2/k2 = {p['c2'] / p['k2']:.4g} s")

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    os.makedirs(out, exist_ok=True)
    tf, uf = creep_curve(p["k1"], p["k2"], p["c2"], t[-1])
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(t, u * 1e3, ".", ms=2, label="data")
    ax.plot(tf, uf * 1e3, "-", label=f"Zener fit: k1={p['k1']:.3g}, k2={p['k2']:.3g} N/m, "
            f"c2={p['c2']:.3g} N s/m")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("settlement [mm]")
    ax.legend(fontsize=8)
    fig.tight_layout()
    png = os.path.join(out, "zener_fit.png")
    fig.savefig(png, dpi=120)
    print(f"wrote {png}")
    return p


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default="out/fit-zener", help="folder for zener_fit.png")
    ap.add_argument("--csv", help="t [s], settlement [m] columns with a header; default synthetic")
    a = ap.parse_args()
    main(a.out, a.csv)
