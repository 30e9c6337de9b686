#!/usr/bin/env python3
"""An independent re-check of a grasp list's hand against the object: shares no code with
graspgen. Reads the list (YAML), the hand's URDF (xml.etree) and its collision geometry (boxes,
cylinders, spheres; meshes as STL, OBJ or the simple COLLADA files tests write, in the files' own
axes, as ROS tools read them), poses every link by its own forward kinematics from the list's
joint values and palm pose, samples each collision surface densely, and measures how deep any
sample lies inside the object mesh (ray parity and brute-force point-triangle distance, numpy).

With --self it also checks the hand against itself: every sample of a link inside another link's
collision geometry (primitives analytically, meshes by ray parity against their triangles), for
every pair of links that no joint joins directly and that hand.yaml's allowed_collisions does not
name (the pairs ROS tools skip by default, and the ones the user allowed).

--mesh PATH reads the object from PATH (OBJ, STL, DAE: e.g. a .3ds converted by assimp's own
`assimp export`) instead of the list's mesh, in the same coordinates; the list's scale applies.

With --way-in it also sweeps each grasp's motion (list format /3, /4): the open hand along the
approach from the stand-off, then the close, every link no deeper than M at any step.

usage: penetration_check.py LIST.yaml [--max-depth M] [--grasps N] [--self] [--mesh PATH] [--way-in]
Prints the deepest sample per grasp; exits 1 when one lies deeper than M (default 0.001 m)."""
import argparse
import math
import os
import re
import sys
import xml.etree.ElementTree as ET

import numpy as np
import yaml


def rpy_matrix(r, p, y):
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    return np.array([[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
                     [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
                     [-sp, cp * sr, cp * cr]])


def origin(el):
    T = np.eye(4)
    o = el.find("origin") if el is not None else None
    if o is not None:
        T[:3, :3] = rpy_matrix(*[float(v) for v in o.get("rpy", "0 0 0").split()])
        T[:3, 3] = [float(v) for v in o.get("xyz", "0 0 0").split()]
    return T


def axis_motion(jtype, axis, v):
    T = np.eye(4)
    a = np.asarray(axis) / np.linalg.norm(axis)
    if jtype == "prismatic":
        T[:3, 3] = v * a
    elif jtype in ("revolute", "continuous"):
        K = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
        T[:3, :3] = np.eye(3) + math.sin(v) * K + (1 - math.cos(v)) * K @ K
    return T


def read_dae(path):
    """COLLADA triangles (every <mesh>, <triangles> and <polylist> of triangles, interleaved
    inputs), in the file's own axes (no up-axis or node transforms, as ROS reads them), <unit> applied"""
    import xml.etree.ElementTree as ET
    root = ET.parse(path).getroot()
    ns = root.tag[: root.tag.index("}") + 1] if root.tag.startswith("{") else ""
    unit = root.find(".//%sasset/%sunit" % (ns, ns))
    scale = float(unit.get("meter", "1")) if unit is not None else 1.0
    verts, faces = [], []
    for mesh in root.iter(ns + "mesh"):
        arrays = {src.get("id"): src.find(ns + "float_array") for src in mesh.findall(ns + "source")}
        vx = mesh.find(ns + "vertices")
        pos_id = [i.get("source")[1:] for i in vx.findall(ns + "input") if i.get("semantic") == "POSITION"][0]
        pos = np.array([float(x) for x in arrays[pos_id].text.split()]).reshape(-1, 3)
        base = sum(len(v) for v in verts)
        verts.append(pos)
        for prim in list(mesh.findall(ns + "triangles")) + list(mesh.findall(ns + "polylist")):
            inputs = prim.findall(ns + "input")
            stride = max(int(i.get("offset")) for i in inputs) + 1
            voff = [int(i.get("offset")) for i in inputs if i.get("semantic") == "VERTEX"][0]
            p = np.array([int(x) for x in prim.find(ns + "p").text.split()])
            idx = p.reshape(-1, stride)[:, voff]
            faces.append(idx.reshape(-1, 3) + base)
    return np.vstack(verts) * scale, np.vstack(faces)


def read_mesh(path):
    ext = os.path.splitext(path)[1].lower()
    if ext == ".obj":
        v, f = [], []
        for line in open(path):
            s = line.split()
            if not s:
                continue
            if s[0] == "v":
                v.append([float(x) for x in s[1:4]])
            elif s[0] == "f":
                idx = [int(x.split("/")[0]) for x in s[1:]]
                idx = [i - 1 if i > 0 else len(v) + i for i in idx]
                f += [(idx[0], idx[k], idx[k + 1]) for k in range(1, len(idx) - 1)]
        return np.array(v), np.array(f)
    if ext == ".stl":
        data = open(path, "rb").read()
        if data[:5] == b"solid" and b"facet" in data[:400]:
            pts = [[float(x) for x in m] for m in re.findall(rb"vertex\s+(\S+)\s+(\S+)\s+(\S+)", data)]
        else:
            n = int.from_bytes(data[80:84], "little")
            rec = np.frombuffer(data[84:84 + 50 * n], dtype=np.dtype([("n", "<f4", 3), ("v", "<f4", (3, 3)), ("a", "<u2")]))
            pts = rec["v"].reshape(-1, 3).astype(float)
        pts = np.asarray(pts, dtype=float)
        return pts, np.arange(len(pts)).reshape(-1, 3)
    if ext == ".dae":
        return read_dae(path)
    raise SystemExit("penetration_check: cannot read mesh %s" % path)


def sample_triangles(v, f, spacing):
    """vertices, edge points and interior points of every triangle, about spacing apart"""
    out = [v]
    for a, b, c in f:
        A, B, C = v[a], v[b], v[c]
        n = max(1, int(math.ceil(max(np.linalg.norm(B - A), np.linalg.norm(C - B), np.linalg.norm(A - C)) / spacing)))
        for i in range(n + 1):
            for j in range(n + 1 - i):
                out.append((A * (n - i - j) + B * i + C * j)[None, :] / n)
    return np.vstack(out)


def shape_samples(geom, base_dir, spacing):
    g = list(geom)[0]
    if g.tag == "box":
        sx, sy, sz = [float(x) for x in g.get("size").split()]
        grid = lambda L: np.linspace(-L / 2, L / 2, max(2, int(math.ceil(L / spacing)) + 1))
        pts = []
        for X in grid(sx):
            for Y in grid(sy):
                for Z in grid(sz):
                    if abs(abs(X) - sx / 2) < 1e-12 or abs(abs(Y) - sy / 2) < 1e-12 or abs(abs(Z) - sz / 2) < 1e-12:
                        pts.append((X, Y, Z))
        return np.array(pts)
    if g.tag == "sphere":
        r = float(g.get("radius"))
        n = max(50, int(4 * math.pi * r * r / spacing ** 2))
        k = np.arange(n) + 0.5
        phi, th = np.arccos(1 - 2 * k / n), math.pi * (1 + 5 ** 0.5) * k
        return r * np.stack([np.cos(th) * np.sin(phi), np.sin(th) * np.sin(phi), np.cos(phi)], 1)
    if g.tag == "cylinder":
        r, L = float(g.get("radius")), float(g.get("length"))
        na = max(24, int(2 * math.pi * r / spacing))
        ang = 2 * math.pi * np.arange(na) / na
        pts = [np.stack([r * np.cos(ang), r * np.sin(ang), np.full(na, z)], 1) for z in np.linspace(-L / 2, L / 2, max(2, int(L / spacing) + 1))]
        for z in (-L / 2, L / 2):
            for rr in np.linspace(0, r, max(2, int(r / spacing) + 1)):
                pts.append(np.stack([rr * np.cos(ang), rr * np.sin(ang), np.full(na, z)], 1))
        return np.vstack(pts)
    if g.tag == "mesh":
        v, f = read_mesh(mesh_path(g, base_dir))
        s = np.array([float(x) for x in g.get("scale", "1 1 1").split()])
        return sample_triangles(v * s, f, spacing)
    raise SystemExit("penetration_check: unknown geometry %s" % g.tag)


def mesh_path(g, base_dir):
    name = g.get("filename")
    if name.startswith("file://"):
        name = name[7:]
    elif name.startswith("package://"):
        pkg, rest = name[len("package://"):].split("/", 1)
        found = [os.path.join(d, pkg, rest) for d in os.environ.get("ROS_PACKAGE_PATH", "").split(":") if d]
        found = [x for x in found if os.path.exists(x)]
        name = found[0] if found else rest
    return name if os.path.isabs(name) else os.path.join(base_dir, name)


def shape_solid(collision, base_dir):
    """(kind, T_link_shape, data): box half sizes, sphere radius, cylinder (r, half length), or
    mesh triangles in the shape frame"""
    g = list(collision.find("geometry"))[0]
    T = origin(collision)
    if g.tag == "box":
        return ("box", T, np.array([float(x) for x in g.get("size").split()]) / 2)
    if g.tag == "sphere":
        return ("sphere", T, float(g.get("radius")))
    if g.tag == "cylinder":
        return ("cylinder", T, (float(g.get("radius")), float(g.get("length")) / 2))
    v, f = read_mesh(mesh_path(g, base_dir))
    return ("mesh", T, (v * np.array([float(x) for x in g.get("scale", "1 1 1").split()]))[f])


def solid_depth(points, kind, data):
    """depth of each point inside the solid (0 outside), points in the shape frame"""
    if kind == "box":
        d = data - np.abs(points)
        return np.where(np.all(d > 0, axis=1), d.min(axis=1), 0.0)
    if kind == "sphere":
        return np.maximum(data - np.linalg.norm(points, axis=1), 0.0)
    if kind == "cylinder":
        r, h = data
        d = np.minimum(r - np.linalg.norm(points[:, :2], axis=1), h - np.abs(points[:, 2]))
        return np.maximum(d, 0.0)
    lo, hi = data.reshape(-1, 3).min(0), data.reshape(-1, 3).max(0)
    out = np.zeros(len(points))
    near = np.all((points >= lo) & (points <= hi), axis=1)
    if near.any():
        idx = np.nonzero(near)[0]
        ins = inside(points[idx], data)
        if ins.any():
            out[idx[ins]] = distance(points[idx[ins]], data)
    return out


def hand_solids(urdf_path):
    root = ET.parse(urdf_path).getroot()
    base = os.path.dirname(urdf_path)
    return {link.get("name"): [shape_solid(c, base) for c in link.findall("collision")] for link in root.findall("link")}


def self_depth(samples, solids, poses, skip):
    """the deepest sample of one link inside another's solid, over the pairs not skipped"""
    worst, where = 0.0, ""
    names = sorted(set(samples) & set(poses))
    for a in names:
        Pa = (poses[a][:3, :3] @ samples[a].T).T + poses[a][:3, 3]
        for b in names:
            if a == b or frozenset((a, b)) in skip:
                continue
            for kind, T, data in solids.get(b, []):
                W = poses[b] @ T
                P = (Pa - W[:3, 3]) @ W[:3, :3]
                d = solid_depth(P, kind, data)
                if len(d) and d.max() > worst:
                    worst, where = d.max(), "%s in %s" % (a, b)
    return worst, where


def hand_samples(urdf_path, spacing):
    root = ET.parse(urdf_path).getroot()
    base = os.path.dirname(urdf_path)
    samples = {}
    for link in root.findall("link"):
        pts = [(origin(c)[:3, :3] @ shape_samples(c.find("geometry"), base, spacing).T).T + origin(c)[:3, 3]
               for c in link.findall("collision")]
        if pts:
            samples[link.get("name")] = np.vstack(pts)
    joints = {j.find("child").get("link"): j for j in root.findall("joint")}
    return samples, joints


def link_pose(link, palm, joints, values, cache):
    if link == palm:
        return np.eye(4)
    if link not in cache:
        j = joints[link]
        ax = [float(x) for x in (j.find("axis").get("xyz") if j.find("axis") is not None else "1 0 0").split()]
        cache[link] = (link_pose(j.find("parent").get("link"), palm, joints, values, cache) @ origin(j)
                       @ axis_motion(j.get("type"), ax, values.get(j.get("name"), 0.0)))
    return cache[link]


def quat_matrix(w, x, y, z):
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def inside(points, tri):
    """ray parity along a fixed odd direction (Moller-Trumbore, every triangle)"""
    d = np.array([0.5773, 0.5774, 0.5775])
    d /= np.linalg.norm(d)
    A, B, C = tri[:, 0], tri[:, 1], tri[:, 2]
    e1, e2 = B - A, C - A
    h = np.cross(d, e2)
    det = np.einsum("ij,ij->i", e1, h)
    ok = np.abs(det) > 1e-18
    inv = np.where(ok, 1 / np.where(ok, det, 1), 0)
    count = np.zeros(len(points), dtype=int)
    for k in range(0, len(points), 256):
        s = points[k:k + 256, None, :] - A[None]
        u = np.einsum("pti,ti->pt", s, h) * inv
        q = np.cross(s, e1[None])
        v = np.einsum("i,pti->pt", d, q) * inv
        t = np.einsum("ti,pti->pt", e2, q) * inv
        count[k:k + 256] = np.sum(ok & (u >= 0) & (u <= 1) & (v >= 0) & (u + v <= 1) & (t > 0), axis=1)
    return count % 2 == 1


def distance(points, tri):
    """brute-force distance to the triangles (closest point on each, Ericson's regions)"""
    best = np.full(len(points), np.inf)
    A, B, C = tri[:, 0], tri[:, 1], tri[:, 2]
    for k in range(0, len(points), 128):
        p = points[k:k + 128, None, :]
        ab, ac, ap = B - A, C - A, p - A
        d1, d2 = np.einsum("ti,pti->pt", ab, ap), np.einsum("ti,pti->pt", ac, ap)
        bp = p - B
        d3, d4 = np.einsum("ti,pti->pt", ab, bp), np.einsum("ti,pti->pt", ac, bp)
        cp = p - C
        d5, d6 = np.einsum("ti,pti->pt", ab, cp), np.einsum("ti,pti->pt", ac, cp)
        va, vb, vc = d3 * d6 - d5 * d4, d5 * d2 - d1 * d6, d1 * d4 - d3 * d2
        denom = va + vb + vc
        denom = np.where(np.abs(denom) < 1e-30, 1e-30, denom)
        v, w = vb / denom, vc / denom
        closest = A + v[..., None] * ab + w[..., None] * ac  # face region
        # outside the face: the nearest of the three edges (clamped)
        for P, Q in ((A, B), (B, C), (C, A)):
            e = Q - P
            t = np.clip(np.einsum("pti,ti->pt", p - P, e) / np.maximum(np.einsum("ti,ti->t", e, e), 1e-30), 0, 1)
            on_edge = P + t[..., None] * e
            outside = (va < 0) | (vb < 0) | (vc < 0)
            closer = outside & (np.linalg.norm(p - on_edge, axis=2) < np.linalg.norm(p - closest, axis=2))
            closest = np.where(closer[..., None], on_edge, closest)
        best[k:k + 128] = np.min(np.linalg.norm(p - closest, axis=2), axis=1)
    return best


def way_in_depth(g, X, hand_depth, spacing):
    """the deepest sample over the grasp's way in (list format /3 motion, /4 its close direction):
    the open hand along the approach from the stand-off every 2.5 spacings, then the close (palm on
    by the backoff along the close direction, joints from the pre-grasp to the grasp) at nine steps
    before the grasp itself"""
    m = g["motion"]
    a = np.asarray(m["approach"]["direction"], dtype=float)
    c = np.asarray(m["approach"].get("close_direction", a), dtype=float)  # /3: along the approach
    d, b = float(m["approach"]["distance"]), float(m["approach"]["backoff"])
    pre, grasp = m["pregrasp"], g["joints"]
    poses = []
    n = max(1, int(math.ceil(d / (2.5 * spacing))))
    for k in range(n + 1):
        poses.append((d * (1 - k / n) * a + b * c, pre, "approach"))
    for k in range(1, 10):
        t = k / 10
        poses.append((b * (1 - t) * c, {j: pre[j] + t * (grasp[j] - pre[j]) for j in grasp}, "close"))
    worst, where = 0.0, ""
    for back, values, phase in poses:
        Y = X.copy()
        Y[:3, 3] = X[:3, 3] - back
        depth, link, _ = hand_depth(Y, values)
        if depth > worst:
            worst, where = depth, "%s, %s" % (link, phase)
    return worst, where


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("list")
    ap.add_argument("--max-depth", type=float, default=0.001)
    ap.add_argument("--grasps", type=int, default=10)
    ap.add_argument("--spacing", type=float, default=0.002)
    ap.add_argument("--self", action="store_true", help="also check the hand against itself")
    ap.add_argument("--mesh", help="the object mesh to read instead of the list's (same coordinates)")
    ap.add_argument("--way-in", action="store_true", help="also check each grasp's motion: the approach and the close, swept")
    a = ap.parse_args()
    doc = yaml.safe_load(open(a.list))
    hdr = doc["header"]
    v, f = read_mesh(a.mesh or hdr["object"]["mesh"])
    tri = (v * float(hdr["object"].get("scale", 1)))[f]
    samples, joints = hand_samples(hdr["hand"]["urdf"], a.spacing)
    hand_yaml = yaml.safe_load(open(hdr["hand"]["yaml"]))
    palm = hand_yaml["palm_link"]
    skip = {frozenset((j.find("parent").get("link"), child)) for child, j in joints.items()}
    skip |= {frozenset(p) for p in hand_yaml.get("allowed_collisions") or []}
    solids = hand_solids(hdr["hand"]["urdf"]) if a.self else {}
    worst_all, bad, self_bad = 0.0, 0, 0
    lo, hi = tri.reshape(-1, 3).min(0) - 1e-9, tri.reshape(-1, 3).max(0) + 1e-9

    def hand_depth(X, values):
        """the deepest hand sample inside the object, its link and the samples inside"""
        cache, worst, where, count = {}, 0.0, "", 0
        for link, pts in samples.items():
            try:
                T = X @ link_pose(link, palm, joints, values, cache)
            except KeyError:
                continue  # above the palm
            P = (T[:3, :3] @ pts.T).T + T[:3, 3]
            P = P[np.all((P >= lo) & (P <= hi), axis=1)]
            if not len(P):
                continue
            ins = inside(P, tri)
            count += int(ins.sum())
            if ins.any():
                depth = distance(P[ins], tri).max()
                if depth > worst:
                    worst, where = depth, link
        return worst, where, count

    way_bad, way_checked = 0, 0
    for g in doc["grasps"][:a.grasps]:
        X = np.eye(4)
        X[:3, :3] = quat_matrix(*g["palm_quaternion_wxyz"])
        X[:3, 3] = g["palm_position"]
        cache = {}
        worst, where, inside_count = hand_depth(X, g["joints"])
        worst_all = max(worst_all, worst)
        bad += worst > a.max_depth
        line = "grasp %d: deepest %.5f m%s, %d samples inside" % (g["rank"], worst, " (" + where + ")" if where else "", inside_count)
        if a.self:
            poses = {palm: X}
            for link in samples:
                try:
                    poses[link] = X @ link_pose(link, palm, joints, g["joints"], cache)
                except KeyError:
                    pass
            sd, swhere = self_depth(samples, solids, poses, skip)
            self_bad += sd > a.max_depth
            line += "; self %.5f m%s" % (sd, " (" + swhere + ")" if swhere else "")
        if a.way_in and "motion" in g:
            way_checked += 1
            wd, wwhere = way_in_depth(g, X, hand_depth, a.spacing)
            way_bad += wd > a.max_depth
            line += "; way in %.5f m%s" % (wd, " (" + wwhere + ")" if wwhere else "")
        print(line)
    n = min(a.grasps, len(doc["grasps"]))
    print("%d of %d grasps deeper than %g m; deepest %.5f m" % (bad, n, a.max_depth, worst_all))
    if a.self:
        print("%d of %d grasps with a link deeper than %g m in another (pairs not joined or allowed)" % (self_bad, n, a.max_depth))
    if a.way_in:
        print("%d of %d grasps with a motion sink a link deeper than %g m on the way in" % (way_bad, way_checked, a.max_depth))
    sys.exit(1 if bad or self_bad or way_bad or (a.way_in and not way_checked) else 0)


main()
