#!/usr/bin/env python3
"""unseen_objects.py OUT_DIR: six closed meshes (OBJ, metres) and their object descriptors, made
here for benchmarks on shapes the planner was never tuned on (issue 23's spool, handle, mushroom,
fandisk kinds): a spool (two thin flanges on a core), a mushroom (a wide cap on a thin stem), a
U-shaped drawer handle (a tube swept along a U), a fandisk-like CAD part (an extruded profile with
a concave arc and a slanted face), a bottle (a revolved profile with a neck) and a ring (a torus).
Every mesh is closed and consistently oriented (outward normals). Prints the descriptor paths."""
import math
import os
import sys


def revolve(profile, segments=48):
    """profile: (r, z) from the bottom axis point (r = 0) to the top one (r = 0)."""
    assert profile[0][0] == 0 and profile[-1][0] == 0
    v, f = [], []
    rings = []
    for (r, z) in profile:
        if r == 0:
            rings.append([len(v)])
            v.append((0.0, 0.0, z))
        else:
            ring = []
            for s in range(segments):
                a = 2 * math.pi * s / segments
                ring.append(len(v))
                v.append((r * math.cos(a), r * math.sin(a), z))
            rings.append(ring)
    for lo, hi in zip(rings, rings[1:]):
        for s in range(segments):
            t = (s + 1) % segments
            if len(lo) == 1:
                f.append((lo[0], hi[t], hi[s]))
            elif len(hi) == 1:
                f.append((lo[s], lo[t], hi[0]))
            else:
                f.append((lo[s], hi[t], hi[s]))
                f.append((lo[s], lo[t], hi[t]))
    return v, f


def tube(path, radius, segments=24):
    """a closed tube of the given radius along a polyline (caps at both ends)."""
    def sub(a, b): return tuple(x - y for x, y in zip(a, b))
    def norm(a):
        n = math.sqrt(sum(x * x for x in a))
        return tuple(x / n for x in a)
    def cross(a, b): return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])
    v, f, rings = [], [], []
    for i, p in enumerate(path):
        d = norm(sub(path[min(i + 1, len(path) - 1)], path[max(i - 1, 0)]))
        up = (0.0, 0.0, 1.0) if abs(d[2]) < 0.9 else (1.0, 0.0, 0.0)
        u = norm(cross(d, up))
        w = cross(d, u)
        ring = []
        for s in range(segments):
            a = 2 * math.pi * s / segments
            ring.append(len(v))
            v.append(tuple(p[k] + radius * (math.cos(a) * u[k] + math.sin(a) * w[k]) for k in range(3)))
        rings.append(ring)
    for lo, hi in zip(rings, rings[1:]):
        for s in range(segments):
            t = (s + 1) % segments
            f.append((lo[s], lo[t], hi[t]))
            f.append((lo[s], hi[t], hi[s]))
    for ring, p, flip in ((rings[0], path[0], True), (rings[-1], path[-1], False)):
        c = len(v)
        v.append(p)
        for s in range(segments):
            t = (s + 1) % segments
            f.append((c, ring[t], ring[s]) if flip else (c, ring[s], ring[t]))
    return v, f


def extrude(profile, depth):
    """a profile polygon (x, y), counter-clockwise and star-shaped about its vertices' mean,
    extruded along z from 0 to depth."""
    n = len(profile)
    cx = sum(p[0] for p in profile) / n
    cy = sum(p[1] for p in profile) / n
    v = [(x, y, 0.0) for x, y in profile] + [(x, y, depth) for x, y in profile]
    v += [(cx, cy, 0.0), (cx, cy, depth)]
    cb, ct = 2 * n, 2 * n + 1
    f = []
    for i in range(n):
        j = (i + 1) % n
        f.append((i, j, n + j))
        f.append((i, n + j, n + i))
        f.append((cb, j, i))
        f.append((ct, n + i, n + j))
    return v, f


def spool():
    return revolve([(0, 0), (0.032, 0), (0.032, 0.006), (0.014, 0.008), (0.014, 0.064),
                    (0.032, 0.066), (0.032, 0.072), (0, 0.072)])


def mushroom():
    prof = [(0, 0), (0.011, 0), (0.010, 0.045)]
    for k in range(0, 13):  # the cap: a flattened dome from its rim up
        a = math.pi / 2 * k / 12
        prof.append((0.038 * math.cos(a), 0.045 + 0.004 + 0.026 * math.sin(a)))
    prof[-1] = (0, prof[-1][1])
    prof.insert(3, (0.038, 0.045))
    return revolve(prof)


def handle():
    # a drawer pull: two posts and a grip bar, the corners rounded
    path = [(0.0, -0.05, 0.0), (0.0, -0.05, 0.025), (0.0, -0.045, 0.035), (0.0, -0.035, 0.04),
            (0.0, 0.035, 0.04), (0.0, 0.045, 0.035), (0.0, 0.05, 0.025), (0.0, 0.05, 0.0)]
    return tube(path, 0.008)


def fandisk():
    prof = [(-0.04, -0.03), (0.04, -0.03), (0.045, 0.0), (0.03, 0.03)]
    for k in range(1, 8):  # the concave arc
        a = math.pi * k / 8
        prof.append((0.03 - 0.03 * (1 - math.cos(a)), 0.03 - 0.012 * math.sin(a)))
    prof += [(-0.03, 0.03), (-0.045, 0.01)]
    return extrude(prof, 0.055)


def bottle():
    return revolve([(0, 0), (0.031, 0), (0.033, 0.004), (0.033, 0.11), (0.028, 0.125), (0.018, 0.138),
                    (0.012, 0.15), (0.012, 0.175), (0.014, 0.177), (0.014, 0.182), (0, 0.182)])


def ring():
    v, f = [], []
    R, r, nu, nv = 0.035, 0.011, 48, 20
    for i in range(nu):
        a = 2 * math.pi * i / nu
        for j in range(nv):
            b = 2 * math.pi * j / nv
            v.append(((R + r * math.cos(b)) * math.cos(a), (R + r * math.cos(b)) * math.sin(a), r * math.sin(b)))
    for i in range(nu):
        for j in range(nv):
            a, b = i * nv + j, ((i + 1) % nu) * nv + j
            c, d = ((i + 1) % nu) * nv + (j + 1) % nv, i * nv + (j + 1) % nv
            f.append((a, b, c))
            f.append((a, c, d))
    return v, f


SHAPES = {"spool": spool, "mushroom": mushroom, "handle": handle, "fandisk": fandisk, "bottle": bottle, "ring": ring}


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: unseen_objects.py OUT_DIR")
    out = sys.argv[1]
    os.makedirs(out, exist_ok=True)
    for name, make in SHAPES.items():
        v, f = make()
        with open(os.path.join(out, name + ".obj"), "w") as o:
            o.write("# %s, made by scripts/unseen_objects.py (metres)\n" % name)
            for p in v:
                o.write("v %.6f %.6f %.6f\n" % p)
            for t in f:
                o.write("f %d %d %d\n" % (t[0] + 1, t[1] + 1, t[2] + 1))
        d = os.path.join(out, name + ".yaml")
        with open(d, "w") as o:
            o.write("mesh: %s.obj\nscale: 1.0\n" % name)
        print(d)


if __name__ == "__main__":
    main()
