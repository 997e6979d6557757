"""The table of bench/yade/cross_code.sh: plate settlement at 17.4 kN and at t = T_END, Yade against
subgrade, per seed and eta, from OUT/seedS/{yade_etaE_dtDT.csv, subgrade_etaE/fixed/timeseries.csv}.

Usage: python3 bench/yade/cross_code_table.py OUT T_END "ETAS" DT SEED...   (DT: Yade's step as named)

Both files have the columns t_s [s], F_N [N], plate_settlement_m [m, positive down since t_ref]
(Yade files written before the unit suffixes: t, F, plate_settlement), one row
every 0.01 s; the settlement at 17.4 kN is interpolated linearly in F on the ramp, that at T_END
linearly in t. The difference is (subgrade - Yade) / Yade.
"""
import csv
import os
import sys

F_READ = 17400.0  # [N]


def rows(path):
    with open(path) as f:
        table = list(csv.DictReader(f))
    names = ("t_s", "F_N", "plate_settlement_m")
    if table and "t_s" not in table[0]:
        names = ("t", "F", "plate_settlement")  # a Yade file of the script before the suffixes
    return [tuple(float(r[n]) for n in names) for r in table]


def at(rs, col, x):
    """plate_settlement_m where column col (0 t, 1 F) first reaches x, interpolated; None if never."""
    for a, b in zip(rs, rs[1:]):
        if a[col] <= x <= b[col] and b[col] > a[col]:
            w = (x - a[col]) / (b[col] - a[col])
            return a[2] + w * (b[2] - a[2])
    return None


def mm(v):
    return "-" if v is None else "%.2f" % (v * 1e3)


def pct(a, b):
    return "-" if a is None or b is None or b == 0 else "%+.1f %%" % (100.0 * (a - b) / b)


def main(argv):
    out, t_end, etas, dt, seeds = argv[1], float(argv[2]), argv[3].split(), argv[4], argv[5:]
    print("| seed | eta | Yade, 17.4 kN [mm] | subgrade, 17.4 kN [mm] | difference | "
          "Yade, t = %g s [mm] | subgrade, t = %g s [mm] | difference |" % (t_end, t_end))
    print("|---|---|---|---|---|---|---|---|")
    worst, pairs = 0.0, 0
    for s in seeds:
        for e in etas:
            yf = os.path.join(out, "seed" + s, "yade_eta%s_dt%s.csv" % (e, dt))
            sf = os.path.join(out, "seed" + s, "subgrade_eta%s" % e, "fixed", "timeseries.csv")
            y = rows(yf) if os.path.exists(yf) else []
            g = rows(sf) if os.path.exists(sf) else []
            y1, g1 = at(y, 1, F_READ), at(g, 1, F_READ)
            # The last row may fall a step short of T_END: read it there if so.
            y2 = at(y, 0, t_end) if y and y[-1][0] >= t_end else (y[-1][2] if y and y[-1][0] > t_end - 0.011 else None)
            g2 = at(g, 0, t_end)
            if y1 is not None and g1 is not None:
                worst = max(worst, abs(g1 - y1) / y1)
                pairs += 1
            print("| %s | %s | %s | %s | %s | %s | %s | %s |"
                  % (s, e, mm(y1), mm(g1), pct(g1, y1), mm(y2), mm(g2), pct(g2, y2)))
    if pairs == 0:
        print("\nno pair complete yet: nothing to compare at 17.4 kN (acceptance 5 %)")
    else:
        print("\nlargest difference at 17.4 kN over %d of %d pairs: %.1f %% (acceptance 5 %%)"
              % (pairs, len(seeds) * len(etas), 100.0 * worst))


if __name__ == "__main__":
    main(sys.argv)
