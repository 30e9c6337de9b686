#!/usr/bin/env python3
"""Writes the seed corpus of the fuzz harnesses (tests/fuzz/corpus/*). Run from the repository
root: python3 tests/fuzz/make_corpus.py. The mesh inputs start with one byte choosing the
extension (fuzz_mesh.cpp): 0 stl, 1 obj, 2 ply, 3 off, 4 3ds, 5 dae, 6 gltf, 7 glb."""
import base64, json, os, struct

root = os.path.dirname(os.path.abspath(__file__))
def out(kind, name, data):
    d = os.path.join(root, "corpus", kind)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, name), "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode())

# a tetrahedron and a cube
V = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]
F = [(0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)]
CV = [(x, y, z) for x in (0, 1) for y in (0, 1) for z in (0, 1)]
CQ = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]

def ext(i, body):
    return bytes([i]) + (body if isinstance(body, bytes) else body.encode())

# OBJ
obj = "".join("v %g %g %g\n" % v for v in V) + "".join("f %d %d %d\n" % (a + 1, b + 1, c + 1) for a, b, c in F)
out("mesh", "tet.obj", ext(1, obj))
objq = "".join("v %g %g %g\n" % v for v in CV) + "".join("f %d %d %d %d\n" % tuple(i + 1 for i in q) for q in CQ)
out("mesh", "cube_quads.obj", ext(1, objq))
# OFF
off = "OFF\n%d %d 0\n" % (len(V), len(F)) + "".join("%g %g %g\n" % v for v in V) + "".join("3 %d %d %d\n" % f for f in F)
out("mesh", "tet.off", ext(3, off))
offq = "COFF\n# a cube\n%d %d 12\n" % (len(CV), len(CQ)) + "".join("%g %g %g 255 0 0 255\n" % v for v in CV) + "".join("4 %d %d %d %d\n" % q for q in CQ)
out("mesh", "cube.off", ext(3, offq))
# PLY ascii and binary
plyh = "ply\nformat %s 1.0\ncomment seed\nelement vertex %d\nproperty float x\nproperty float y\nproperty float z\nelement face %d\nproperty list uchar int vertex_indices\nend_header\n"
out("mesh", "tet_ascii.ply", ext(2, plyh % ("ascii", len(V), len(F)) + "".join("%g %g %g\n" % v for v in V) + "".join("3 %d %d %d\n" % f for f in F)))
for fmt, e in (("binary_little_endian", "<"), ("binary_big_endian", ">")):
    body = b"".join(struct.pack(e + "fff", *v) for v in V) + b"".join(struct.pack(e + "Biii", 4, *q) for q in CQ[:0]) \
        + b"".join(struct.pack(e + "Biii", 3, *f) for f in F)
    out("mesh", "tet_%s.ply" % fmt, ext(2, (plyh % (fmt, len(V), len(F))).encode() + body))
plyq = "ply\nformat ascii 1.0\nelement vertex %d\nproperty double x\nproperty double y\nproperty double z\nproperty uchar red\nelement face %d\nproperty list uchar uint vertex_index\nelement edge 1\nproperty int vertex1\nproperty int vertex2\nend_header\n" % (len(CV), len(CQ))
out("mesh", "cube_quads.ply", ext(2, plyq + "".join("%g %g %g 7\n" % v for v in CV) + "".join("4 %d %d %d %d\n" % q for q in CQ) + "0 1\n"))
# STL ascii and binary
def normal(a, b, c):
    u = [b[i] - a[i] for i in range(3)]; w = [c[i] - a[i] for i in range(3)]
    return (u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0])
stl = "solid tet\n"
for f in F:
    a, b, c = (V[i] for i in f)
    stl += " facet normal %g %g %g\n  outer loop\n" % normal(a, b, c) + "".join("   vertex %g %g %g\n" % p for p in (a, b, c)) + "  endloop\n endfacet\n"
out("mesh", "tet_ascii.stl", ext(0, stl + "endsolid tet\n"))
bst = b"seed".ljust(80, b" ") + struct.pack("<I", len(F))
for f in F:
    a, b, c = (V[i] for i in f)
    bst += struct.pack("<12fH", *normal(a, b, c), *a, *b, *c, 0)
out("mesh", "tet_binary.stl", ext(0, bst))
# 3DS: MAIN 4D4D > EDIT 3D3D > OBJECT 4000 (name) > TRIMESH 4100 > VERTS 4110, FACES 4120
def chunk(cid, payload):
    return struct.pack("<HI", cid, 6 + len(payload)) + payload
verts = chunk(0x4110, struct.pack("<H", len(V)) + b"".join(struct.pack("<fff", *v) for v in V))
faces = chunk(0x4120, struct.pack("<H", len(F)) + b"".join(struct.pack("<HHHH", *f, 0) for f in F))
tds = chunk(0x4D4D, chunk(0x0002, struct.pack("<I", 3)) + chunk(0x3D3D, chunk(0x4000, b"tet\0" + chunk(0x4100, verts + faces))))
out("mesh", "tet.3ds", ext(4, tds))
# COLLADA
pos = " ".join("%g %g %g" % v for v in V)
idx = " ".join("%d %d %d" % f for f in F)
dae = """<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
<asset><unit name="meter" meter="1"/><up_axis>Y_UP</up_axis></asset>
<library_geometries><geometry id="g" name="tet"><mesh>
<source id="p"><float_array id="pa" count="%d">%s</float_array>
<technique_common><accessor source="#pa" count="%d" stride="3"><param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/></accessor></technique_common></source>
<vertices id="v"><input semantic="POSITION" source="#p"/></vertices>
<triangles count="%d"><input semantic="VERTEX" source="#v" offset="0"/><p>%s</p></triangles>
</mesh></geometry></library_geometries>
<library_visual_scenes><visual_scene id="s"><node id="n"><matrix>1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1</matrix><instance_geometry url="#g"/></node></visual_scene></library_visual_scenes>
<scene><instance_visual_scene url="#s"/></scene>
</COLLADA>
""" % (3 * len(V), pos, len(V), len(F), idx)
out("mesh", "tet.dae", ext(5, dae))
# glTF (embedded buffer) and GLB
vb = b"".join(struct.pack("<fff", *v) for v in V)
ib = b"".join(struct.pack("<HHH", *f) for f in F)
buf = vb + ib + b"\0" * ((4 - len(ib) % 4) % 4)
def gltf(uri):
    g = {"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
         "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
         "buffers": [{"byteLength": len(buf)}],
         "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": len(vb)},
                         {"buffer": 0, "byteOffset": len(vb), "byteLength": len(ib)}],
         "accessors": [{"bufferView": 0, "componentType": 5126, "count": len(V), "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 1]},
                       {"bufferView": 1, "componentType": 5123, "count": 3 * len(F), "type": "SCALAR"}]}
    if uri: g["buffers"][0]["uri"] = uri
    return json.dumps(g)
out("mesh", "tet.gltf", ext(6, gltf("data:application/octet-stream;base64," + base64.b64encode(buf).decode())))
js = gltf(None).encode(); js += b" " * ((4 - len(js) % 4) % 4)
glb = struct.pack("<III", 0x46546C67, 2, 12 + 8 + len(js) + 8 + len(buf)) + struct.pack("<II", len(js), 0x4E4F534A) + js + struct.pack("<II", len(buf), 0x004E4942) + buf
out("mesh", "tet.glb", ext(7, glb))
# old crashers: an OFF claiming more faces than it has, PLY indices out of range and negative
out("mesh", "off_more_faces.off", ext(3, "OFF\n4 9 0\n" + "".join("%g %g %g\n" % v for v in V) + "3 0 1 2\n"))
out("mesh", "ply_index_range.ply", ext(2, plyh % ("ascii", len(V), 1) + "".join("%g %g %g\n" % v for v in V) + "3 0 1 7\n"))
out("mesh", "ply_index_negative.ply", ext(2, plyh % ("ascii", len(V), 1) + "".join("%g %g %g\n" % v for v in V) + "3 0 -1 2\n"))
out("mesh", "ply_no_end_header.ply", ext(2, "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"))
out("mesh", "ply_2e9_vertices.ply", ext(2, "ply\nformat binary_little_endian 1.0\nelement vertex 2000000000\nproperty float x\nproperty float y\nproperty float z\nend_header\n"))

# grasp lists: the seed inputs are re-sealed when their first byte is odd (fuzz_grasp_list.cpp)
glist = """# grasp list written by graspgen 0.1.0; best grasp first
format: "graspgen-grasp-list/2"
header:
  program_version: "0.1.0"
  job: "job.yaml"
  hand: {name: "sah", yaml: "/h/hand.yaml", urdf: "/h/sah.urdf", digest: "abc"}
  object: {mesh: "/o/mug.obj", scale: 0.001}
  seed: 1
  parameters:
    positions: "64"
grasps:
  - rank: 1
    frame: 7
    palm_position: [0.1, 0.2, 0.3]
    palm_quaternion_wxyz: [1, 0, 0, 0]
    contact_count: 3
    curvature_quality: 0.5
    epsilon: 0.01
    joints: {j1: 0.1, j2: -0.2}
    fingers:
      - {finger: thumb, status: contact, position: [0, 0, 0], normal: [0, 0, 1], triangle: 42, curvature_score: 0.9}
      - {finger: fore, status: rest}
"""
out("grasp_list", "one_grasp.yaml", b"\x01" + glist.encode())
out("grasp_list", "empty.yaml", b"\x01" + glist[:glist.index("grasps:")].encode() + b"grasps: []\n")
out("grasp_list", "unsealed.yaml", b"\x00" + glist.encode())
# format /3: a grasp's motion (issue 22)
glist3 = glist.replace("graspgen-grasp-list/2", "graspgen-grasp-list/3") + """    motion:
      pregrasp: {j1: 0.05, j2: 0}
      squeeze: {j1: 0.12, j2: -0.25}
      approach: {direction: [0, 0, -1], distance: 0.05, backoff: 0.01}
      retreat: {direction: [0, 0, 1], distance: 0.1}
"""
out("grasp_list", "one_grasp_motion.yaml", b"\x01" + glist3.encode())
# format /4: the close's own direction (a lifted pre-grasp)
glist4 = glist3.replace("graspgen-grasp-list/3", "graspgen-grasp-list/4").replace(
    "backoff: 0.01}", "backoff: 0.01, close_direction: [0, 1, 0]}")
out("grasp_list", "one_grasp_lifted.yaml", b"\x01" + glist4.encode())

# jobs
out("job", "minimal.yaml", "hand: hand.yaml\nobject: mug.obj\n")
out("job", "full.yaml", """hand: ../hands/sah/hand.yaml
object: ../objects/mug.yaml
object_scale: 0.5
positions: 64
orientations: 72
k_max: 40
r_min: 0.004
sample_step: 0.005
force_ellipsoid_angle_deg: 60
sharp_edge_angle_deg: 80
sharp_edge_distance: 0.02
friction: 0.5
cone_edges: 8
min_contacts: 3
use_hierarchy: true
max_grasps: 100
remove_duplicates: true
duplicate_tolerance: 0.005
seed: 7
threads: 2
output: {dir: out, name: mug_sah, formats: [csv, yaml], scenes: 2}
cache_dir: cache
""")
out("job", "bad_scale.yaml", "hand: h.yaml\nobject: o.obj\nobject_scale: 0\n")

# hands: hand.yaml, a line %%URDF%%, the URDF
urdf = """<?xml version="1.0"?>
<robot name="two">
  <link name="palm"><collision><geometry><box size="0.05 0.05 0.01"/></geometry></collision></link>
  <link name="a1"><collision><origin xyz="0 0 0.02"/><geometry><cylinder radius="0.005" length="0.04"/></geometry></collision></link>
  <link name="a2"><collision><geometry><mesh filename="box.obj" scale="1 1 1"/></geometry></collision></link>
  <link name="b1"><collision><geometry><sphere radius="0.008"/></geometry></collision></link>
  <joint name="ja1" type="revolute"><parent link="palm"/><child link="a1"/><origin xyz="0.02 0 0"/><axis xyz="0 1 0"/><limit lower="0" upper="1.5" effort="1" velocity="1"/></joint>
  <joint name="ja2" type="revolute"><parent link="a1"/><child link="a2"/><origin xyz="0 0 0.04"/><axis xyz="0 1 0"/><limit lower="0" upper="1.5" effort="1" velocity="1"/><mimic joint="ja1" multiplier="1" offset="0"/></joint>
  <joint name="jb1" type="revolute"><parent link="palm"/><child link="b1"/><origin xyz="-0.02 0 0.03"/><axis xyz="0 1 0"/><limit lower="-1.5" upper="0" effort="1" velocity="1"/></joint>
</robot>
"""
hand = """name: two
urdf: hand.urdf
palm_link: palm
workspace_margin: 5%
fingers:
  - {name: a, tip_link: a2, tip_offset: [0, 0, 0.01], tip_radius: 0.006}
  - {name: b, tip_link: b1, tip_offset: [0, 0, 0], tip_radius: 0.008}
rest: {ja1: 0.1}
"""
out("hand", "two_fingers.txt", hand + "%%URDF%%\n" + urdf)
cycle = urdf.replace('</robot>', '  <link name="world"/>\n  <joint name="loop" type="fixed"><parent link="a2"/><child link="palm"/></joint>\n</robot>')
out("hand", "cycle.txt", hand + "%%URDF%%\n" + cycle)
out("hand", "fixed_nan.txt", hand + "fixed_joints: {jb1: .nan}\n%%URDF%%\n" + urdf)
for name in ("sah", "barrett", "allegro"):
    d = os.path.join(root, "..", "..", "hands", name)
    y = open(os.path.join(d, "hand.yaml")).read()
    import re
    y = re.sub(r"(?m)^urdf:.*$", "urdf: hand.urdf", y)
    u = open(os.path.join(d, name + ".urdf")).read()
    out("hand", name + ".txt", y + "%%URDF%%\n" + u)

# shard parts (fuzz_part.cpp; first byte odd: re-sealed): tests/fuzz/corpus/part/ holds a part of
# 2 grasps written by `graspgen JOB --shard 1/2` (SAH, sphere, surface_points 3, rolls 2, seed 3),
# the same with a stale seal, and its header alone; they are kept as files, not generated here
