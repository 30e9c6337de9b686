#!/usr/bin/env python3
"""quality_study.py OUT_DIR: reads the HAND_CONTACTS/OBJECT/OBJECT.lc.tsv tables that
scripts/quality_study.sh writes (one row per grasp: shake verdict, robust measures, the load
capacity of each variant) and prints, per object and hand, the Spearman rank correlation of each
quality with shake survival (ties: average ranks), their mean over the lists with mixed outcomes,
the pooled survival above thresholds, and the largest threshold on each variant that rejects at
most 2 % of the grasps that hold (with the share of all grasps it rejects). Standard library only."""
import csv
import glob
import math
import os
import sys


def ranks(x):
    order = sorted(range(len(x)), key=lambda i: x[i])
    r = [0.0] * len(x)
    i = 0
    while i < len(order):  # ties: the average rank
        j = i
        while j + 1 < len(order) and x[order[j + 1]] == x[order[i]]:
            j += 1
        for k in range(i, j + 1):
            r[order[k]] = (i + j) / 2.0
        i = j + 1
    return r


def pearson(a, b):
    n = len(a)
    ma, mb = sum(a) / n, sum(b) / n
    sab = sum((u - ma) * (v - mb) for u, v in zip(a, b))
    saa = sum((u - ma) ** 2 for u in a)
    sbb = sum((v - mb) ** 2 for v in b)
    return sab / math.sqrt(saa * sbb) if saa > 0 and sbb > 0 else float("nan")


def spearman(x, y):
    return pearson(ranks(x), ranks(y))


def mean(v):
    return sum(v) / len(v)


def read(path):
    with open(path) as f:
        rows = list(csv.DictReader(f, delimiter="\t"))
    return [r for r in rows if r["shaken"] == "1"]


FIXED = ("fuse", "ftau", "rank", "frame", "shaken", "pass", "drift_mm", "epsilon_fine", "curvature_quality", "robustness", "contacts")


def load(out):
    tables = sorted(glob.glob(os.path.join(out, "*", "*", "*.lc.tsv")))
    if not tables:
        sys.exit("quality_study.py: no */*/*.lc.tsv under " + out)
    variants, lists = None, []
    for t in tables:
        rows = read(t)
        if not rows:
            continue
        if variants is None:
            variants = [k for k in rows[0].keys() if k not in FIXED]
        case = os.path.basename(os.path.dirname(os.path.dirname(t)))
        obj = os.path.basename(os.path.dirname(t))
        y = [float(r["pass"]) for r in rows]
        q = {"robust": [float(r["epsilon_fine"]) * max(float(r["curvature_quality"]), 1e-9) ** 0.1 for r in rows]}
        for v in variants:
            q[v] = [float(r[v]) for r in rows]
        # the holding order as one score: the capacity, ties by the robust score
        rr = ranks(q["robust"])
        q["holding"] = [a + 1e-9 * b / len(rows) for a, b in zip(q["base"], rr)]
        # combinations tried: the product with the robust score; the capacity saturated at c
        # (beyond it, the robust order decides)
        q["x_robust"] = [a * b for a, b in zip(q["base"], q["robust"])]
        if "fuse" in rows[0]:  # the spring model's friction use and torque (bench experiment)
            fu = [float(r["fuse"]) for r in rows]
            ft = [float(r["ftau"]) for r in rows]
            q["-fuse"] = [-a if a < 1e300 else -1e300 for a in fu]
            q["spring"] = [min(1 / a if a > 0 else 1e9, 1.0 / b if b > 0 else 1e9) for a, b in zip(fu, ft)]
            q["cap_spr"] = [min(c, m) for c, m in zip(q["base"], q["spring"])]
            q["capxspr"] = [c * m for c, m in zip(q["base"], q["spring"])]
        for c in (1.0, 2.0):
            q["sat%g" % c] = [min(a, c) + 1e-9 * b / len(rows) for a, b in zip(q["base"], rr)]
        lists.append((case, obj, y, q))
    return variants, lists


def fmt(s):
    return "%8s" % "-" if math.isnan(s) else "%+8.3f" % s


def main(out):
    variants, lists = load(out)
    names = ["robust", "holding"] + [v for v in variants if v != "base"] + ["x_robust", "sat1", "sat2"] + (["-fuse", "spring", "cap_spr", "capxspr"] if "-fuse" in lists[0][3] else []) + ["ceiling"]
    print("%-20s %-14s %5s %5s " % ("hand", "object", "n", "hold") + " ".join("%8s" % n for n in names))
    per = {n: {} for n in names}
    for case, obj, y, q in lists:
        cells = []
        # a perfect predictor without ties (the holding grasps all above, in any order): the largest
        # correlation a continuous quality can reach at the list's survival rate, sqrt(3 p (1 - p))
        q["ceiling"] = [b + 1e-6 * i / len(y) for i, b in enumerate(y)]
        for n in names:
            s = spearman(q[n], y)
            cells.append(fmt(s))
            if not math.isnan(s):
                per[n][(case, obj)] = s
        print("%-20s %-14s %5d %5d " % (case, obj, len(y), int(sum(y))) + " ".join(cells))
    print("%-20s %-14s %5d %5d " % ("mean (mixed lists)", "", sum(len(l[2]) for l in lists), sum(int(sum(l[2])) for l in lists))
          + " ".join(fmt(mean(list(per[n].values()))) if per[n] else "%8s" % "-" for n in names))
    for case in sorted({l[0] for l in lists}):
        cells = []
        for n in names:
            v = [s for (c, _), s in per[n].items() if c == case]
            cells.append(fmt(mean(v)) if v else "%8s" % "-")
        print("%-20s %-14s %5s %5s " % ("mean " + case, "", "", "") + " ".join(cells))
    # rejection before the shake: the largest threshold losing <= 2 % of the holding grasps (pooled)
    y = [v for l in lists for v in l[2]]
    held_n = int(sum(y))
    print("\nreject below a threshold (pooled over %d grasps, %d hold, %.1f %%):" % (len(y), held_n, 100 * held_n / len(y)))
    for n in ["base"] + [v for v in variants if v != "base"] + ["robust"]:
        x = [v for l in lists for v in l[3][n]]
        held = sorted(a for a, b in zip(x, y) if b == 1)
        if not held:
            continue
        t = held[int(math.floor(0.02 * len(held)))]  # at most 2 % of the holding grasps lie below
        lost = sum(1 for a in held if a < t)
        above = [b for a, b in zip(x, y) if a >= t]
        print("  %-9s threshold %.4g: loses %d of %d holding grasps (%.1f %%), rejects %.1f %% of all; %.1f %% of the rest hold"
              % (n, t, lost, len(held), 100.0 * lost / len(held), 100.0 * sum(1 for a in x if a < t) / len(x),
                 100.0 * mean(above) if above else 0))
    for case in sorted({l[0] for l in lists}):
        x = [v for l in lists if l[0] == case for v in l[3]["base"]]
        yc = [v for l in lists if l[0] == case for v in l[2]]
        held = sorted(a for a, b in zip(x, yc) if b == 1)
        if held:
            t = held[int(math.floor(0.02 * len(held)))]
            print("  %-20s base threshold %.4g rejects %.1f %% of its %d grasps, loses %d of %d holding" % (
                case, t, 100.0 * sum(1 for a in x if a < t) / len(x), len(x), sum(1 for a in held if a < t), len(held)))
    x = [v for l in lists for v in l[3]["base"]]
    for t in (0.5, 1.0, 2.0):
        hi = [b for a, b in zip(x, y) if a >= t]
        lo = [b for a, b in zip(x, y) if a < t]
        print("  base >= %.1f: %d grasps, %.1f %% hold; below: %d, %.1f %% hold" % (
            t, len(hi), 100 * mean(hi) if hi else 0, len(lo), 100 * mean(lo) if lo else 0))


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: quality_study.py OUT_DIR")
    main(sys.argv[1])
