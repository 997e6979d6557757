# Yade 2023.02a script: the quick plate-load scene with the recipe of the cross-check, a measuring
# instrument for the cross-check with subgrade (never a dependency of the project).
#
#   yade -n -x bench/yade/plate_load_yade.py ETA OUT.csv [T_END [smoke]]
#   e.g. `yade -n -x bench/yade/plate_load_yade.py 0.05 out/yade_eta0.05.csv 4.0` (about 500,000
#   steps: tens of minutes on one core); `... 0.05 /tmp/smoke.csv 0 smoke` checks the script.
#
# Scene (the quick preset): 1 m x 1 m funnel of frictionless walls, 40 x 40 fixed boxes
# 0.025 x 0.025 x 0.05 m with tops at z = 0, about 3,530 spheres with radii uniform in
# [0.02, 0.03] m, Table 1 materials; deposition under g = 10 m/s^2 with friction 0 until 1.5 s,
# then friction 0.577 on every interaction (and new ones); Ip2_FrictMat_FrictMat_MindlinPhys
# (en = es = 0.5, krot = ktwist = 298 N m/rad, eta = ETA), Law2_ScGeom_MindlinPhys_Mindlin
# (includeMoment), NewtonIntegrator(damping=0), dt = 8.14e-6 s; the 20-sided plate (diameter
# 0.3 m, 25 mm) as clumped facets of 10 kg, vertical translation only, placed at 1.5 s on the
# highest sphere under it; positions stored at 2.0 s; load ramp to 17,715 N in 1.78 s, then held.
# Writes t, F, plate_settlement (m, positive down, since 2.0 s) every 0.01 s to OUT.csv.
import math
import sys

from yade import pack, geom, utils
from yade.wrapper import *  # noqa: F401,F403  (O, engines, materials)

ETA = float(sys.argv[1]) if len(sys.argv) > 1 else 0.05
OUT = sys.argv[2] if len(sys.argv) > 2 else "yade_plate.csv"
T_END = float(sys.argv[3]) if len(sys.argv) > 3 else 4.0
L, NT, TH = 1.0, 40, 0.05
T_PLATE, T_REF, F_MAX, RAMP = 1.5, 2.0, 17715.0, 1.78
if len(sys.argv) > 4 and sys.argv[4] == "smoke":  # the whole script in a few thousand steps
    T_PLATE, T_REF, RAMP, T_END = 0.02, 0.03, 0.02, 0.06
MU = 0.577

grain = O.materials.append(FrictMat(young=1.0e9, poisson=0.25, frictionAngle=0.0, density=2650.0))
wallm = O.materials.append(FrictMat(young=210.0e9, poisson=0.25, frictionAngle=0.0, density=7800.0))
platem = O.materials.append(FrictMat(young=210.0e9, poisson=0.25, frictionAngle=0.0, density=7800.0))

s = L / NT
for j in range(NT):
    for i in range(NT):
        O.bodies.append(utils.box(((i + 0.5) * s, (j + 0.5) * s, -0.5 * TH), (0.5 * s, 0.5 * s, 0.5 * TH),
                                  fixed=True, material=grain))
H = 1.6
for c, e in [((-0.025, 0.5, 0.5 * H), (0.025, 0.55, 0.5 * H + TH)), ((L + 0.025, 0.5, 0.5 * H), (0.025, 0.55, 0.5 * H + TH)),
             ((0.5, -0.025, 0.5 * H), (0.5, 0.025, 0.5 * H + TH)), ((0.5, L + 0.025, 0.5 * H), (0.5, 0.025, 0.5 * H + TH))]:
    O.bodies.append(utils.box(c, e, fixed=True, material=wallm))

sp = pack.SpherePack()
# r uniform in [0.02, 0.03]: rMean 0.025, rRelFuzz 0.2; 0.4 m x (1 - 0.40) / E[V] = about 3,530.
n = sp.makeCloud((0.03, 0.03, 0.03), (L - 0.03, L - 0.03, H), rMean=0.025, rRelFuzz=0.2, num=3530, seed=1)
sp.toSimulation(material=grain)
spheres = [b.id for b in O.bodies if isinstance(b.shape, Sphere)]
print("yade: %d spheres" % len(spheres))

O.engines = [
    ForceResetter(),
    InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Box_Aabb(), Bo1_Facet_Aabb()]),
    InteractionLoop(
        [Ig2_Sphere_Sphere_ScGeom(), Ig2_Box_Sphere_ScGeom(), Ig2_Facet_Sphere_ScGeom()],
        [Ip2_FrictMat_FrictMat_MindlinPhys(en=0.5, es=0.5, krot=298.0, ktwist=298.0, eta=ETA)],
        [Law2_ScGeom_MindlinPhys_Mindlin(includeMoment=True)]),
    # The load is added between the contact forces and the integration (paper 2.1, d-e): a
    # PyRunner after NewtonIntegrator would add it after the step had used the forces.
    PyRunner(command="stage()", iterPeriod=1),
    NewtonIntegrator(damping=0.0, gravity=(0, 0, -10.0)),
]
O.dt = 8.14e-6
state = {"plate": None, "z_ref": None, "rows": [], "next": 0.0}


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
    facets = geom.facetCylinder((cx, cy, top + 0.001 + 0.0125), radius=0.15, height=0.025, segmentsNumber=20,
                                wallMask=7, material=platem)
    # Facets are massless and a clump needs mass: give each member a share of the 10 kg first
    # (the clump's inertia is set afterwards to that of the solid plate).
    for f in facets:
        f.state.mass = 10.0 / len(facets)
        f.state.inertia = (1e-6, 1e-6, 1e-6)
    cid = O.bodies.appendClumped(facets)[0]
    b = O.bodies[cid]
    b.state.mass = 10.0
    b.state.inertia = (10.0 * (3 * 0.15 ** 2 + 0.025 ** 2) / 12.0,) * 2 + (10.0 * 0.15 ** 2 / 2.0,)
    b.state.blockedDOFs = "xyXYZ"  # vertical translation only
    b.dynamic = True
    state["plate"] = cid


def stage():
    t = O.time
    if state["plate"] is None and t >= T_PLATE:
        place_plate()
    if state["plate"] is None:
        return
    b = O.bodies[state["plate"]]
    if state["z_ref"] is None and t >= T_REF:
        state["z_ref"] = b.state.pos[2]
    if state["z_ref"] is None:
        return
    F = F_MAX * min(1.0, (t - T_REF) / RAMP)
    O.forces.addF(state["plate"], (0, 0, -F))
    if t >= state["next"]:
        state["rows"].append((t, F, state["z_ref"] - b.state.pos[2]))
        state["next"] = t + 0.01
    if t >= T_END:
        with open(OUT, "w") as f:
            f.write("t,F,plate_settlement\n")
            for r in state["rows"]:
                f.write("%.6f,%.3f,%.9g\n" % r)
        O.pause()


O.run(wait=True)
