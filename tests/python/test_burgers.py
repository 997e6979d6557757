"""subgrade.Burgers: the C++ stepper against closed forms written here (creep compliance,
complex stiffness), its state, step_many and the negative-disables rule."""

import cmath
import math

import numpy as np
import pytest

import subgrade

F0 = 100.0  # [N]


def creep_closed_form(k1, c1, k2, c2, t):
    """u(t)/F0 of the relaxed element under F0 from t = 0: the series compliances [m/N]."""
    j = 0.0 if math.isinf(k1) else 1.0 / k1
    if c1 > 0:
        j += t / c1
    if c2 > 0:
        j += -math.expm1(-k2 * t / c2) / k2
    return j


def creep_by_stepping(b, dt, steps):
    """Force-controlled creep through the C++ stepper: each step solves the affine F(u) = F0."""
    st = subgrade.BurgersState()
    st.u_prev = F0 * creep_closed_form(b.k1, b.c1, b.k2, b.c2, 0.0)
    b.state = st
    us = []
    for _ in range(steps):
        u = (F0 - b.peek(0.0, dt)) / b.effective_stiffness(dt)
        assert b.step(u, dt) == pytest.approx(F0, rel=1e-9)
        us.append(u)
    return np.array(us)


CASES = {
    "burgers": (2.0e4, 5.0e4, 1.0e4, 1.0e3),
    "zener": (1.0e4, -1.0, 1.0e4, 1.0e3),
    "maxwell": (1.0e4, 2.0e3, 1.0e4, -1.0),
    "kelvin-voigt": (math.inf, -1.0, 1.0e4, 1.0e3),
    "elastic": (1.0e4, -1.0, 5.0e3, -1.0),
}


@pytest.mark.parametrize("model", sorted(CASES))
def test_creep_matches_closed_form(model):
    k1, c1, k2, c2 = CASES[model]
    b = subgrade.Burgers(k1, c1, k2, c2)
    assert b.model == model
    dt, steps = 1.0e-3, 500
    u = creep_by_stepping(b, dt, steps)
    t = dt * np.arange(1, steps + 1)
    ref = np.array([F0 * creep_closed_form(k1, c1, k2, c2, x) for x in t])
    # The propagator is exact for piecewise-linear u; force control makes it second order in dt.
    assert np.max(np.abs(u - ref)) <= 2e-3 * np.max(np.abs(ref))
    # The module's own closed form is the same function.
    assert b.creep_compliance(t) == pytest.approx(ref / F0, rel=1e-12)
    assert b.creep_compliance(0.25) == pytest.approx(creep_closed_form(k1, c1, k2, c2, 0.25))


def test_creep_converges_with_dt():
    k1, c1, k2, c2 = CASES["burgers"]
    errs = []
    for dt in (4e-3, 2e-3, 1e-3):
        b = subgrade.Burgers(k1, c1, k2, c2)
        steps = int(round(0.5 / dt))
        u = creep_by_stepping(b, dt, steps)
        errs.append(abs(u[-1] - F0 * creep_closed_form(k1, c1, k2, c2, 0.5)))
    assert errs[1] < errs[0] and errs[2] < errs[1]


def test_complex_stiffness_closed_form():
    k1, c1, k2, c2 = CASES["burgers"]
    b = subgrade.Burgers(k1, c1, k2, c2)
    for w in (0.1, 1.0, 10.0, 100.0):
        j = 1 / k1 + 1 / (1j * w * c1) + 1 / (k2 + 1j * w * c2)
        assert b.complex_stiffness(w) == pytest.approx(1 / j, rel=1e-12)
    z = subgrade.Burgers(1e4, -1.0, 1e4, 1e3)
    assert z.complex_stiffness(0.0) == pytest.approx(5e3)  # springs in series at rest
    assert cmath.isfinite(z.complex_stiffness(1e6))


def test_harmonic_steady_state_matches_complex_stiffness():
    """Driven by u = sin(w t), the stepped force tends to |K*| sin(w t + arg K*) once the
    start's transient has decayed (relaxation times about 0.1 s here)."""
    k1, c1, k2, c2 = 2.0e4, 2.0e3, 1.0e4, 1.0e3
    b = subgrade.Burgers(k1, c1, k2, c2)
    w, dt = 20.0, 1e-4
    t = dt * np.arange(1, 40001)
    f = b.step_many(np.sin(w * t), dt)
    k = b.complex_stiffness(w)
    tail = t > 3.0
    expect = abs(k) * np.sin(w * t[tail] + cmath.phase(k))
    assert np.max(np.abs(f[tail] - expect)) < 2e-3 * abs(k)


def test_step_many_equals_step_and_keeps_state():
    b1 = subgrade.Burgers(*CASES["burgers"])
    b2 = subgrade.Burgers(*CASES["burgers"])
    u = np.linspace(0.0, 1e-3, 101)
    many = b1.step_many(u, 1e-3)
    one = np.array([b2.step(x, 1e-3) for x in u])
    assert np.array_equal(many, one)  # bitwise: the same C++ loop
    assert b1.force == one[-1]
    s1, s2 = b1.state, b2.state
    assert (s1.s, s1.z, s1.u_prev) == (s2.s, s2.z, s2.u_prev)
    assert s1.u_prev == 1e-3
    b1.reset()
    assert (b1.state.s, b1.state.z, b1.state.u_prev, b1.force) == (0.0, 0.0, 0.0, 0.0)


def test_dt_change_rebuilds_the_propagator():
    b = subgrade.Burgers(*CASES["zener"])
    b.step(1e-3, 1e-3)
    assert b.effective_stiffness(1e-3) != b.effective_stiffness(1e-1)
    # Elastic: force k1 u whatever dt.
    e = subgrade.Burgers(1e4, -1.0, 1.0, -1.0)
    assert e.step(2e-3, 0.5) == pytest.approx(20.0)
    assert e.step(1e-3, 1e-6) == pytest.approx(10.0)


def test_negative_disables():
    assert subgrade.Burgers(1e4, -1, 1e4, -1).model == "elastic"
    assert subgrade.Burgers(1e4, 5, 1e4, -1).model == "maxwell"
    assert subgrade.Burgers(1e4, -1, 1e4, 5).model == "zener"
    assert subgrade.Burgers(1e4, 5, 1e4, 5).model == "burgers"
    assert subgrade.Burgers(math.inf, -1, 1e4, 5).model == "kelvin-voigt"
    z = subgrade.Burgers(1e4, -1, 1e4, 1e3)
    z.step_many(np.full(100, 1e-3), 1e-2)
    assert z.state.s == 0.0  # a switched-off dashpot stays at zero
    m = subgrade.Burgers(1e4, 1e3, 1e4, -1)
    m.step_many(np.full(100, 1e-3), 1e-2)
    assert m.state.z == 0.0
    assert "Burgers(k1=10000" in repr(z)
