#!/usr/bin/env bash
# shake_study.sh [OUT_DIR] [FIRST] [HAND]: plans HAND (default sah; allegro works too) with the
# default job (surface frames, 640 chords x 8 rolls, robust ranking, min_epsilon 0 so that weak
# grasps are measured too) on 17 objects (the shipped box, cylinder, sphere, mug, glmark2 horse and
# bunny, and a capsule, a flat box, a thin and a wide cylinder and a small ball made with
# `graspgen make-object`; then six never used to tune the ranking or the shake: glmark2's cat and
# two asteroids, a small capsule, a mid and a short cylinder made here), shakes the first FIRST
# grasps of each list (default 100; 0.2 kg, the list's friction, the standard 20 mm / 15 deg
# criterion), and prints per object the survival of the shaken grasps and of the top 50 and
# whether its outcomes are mixed (some hold, some slip), then the Spearman rank correlation of each
# quality with survival over all shaken grasps (pooled), within objects weighted by grasps, and the
# plain mean of the per-object correlations over the mixed objects. Use one OUT_DIR per hand (an
# interrupted run resumes object by object). Needs build/bin/graspgen (release).
{  # the whole script is read before it runs: editing it during a long run cannot change that run
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-$(mktemp -d)}; first=${2:-100}; hand=${3:-sah}
[ -s "hands/$hand/hand.yaml" ] || { echo "shake_study.sh: no hands/$hand/hand.yaml (HAND: sah, allegro, ...)" >&2; exit 2; }
bin=${GRASPGEN_BIN:-build/bin/graspgen}
mkdir -p "$out/objects"
export GRASPGEN_CACHE="$out/cache"
$bin make-object capsule "$out/objects/capsule.obj" --radius 0.025 --height 0.08 > /dev/null
$bin make-object box "$out/objects/flatbox.obj" --size 0.03 0.08 0.12 > /dev/null
$bin make-object cylinder "$out/objects/thincyl.obj" --radius 0.02 --height 0.15 > /dev/null
$bin make-object cylinder "$out/objects/widecyl.obj" --radius 0.045 --height 0.1 > /dev/null
$bin make-object sphere "$out/objects/ball.obj" --radius 0.032 > /dev/null
. scripts/bench_objects.sh  # the working folder is the repository
glmark2_objects "$out/objects"
$bin make-object capsule "$out/objects/smallcap.obj" --radius 0.018 --height 0.06 > /dev/null
$bin make-object cylinder "$out/objects/midcyl.obj" --radius 0.03 --height 0.12 > /dev/null
$bin make-object cylinder "$out/objects/shortcyl.obj" --radius 0.025 --height 0.07 > /dev/null
objects=("box:objects/box.yaml" "cylinder:objects/cylinder.yaml" "sphere:objects/sphere.yaml" "mug:objects/mug.yaml"
         "horse:objects/horse.yaml" "bunny:objects/bunny.yaml" "capsule:$out/objects/capsule.obj"
         "flatbox:$out/objects/flatbox.obj" "thincyl:$out/objects/thincyl.obj" "widecyl:$out/objects/widecyl.obj"
         "ball:$out/objects/ball.obj" "cat:$out/objects/cat.yaml" "asteroid_low:$out/objects/asteroid_low.yaml"
         "asteroid_high:$out/objects/asteroid_high.yaml" "smallcap:$out/objects/smallcap.obj"
         "midcyl:$out/objects/midcyl.obj" "shortcyl:$out/objects/shortcyl.obj")
for entry in "${objects[@]}"; do
  name=${entry%%:*}; obj=$(realpath "${entry#*:}")
  [ -s "$out/$name/$name.shaken.csv" ] && continue  # done in an earlier, interrupted run
  printf '%s\n' "hand: $PWD/hands/$hand/hand.yaml" "object: $obj" \
    "ranking: robust" "min_epsilon: 0" "seed: 1" "threads: 0" "output: {dir: $out/$name, name: $name, scenes: 0}" > "$out/$name.job.yaml"
  $bin "$out/$name.job.yaml" --quiet > /dev/null
  $bin shake "$out/$name/$name.yaml" --out "$out/$name/$name.shaken.yaml" --first "$first" --threads 0 --quiet > /dev/null
  echo "$name: $(grep -c '^  - rank:' "$out/$name/$name.shaken.yaml" || true) grasps shaken" >&2
done
python3 - "$out" "${objects[@]}" <<'PY'
import sys, csv
out, entries = sys.argv[1], sys.argv[2:]
def ranks(v):  # average ranks (ties share)
    order = sorted(range(len(v)), key=lambda i: v[i]); r = [0.0] * len(v); i = 0
    while i < len(order):
        j = i
        while j + 1 < len(order) and v[order[j + 1]] == v[order[i]]: j += 1
        for k in range(i, j + 1): r[order[k]] = (i + j) / 2 + 1
        i = j + 1
    return r
def spearman(x, y):
    rx, ry = ranks(x), ranks(y); n = len(x); mx, my = sum(rx) / n, sum(ry) / n
    sxy = sum((a - mx) * (b - my) for a, b in zip(rx, ry)); sxx = sum((a - mx) ** 2 for a in rx); syy = sum((b - my) ** 2 for b in ry)
    return sxy / (sxx * syy) ** 0.5 if sxx > 0 and syy > 0 else float('nan')
rows = []
print("%-13s %6s %7s %8s %10s %6s" % ("object", "grasps", "hold", "top50", "top50hold", "mixed"))
for e in entries:
    name = e.split(':')[0]
    with open(f"{out}/{name}/{name}.shaken.csv") as f: g = list(csv.DictReader(f))
    for r in g: r['object'] = name; r['n'] = len(g)
    rows += g
    top = g[:50]; h = sum(int(r['shake_pass']) for r in g); th = sum(int(r['shake_pass']) for r in top)
    print("%-13s %6d %6.0f%% %8d %9.0f%% %6s" % (name, len(g), 100 * h / max(1, len(g)), len(top), 100 * th / max(1, len(top)),
                                             "yes" if 0 < h < len(g) else "no"))
y = [int(r['shake_pass']) for r in rows]
print(f"\nall: {len(rows)} grasps, {sum(y)} hold ({100 * sum(y) / max(1, len(rows)):.0f}%)")
mixed = sorted(set(r['object'] for r in rows if 0 < sum(int(s['shake_pass']) for s in rows if s['object'] == r['object']) < r['n']))
print(f"mixed: {len(mixed)} objects, {sum(1 for r in rows if r['object'] in mixed)} grasps")
q = {"epsilon (8 edges)": [float(r['epsilon']) for r in rows],
     "epsilon_fine (16 edges)": [float(r['epsilon_fine']) for r in rows],
     "robustness": [float(r['robustness']) for r in rows],
     "curvature quality": [float(r['curvature_quality']) for r in rows],
     "contacts": [int(r['contacts']) for r in rows],
     "robust rank (within object)": [-int(r['rank']) / r['n'] for r in rows]}
print("\nSpearman rank correlation with shake survival (pooled):")
names = sorted(set(r['object'] for r in rows))
print(f"  {'quality':30s} {'pooled':>7s} {'within':>7s} {'mean':>7s}  (within: grasp-weighted mean over the mixed objects, mean: plain mean)")
for k, v in q.items():
    w = []
    for nm in names:
        idx = [i for i, r in enumerate(rows) if r['object'] == nm]
        yy = [y[i] for i in idx]
        if 0 < sum(yy) < len(yy): w.append((len(idx), spearman([v[i] for i in idx], yy)))
    wm = sum(n * c for n, c in w if c == c) / max(1, sum(n for n, c in w if c == c))
    um = sum(c for n, c in w if c == c) / max(1, sum(1 for n, c in w if c == c))  # nan: a constant quality
    print(f"  {k:30s} {spearman(v, y):+7.3f} {wm:+7.3f} {um:+7.3f}")
print("\nSpearman per mixed object:")
print(f"  {'object':13s} {'n':>4s} " + " ".join(f"{k.split(' ')[0][:12]:>12s}" for k in q))
for nm in [e.split(':')[0] for e in entries]:
    if nm not in mixed: continue
    idx = [i for i, r in enumerate(rows) if r['object'] == nm]
    print(f"  {nm:13s} {len(idx):4d} " + " ".join(f"{spearman([v[i] for i in idx], [y[i] for i in idx]):+12.3f}" for v in q.values()))
# survival above epsilon_fine thresholds (to pick min_epsilon)
print("\nsurvival by epsilon_fine floor:")
for t in [0, 0.005, 0.01, 0.02, 0.03, 0.05]:
    s = [yy for yy, e in zip(y, q["epsilon_fine (16 edges)"]) if e >= t]
    print(f"  >= {t:<6} {len(s):5d} grasps, {100 * sum(s) / max(1, len(s)):.0f}% hold")
PY
exit
}
