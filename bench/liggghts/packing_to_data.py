#!/usr/bin/env python3
"""Convert a subgrade packing file to a LIGGGHTS data file (atom_style granular).

    python3 packing_to_data.py PACKING L OUT.data [--density 2650] [--headroom H]

PACKING: text, one sphere per line "x y z r" [m]; blank lines and lines starting with '#' are
skipped (the format subgrade's readPackingFile reads). L: side of the square box [0, L]^2 [m].

OUT.data holds `N atoms`, `2 atom types` (1 = particles and floor, 2 = side walls: the walls'
material needs its own type although no atom has it), the box x, y in [0, L], z from r_max below
the floor to the top of the highest sphere plus the head room (default 0.2 L, the head room
subgrade's bench domain has), then the Atoms section `id type diameter density x y z`, every
sphere type 1, numbers written as Python's repr (shortest text that reads back exactly).

Accepted: centres in [0, L]^2 above the floor z = 0, and spheres that protrude through a wall or the floor by at most 5 % of their radius, as a settled
bed does (it touches the floor and the walls with small overlaps); larger protrusions are an
error. Sphere-sphere overlaps are not checked (a settled bed has them). Standard library only.
Exit status: 0 written, 2 bad input (nothing written), 1 the file could not be written.
"""
import argparse
import math
import os
import sys
import tempfile

MAX_PROTRUSION = 0.05  # of the radius: a settled bed's contact overlaps are far below this
MAX_BAD_LINES = 10


def read_packing(path):
    spheres, bad, n_bad = [], [], 0
    with open(path, "r", encoding="utf-8", errors="replace") as f:
        for line_no, line in enumerate(f, 1):
            s = line.strip()
            if not s or s.startswith("#"):
                continue
            fields = s.split()
            problem = None
            if len(fields) != 4:
                problem = "expected 4 numbers x y z r [m], found %d fields" % len(fields)
            else:
                try:
                    v = [float(t) for t in fields]
                except ValueError:
                    problem = "not a number"
                else:
                    if not all(math.isfinite(t) for t in v):
                        problem = "not finite"
                    elif v[3] <= 0.0:
                        problem = "radius r = %r m, must be > 0" % v[3]
            if problem:
                n_bad += 1
                if len(bad) < MAX_BAD_LINES:
                    bad.append("%s line %d: %s: '%s'" % (path, line_no, problem, s))
                continue
            spheres.append(tuple(v))
    if n_bad > len(bad):
        bad.append("... %d bad lines in all" % n_bad)
    return spheres, bad


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("packing", help="packing file, x y z r per line [m]")
    ap.add_argument("L", type=float, help="box side L [m]")
    ap.add_argument("out", help="LIGGGHTS data file to write")
    ap.add_argument("--density", type=float, default=2650.0, help="particle density [kg/m^3] (2650)")
    ap.add_argument("--headroom", type=float, default=None,
                    help="box top above the highest sphere [m] (default 0.2 L)")
    a = ap.parse_args(argv)

    L = a.L
    if not (math.isfinite(L) and L > 0.0):
        print("packing_to_data: L = %r is invalid: allowed finite > 0" % L, file=sys.stderr)
        return 2
    if not (math.isfinite(a.density) and a.density > 0.0):
        print("packing_to_data: --density = %r is invalid: allowed finite > 0" % a.density, file=sys.stderr)
        return 2
    headroom = 0.2 * L if a.headroom is None else a.headroom
    if not (math.isfinite(headroom) and headroom > 0.0):
        print("packing_to_data: --headroom = %r is invalid: allowed finite > 0" % headroom, file=sys.stderr)
        return 2
    try:
        spheres, bad = read_packing(a.packing)
    except OSError as e:
        print("packing_to_data: cannot read %s: %s" % (a.packing, e.strerror), file=sys.stderr)
        return 2
    if not spheres and not bad:
        bad.append("%s: no spheres" % a.packing)

    r_min = min((s[3] for s in spheres), default=0.0)
    r_max = max((s[3] for s in spheres), default=0.0)
    z_top = max((s[2] + s[3] for s in spheres), default=0.0)
    zlo, zhi = -r_max, z_top + headroom
    max_protrusion = 0.0  # largest overlap with a wall or the floor, as a fraction of r
    n_protruding = 0
    for i, (x, y, z, r) in enumerate(spheres, 1):
        if not (0.0 <= x <= L and 0.0 <= y <= L and z > 0.0):
            if len(bad) < MAX_BAD_LINES:
                bad.append("sphere %d at (%r, %r, %r) r = %r: centre outside the box [0, %r]^2 above z = 0"
                           % (i, x, y, z, r, L))
            continue
        p = max(r - x, x + r - L, r - y, y + r - L, r - z)  # > 0: protrudes through a wall/floor
        if p > 0.0:
            n_protruding += 1
            max_protrusion = max(max_protrusion, p / r)
            if p > MAX_PROTRUSION * r and len(bad) < MAX_BAD_LINES:
                bad.append("sphere %d at (%r, %r, %r) r = %r protrudes %.3g r through a wall or the floor "
                           "(allowed %.3g r)" % (i, x, y, z, r, p / r, MAX_PROTRUSION))
    if bad:
        for b in bad:
            print("packing_to_data: " + b, file=sys.stderr)
        return 2

    lines = [
        "LIGGGHTS data file from %s (subgrade packing, box L = %r m, density %r kg/m^3)"
        % (os.path.basename(a.packing), L, a.density),
        "",
        "%d atoms" % len(spheres),
        "2 atom types",
        "",
        "%r %r xlo xhi" % (0.0, L),
        "%r %r ylo yhi" % (0.0, L),
        "%r %r zlo zhi" % (zlo, zhi),
        "",
        "Atoms",
        "",
    ]
    for i, (x, y, z, r) in enumerate(spheres, 1):
        lines.append("%d 1 %r %r %r %r %r" % (i, 2.0 * r, a.density, x, y, z))
    text = "\n".join(lines) + "\n"
    out_dir = os.path.dirname(os.path.abspath(a.out))
    try:
        fd, tmp = tempfile.mkstemp(prefix=".packing_to_data.", dir=out_dir)
        with os.fdopen(fd, "w") as f:
            f.write(text)
        os.chmod(tmp, 0o644)
        os.replace(tmp, a.out)
    except OSError as e:
        print("packing_to_data: cannot write %s: %s" % (a.out, e.strerror), file=sys.stderr)
        try:
            os.unlink(tmp)
        except (OSError, NameError):
            pass
        return 1
    print("packing_to_data: wrote %s: %d spheres, r in [%.6g, %.6g] m, top %.6g m, box [0, %g]^2 x [%.6g, %.6g] m%s"
          % (a.out, len(spheres), r_min, r_max, z_top, L, zlo, zhi,
             ", %d spheres touch a wall or the floor (max overlap %.3g r)" % (n_protruding, max_protrusion)
             if n_protruding else ""))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
