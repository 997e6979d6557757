# Yade 2023.02a script: the quick plate-load scene with the recipe of the cross-check, a measuring
# instrument for the cross-check with subgrade (never a dependency of the project).
#
#   yade -n -x bench/yade/plate_load_yade.py ETA OUT.csv [T_END [smoke]] [--packing FILE] [--dt S]
#        [--relax S] [--plate polyhedron|facets] [--diag T1,T2,...]
#
# Deposition mode (no --packing): Yade deposits its own layer from a cloud, e.g.
#   `yade -n -x bench/yade/plate_load_yade.py 0.05 out/yade_eta0.05.csv 4.0` (about 500,000 steps:
#   tens of minutes on one core); `... 0.05 /tmp/smoke.csv 0 smoke` checks the script.
# Import mode (--packing FILE): the layer is FILE, `x y z r` [m] per line ('#' lines skipped), e.g.
#   subgrade's DIR/specimen.txt (its layer at t_plate); `... 0.05 OUT.csv 4.0 --packing FILE`;
#   `... 0.05 /tmp/smoke.csv 0 smoke --packing FILE` checks it in a few thousand steps.
#
# Timeline [s] (deposition mode / import mode; times are the scene's, O.time + T_START):
#   0        deposition from the cloud, frictionless   /  -
#   1.48     -                                         /  the packing placed at rest (T_START),
#                                                         0.02 s of frictionless relaxation
#                                                         (--relax S: S s; 0 = placed at 1.5)
#   1.5      t_plate: friction 0.577 on every interaction (and new ones), the plate placed 1 mm
#            above the highest sphere under it (as subgrade's import places the specimen at 1.5)
#   2.0      t_ref: plate position stored, load ramp to 17,715 N in 1.78 s (17.4 kN at 3.748 s)
#   T_END    end of the hold (default 4.0)
#
# Scene (the quick preset): 1 m x 1 m funnel of frictionless walls, 40 x 40 fixed boxes
# 0.025 x 0.025 x 0.05 m with tops at z = 0, spheres with radii uniform in [0.02, 0.03] m (about
# 3,530 from the cloud), Table 1 materials; g = 10 m/s^2; Ip2_FrictMat_FrictMat_MindlinPhys
# (en = es = 0.5, krot = ktwist = 298 N m/rad, eta = ETA), Law2_ScGeom_MindlinPhys_Mindlin
# (includeMoment), NewtonIntegrator(damping=0), dt = 8.14e-6 s (0.25 of Yade's P-wave step;
# --dt S sets another); the 20-sided plate (diameter 0.3 m, 25 mm, vertices on the circle as
# subgrade's assets/plate.obj) of 10 kg, vertical translation only (blockedDOFs "xyXYZ"). The plate
# is one convex Polyhedra body (Ig2_Sphere_Polyhedra_ScGeom: one contact per sphere at the closest
# point of its surface, as subgrade's mesh plate; Hertz radius R/2 as on Yade's boxes);
# `--plate facets` builds it from geom.facetCylinder's 80 facets in a clump instead, where a sphere
# gets one contact per facet it touches: two on the rim (bottom and side facets share the edge),
# two near a radial edge of the bottom disc, up to 20 at its centre (docs/validation.md).
# --diag T1,T2,...: at those scene times, print the plate's contacts per sphere (count, force,
# depths), the plate's blockedDOFs, rotation and lateral shift, and each pair kind's contact
# parameters (tangensOfFrictionAngle, kr, ktw, maxBendPl, kn, ks).
# Writes t_s, F_N, plate_settlement_m (positive down, since t_ref) at t_ref + k 0.01 s to OUT.csv
# (OUT.csv.part while running, renamed when done); progress on stdout. A bad packing file: one
# line per problem on stderr, exit status 2, nothing written.
import math
import os
import sys
import time

from yade import pack, geom, utils, polyhedra_utils
from yade.wrapper import *  # noqa: F401,F403  (O, engines, materials)

L, NT, TH, H = 1.0, 40, 0.05, 1.6
MU = 0.577


def parseArgs(argv):
    opts = {"packing": None, "dt": 8.14e-6, "relax": 0.02, "plate": "polyhedron", "diag": None}
    pos = []
    k = 0
    while k < len(argv):
        a = argv[k]
        if a in ("--packing", "--dt", "--relax", "--plate", "--diag"):
            if k + 1 >= len(argv):
                sys.exit("plate_load_yade: %s needs a value" % a)
            opts[a[2:]] = argv[k + 1]
            k += 2
        else:
            pos.append(a)
            k += 1
    if opts["plate"] not in ("facets", "polyhedron"):
        print("plate_load_yade: --plate %s is invalid: allowed facets or polyhedron" % opts["plate"], file=sys.stderr)
        sys.exit(2)
    for key in ("dt", "relax"):
        try:
            opts[key] = float(opts[key])
        except ValueError:
            opts[key] = float("nan")
    if not (0.0 <= opts["relax"] <= 1.0):
        print("plate_load_yade: --relax %s is invalid: allowed 0 to 1 s" % opts["relax"], file=sys.stderr)
        sys.exit(2)
    if not (opts["dt"] > 0.0 and opts["dt"] < 1e-4):
        print("plate_load_yade: --dt %s is invalid: allowed 0 < dt < 1e-4 s" % opts["dt"], file=sys.stderr)
        sys.exit(2)
    opts["eta"] = float(pos[0]) if len(pos) > 0 else 0.05
    opts["out"] = pos[1] if len(pos) > 1 else "yade_plate.csv"
    opts["t_end"] = float(pos[2]) if len(pos) > 2 else 4.0
    opts["smoke"] = len(pos) > 3 and pos[3] == "smoke"
    return opts


def readPacking(path):
    """x y z r [m] per line; every problem on stderr, one line each, then exit 2."""
    problems, spheres = [], []
    try:
        lines = open(path).read().splitlines()
    except OSError as e:
        print("plate_load_yade: cannot read packing file '%s': %s" % (path, e.strerror), file=sys.stderr)
        sys.exit(2)
    for n, line in enumerate(lines, 1):
        s = line.strip()
        if not s or s.startswith("#"):
            continue
        f = s.split()
        try:
            v = [float(x) for x in f]
        except ValueError:
            v = []
        if len(f) != 4 or len(v) != 4 or not all(math.isfinite(x) for x in v):
            problems.append("line %d: expected 4 finite numbers x y z r [m], found '%s'" % (n, s))
        elif not (0.0 < v[3] < 0.5 * L):
            problems.append("line %d: r = %g m is invalid: allowed 0 < r < %g m" % (n, v[3], 0.5 * L))
        elif not (0.8 * v[3] <= min(v[0], v[1], L - v[0], L - v[1], v[2]) and v[2] + v[3] < H):
            # Spheres at rest press into the walls and tiles: up to the health limit, 20 % of r.
            problems.append("line %d: sphere at (%g, %g, %g) r = %g m is outside the box: allowed "
                            "0.8 r <= x, y <= %g - 0.8 r, 0.8 r <= z < %g - r" % (n, v[0], v[1], v[2], v[3], L, H))
        else:
            spheres.append(v)
    if not spheres and not problems:
        problems.append("no spheres")
    for p in problems[:20]:
        print("plate_load_yade: packing file '%s' %s" % (path, p), file=sys.stderr)
    if len(problems) > 20:
        print("plate_load_yade: packing file '%s': %d more problems" % (path, len(problems) - 20), file=sys.stderr)
    if problems:
        sys.exit(2)
    return spheres


A = parseArgs(sys.argv[1:])
ETA, OUT, T_END = A["eta"], A["out"], A["t_end"]
T_PLATE, T_REF, F_MAX, RAMP, T_RELAX = 1.5, 2.0, 17715.0, 1.78, A["relax"]
if A["smoke"]:  # the whole script in a few thousand steps
    T_PLATE, T_REF, RAMP, T_END, T_RELAX = 0.02, 0.03, 0.02, 0.06, 0.005
if not T_END > T_REF:
    print("plate_load_yade: T_END = %g s is invalid: allowed > t_ref = %g s" % (T_END, T_REF), file=sys.stderr)
    sys.exit(2)
packing = readPacking(A["packing"]) if A["packing"] else None
try:
    DIAG = sorted(float(x) for x in A["diag"].split(",")) if A["diag"] else []
except ValueError:
    DIAG = [float("nan")]
if not all(math.isfinite(x) and x >= 0.0 for x in DIAG):
    print("plate_load_yade: --diag %s is invalid: allowed comma-separated times >= 0 [s]" % A["diag"], file=sys.stderr)
    sys.exit(2)
T_START = T_PLATE - T_RELAX if packing else 0.0

grain = O.materials.append(FrictMat(young=1.0e9, poisson=0.25, frictionAngle=0.0, density=2650.0))
wallm = O.materials.append(FrictMat(young=210.0e9, poisson=0.25, frictionAngle=0.0, density=7800.0))
platem = O.materials.append(FrictMat(young=210.0e9, poisson=0.25, frictionAngle=0.0, density=7800.0))

s = L / NT
for j in range(NT):
    for i in range(NT):
        O.bodies.append(utils.box(((i + 0.5) * s, (j + 0.5) * s, -0.5 * TH), (0.5 * s, 0.5 * s, 0.5 * TH),
                                  fixed=True, material=grain))
for c, e in [((-0.025, 0.5, 0.5 * H), (0.025, 0.55, 0.5 * H + TH)), ((L + 0.025, 0.5, 0.5 * H), (0.025, 0.55, 0.5 * H + TH)),
             ((0.5, -0.025, 0.5 * H), (0.5, 0.025, 0.5 * H + TH)), ((0.5, L + 0.025, 0.5 * H), (0.5, 0.025, 0.5 * H + TH))]:
    O.bodies.append(utils.box(c, e, fixed=True, material=wallm))

if packing:
    for x, y, z, r in packing:  # at rest: velocities and contact histories zero
        O.bodies.append(utils.sphere((x, y, z), r, material=grain))
else:
    sp = pack.SpherePack()
    # r uniform in [0.02, 0.03]: rMean 0.025, rRelFuzz 0.2; 0.4 m x (1 - 0.40) / E[V] = about 3,530.
    sp.makeCloud((0.03, 0.03, 0.03), (L - 0.03, L - 0.03, H), rMean=0.025, rRelFuzz=0.2, num=3530, seed=1)
    sp.toSimulation(material=grain)
spheres = [b.id for b in O.bodies if isinstance(b.shape, Sphere)]
print("yade: %d spheres (%s), dt = %g s, eta = %g, scene time %g to %g s"
      % (len(spheres), "from " + A["packing"] if packing else "deposited from a cloud", A["dt"], ETA, T_START, T_END))

O.engines = [
    ForceResetter(),
    InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Box_Aabb(), Bo1_Facet_Aabb(), Bo1_Polyhedra_Aabb()]),
    InteractionLoop(
        [Ig2_Sphere_Sphere_ScGeom(), Ig2_Box_Sphere_ScGeom(), Ig2_Facet_Sphere_ScGeom(),
         Ig2_Sphere_Polyhedra_ScGeom()],
        [Ip2_FrictMat_FrictMat_MindlinPhys(en=0.5, es=0.5, krot=298.0, ktwist=298.0, eta=ETA)],
        [Law2_ScGeom_MindlinPhys_Mindlin(includeMoment=True)]),
    # The load is added between the contact forces and the integration (paper 2.1, d-e): a
    # PyRunner after NewtonIntegrator would add it after the step had used the forces.
    PyRunner(command="stage()", iterPeriod=1),
    NewtonIntegrator(damping=0.0, gravity=(0, 0, -10.0)),
]
O.dt = A["dt"]
state = {"ori0": None, "pos0": None, "plate": None, "z_ref": None, "k": 0, "out": None, "wall0": time.time(), "report": T_START}


def place_plate():
    # Friction on: every material and every existing interaction.
    for m in (grain, platem):
        O.materials[m].frictionAngle = math.atan(MU)
    for i in O.interactions:
        if i.isReal and hasattr(i.phys, "tangensOfFrictionAngle"):
            walls = [O.bodies[k].material.frictionAngle == 0.0 for k in (i.id1, i.id2)]
            if not any(walls):
                i.phys.tangensOfFrictionAngle = MU
    cx = cy = 0.5 * L
    top = max(O.bodies[k].state.pos[2] + O.bodies[k].shape.radius for k in spheres
              if math.hypot(O.bodies[k].state.pos[0] - cx, O.bodies[k].state.pos[1] - cy) < 0.15 + O.bodies[k].shape.radius)
    zc = top + 0.001 + 0.0125
    if A["plate"] == "polyhedron":
        # One convex body: Yade's sphere-polyhedron contact takes the closest point of the whole
        # surface, one contact per sphere (as subgrade's mesh plate).
        ring = [(0.15 * math.cos(2 * math.pi * k / 20), 0.15 * math.sin(2 * math.pi * k / 20)) for k in range(20)]
        verts = [(cx + x, cy + y, zc + dz) for x, y in ring for dz in (-0.0125, 0.0125)]
        cid = O.bodies.append(polyhedra_utils.polyhedra(O.materials[platem], v=verts, fixed=False))
        members = [cid]
    else:
        facets = geom.facetCylinder((cx, cy, zc), radius=0.15, height=0.025, segmentsNumber=20,
                                    wallMask=7, material=platem)
        # Facets are massless and a clump needs mass: give each member a share of the 10 kg first
        # (the clump's inertia is set afterwards to that of the solid plate).
        for f in facets:
            f.state.mass = 10.0 / len(facets)
            f.state.inertia = (1e-6, 1e-6, 1e-6)
        cid = O.bodies.appendClumped(facets)[0]
        members = [f.id for f in facets]
    b = O.bodies[cid]
    b.state.mass = 10.0
    b.state.inertia = (10.0 * (3 * 0.15 ** 2 + 0.025 ** 2) / 12.0,) * 2 + (10.0 * 0.15 ** 2 / 2.0,)
    # Body.dynamic = True clears blockedDOFs: set it first, or the plate is free to shift and tilt.
    b.dynamic = True
    b.state.blockedDOFs = "xyXYZ"  # vertical translation only
    assert b.state.blockedDOFs == "xyXYZ", b.state.blockedDOFs
    state["members"] = set(members)
    state["ori0"], state["pos0"] = Quaternion(b.state.ori), Vector3(b.state.pos)
    state["plate"] = cid
    print("yade: t = %.4f s, plate placed on the highest sphere under it (top %.5f m)" % (O.time + T_START, top))


def kind(k):
    if k in state.get("members", ()):
        return "plate"
    sh = O.bodies[k].shape
    if isinstance(sh, Sphere):
        return "sphere"
    return "wall" if O.bodies[k].material.id == wallm else "tile"


def diagnose(t):
    """Plate contacts per sphere, and a sample of the contact parameters per pair kind."""
    per, sample = {}, {}
    for i in O.interactions:
        if not i.isReal:
            continue
        ka, kb = kind(i.id1), kind(i.id2)
        pair = "-".join(sorted((ka, kb)))
        ph = i.phys
        if pair not in sample:
            sample[pair] = "tanphi %.4f kr %.4g ktw %.4g maxBendPl %.4g Rmean(eta) %.4g kn %.4g ks %.4g" % (
                ph.tangensOfFrictionAngle, ph.kr, ph.ktw, ph.maxBendPl, ph.maxBendPl / max(ETA, 1e-12),
                ph.kn, ph.ks)
        if "plate" in (ka, kb):
            sid = i.id2 if ka == "plate" else i.id1
            f = ph.normalForce + ph.shearForce
            e = per.setdefault(sid, [0, 0.0, 0.0, []])
            e[0] += 1
            e[1] += abs(f[2])
            e[2] += f.norm()
            e[3].append(i.geom.penetrationDepth)
    n = sum(e[0] for e in per.values())
    pb = O.bodies[state["plate"]]
    print("diag: t = %.4f s: %d plate interactions on %d spheres, sum |Fz| %.1f N; plate blockedDOFs '%s', "
          "rotation %.2e rad, angVel %.2e rad/s, xy shift %.2e m" % (
              t, n, len(per), sum(e[1] for e in per.values()), pb.state.blockedDOFs,
              (state["ori0"].conjugate() * pb.state.ori).toAxisAngle()[1],
              pb.state.angVel.norm(), math.hypot(pb.state.pos[0] - state["pos0"][0], pb.state.pos[1] - state["pos0"][1])))
    for sid, e in sorted(per.items(), key=lambda kv: -kv[1][1]):
        p = O.bodies[sid].state.pos
        print("diag:   sphere %d at (%.4f, %.4f, %.4f) r %.4f: %d contacts, |Fz| %.2f N, |F| %.2f N, depths %s" % (
            sid, p[0], p[1], p[2], O.bodies[sid].shape.radius, e[0], e[1], e[2], " ".join("%.3e" % d for d in e[3])))
    for pair, txt in sorted(sample.items()):
        print("diag:   %s: %s" % (pair, txt))
    sys.stdout.flush()


def stage():
    t = O.time + T_START
    if DIAG and t >= DIAG[0] - 1e-12 and state["plate"] is not None:
        diagnose(t)
        DIAG.pop(0)
    if t >= state["report"]:
        w = time.time() - state["wall0"]
        print("yade: t = %.3f s, %d steps, %.0f s wall, %.1f steps/s" % (t, O.iter, w, O.iter / max(w, 1e-9)))
        sys.stdout.flush()
        state["report"] += 0.1
    if state["plate"] is None and t >= T_PLATE:
        place_plate()
    if state["plate"] is None:
        return
    b = O.bodies[state["plate"]]
    if state["z_ref"] is None and t >= T_REF:
        state["z_ref"] = b.state.pos[2]
        state["out"] = open(OUT + ".part", "w")
        state["out"].write("t_s,F_N,plate_settlement_m\n")
    if state["z_ref"] is None:
        return
    F = F_MAX * min(1.0, (t - T_REF) / RAMP)
    O.forces.addF(state["plate"], (0, 0, -F))
    # Rows on the grid t_ref + k 0.01 s (the first step at or after each), as subgrade samples.
    if t >= T_REF + 0.01 * state["k"] - 1e-12:
        state["out"].write("%.6f,%.3f,%.9g\n" % (t, F, state["z_ref"] - b.state.pos[2]))
        state["out"].flush()
        state["k"] += 1
    if t >= T_END:
        state["out"].close()
        os.replace(OUT + ".part", OUT)
        print("yade: wrote %s (%d rows), %.0f s wall" % (OUT, state["k"], time.time() - state["wall0"]))
        O.pause()


O.run(wait=True)
