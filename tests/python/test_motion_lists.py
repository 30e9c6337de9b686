# List format /3 (issue 22; /4: the close direction) through every tool that reads and writes lists: a list with motions
# (made from a golden run's list, the motions written in and the list sealed as graspgen seals it)
# keeps them through thin and shake --out, validates against the /3 schemas, reads into the
# module's numpy arrays, and exports to MoveIt (moveit_msgs/Grasp YAML) and DexGraspBench (.npy).
import csv
import json
import math
import re
import subprocess

import jsonschema
import numpy as np
import pytest
import yaml

import graspgen

PYTHON = "/usr/bin/python3"  # Debian's, with numpy and yaml (scripts/setup.sh)


def fnv1a64(data):
    h = 0xCBF29CE484222325
    for b in data:
        h = ((h ^ b) * 0x100000001B3) & 0xFFFFFFFFFFFFFFFF
    return "%016x" % h


def seal(body):
    """the closing line graspgen writes: the grasp count and the digest of every byte before it"""
    count = len(yaml.safe_load(body)["grasps"] or [])
    return body + 'check: {grasps: %d, digest: "%s"}\n' % (count, fnv1a64(body.encode()))


def motion_of(g, i):
    """a motion for grasp g (a dict of the list): posture values from its joints, the approach
    towards the object's origin, the retreat away from it; distinct per grasp. The pre-grasp is the
    grasp's own joints (inside the hand's limits, which graspselect checks). Every other grasp is
    lifted: it closes along -z, not along its approach"""
    p = np.array(g["palm_position"], dtype=float)
    d = -p / np.linalg.norm(p)
    c = d if i % 2 == 0 else np.array([0.0, 0.0, -1.0])
    return {
        "pregrasp": dict(g["joints"]),
        "squeeze": {k: v + 0.01 * (i + 1) for k, v in g["joints"].items()},
        "approach": {"direction": [float(x) for x in d], "distance": 0.05 + 0.001 * i, "backoff": 0.01,
                     "close_direction": [float(x) for x in c]},
        "retreat": {"direction": [float(-x) for x in d], "distance": 0.1},
    }


def flow(v):
    if isinstance(v, dict):
        return "{" + ", ".join("%s: %s" % (k, flow(x)) for k, x in v.items()) + "}"
    if isinstance(v, list):
        return "[" + ", ".join(flow(x) for x in v) + "]"
    return repr(float(v))


def with_motions(text):
    """the list text with a motion block as each grasp's last key (format /4), sealed again"""
    body = text[: text.rindex("check: {grasps: ")]
    doc = yaml.safe_load(body)
    lines = body.split("\n")
    starts = [k for k, line in enumerate(lines) if line.startswith("  - rank: ")]
    ends = starts[1:] + [len(lines) - 1]
    for i in reversed(range(len(starts))):
        m = motion_of(doc["grasps"][i], i)
        block = ["    motion:"] + ["      %s: %s" % (k, flow(v)) for k, v in m.items()]
        lines[ends[i]:ends[i]] = block
    return seal("\n".join(lines))


@pytest.fixture(scope="module")
def motion_list(src, bindir, tmp_path_factory):
    out = tmp_path_factory.mktemp("motion_run")
    # the golden box_sah job without the planner's motions: this test writes its own, known ones
    golden = src / "tests" / "golden" / "jobs" / "box_sah.yaml"
    text = golden.read_text().replace("../../../", str(src) + "/")
    assert str(src) + "/hands/sah/hand.yaml" in text
    job = out / "box_sah_job.yaml"
    job.write_text(text + "motion: {plan: false}\n")
    subprocess.run([str(bindir / "graspgen"), str(job), "--out", str(out), "--quiet"], check=True,
                   stdout=subprocess.DEVNULL, timeout=300)
    text = (out / "box_sah.yaml").read_text()
    assert '\nformat: "graspgen-grasp-list/4"\n' in text
    path = out / "box_sah.motion.yaml"
    path.write_text(with_motions(text))
    return path


def motions(path):
    return [g["motion"] for g in yaml.safe_load(path.read_text())["grasps"]]


def by_frame(path):
    return {g["frame"]: g for g in yaml.safe_load(path.read_text())["grasps"]}


def validator(src, name):
    schema = json.loads((src / "lib" / "graspgen" / "io" / "format" / "schema" / name).read_text())
    jsonschema.Draft202012Validator.check_schema(schema)
    return jsonschema.Draft202012Validator(schema)


def cell(text):
    for kind in (int, float):
        try:
            return kind(text)
        except ValueError:
            pass
    return text


def test_module_reads_the_motions_as_arrays(motion_list):
    grasps = graspgen.read_grasp_list(str(motion_list))
    doc = yaml.safe_load(motion_list.read_text())
    n, names = len(grasps), grasps.joint_names
    assert n >= 3 and grasps.has_motion.all()
    assert grasps.pregrasp.shape == (n, len(names)) and grasps.squeeze.shape == (n, len(names))
    assert grasps.approach_directions.shape == (n, 3) and grasps.retreat_directions.shape == (n, 3)
    assert grasps.close_directions.shape == (n, 3)
    for a in (grasps.approach_distances, grasps.pregrasp_backoffs, grasps.retreat_distances):
        assert a.shape == (n,)
    for i, g in enumerate(doc["grasps"]):
        m = g["motion"]
        assert list(m["pregrasp"]) == names
        assert np.array_equal(grasps.pregrasp[i], [m["pregrasp"][k] for k in names])
        assert np.array_equal(grasps.squeeze[i], [m["squeeze"][k] for k in names])
        assert np.array_equal(grasps.approach_directions[i], m["approach"]["direction"])
        assert grasps.approach_distances[i] == m["approach"]["distance"]
        assert grasps.pregrasp_backoffs[i] == m["approach"]["backoff"]
        assert np.array_equal(grasps.close_directions[i], m["approach"]["close_direction"])
        assert np.array_equal(grasps.retreat_directions[i], m["retreat"]["direction"])
        assert grasps.retreat_distances[i] == m["retreat"]["distance"]
    one = grasps[1].motion
    assert list(one["pregrasp"]) == names and one["retreat_distance"] == doc["grasps"][1]["motion"]["retreat"]["distance"]
    assert np.array_equal(one["approach_direction"], grasps.approach_directions[1])
    assert np.array_equal(one["close_direction"], [0, 0, -1])
    # written again by the module: format /4, the motions to the bit (the palm quaternions may move
    # in their last digit: the reader keeps a rotation matrix)
    again = yaml.safe_load(grasps.yaml())
    assert again["format"] == "graspgen-grasp-list/4"
    assert [g["motion"] for g in again["grasps"]] == [g["motion"] for g in doc["grasps"]]


def test_a_v3_list_closes_along_its_approach(bindir, motion_list, tmp_path):
    # a /3 list has no close_direction: read, it closes along the approach; written again (thin),
    # it is a /4 list with that direction
    text = motion_list.read_text()
    body = text[: text.rindex("check: {grasps: ")].replace('format: "graspgen-grasp-list/4"', 'format: "graspgen-grasp-list/3"')
    body, cut = re.subn(r", close_direction: \[[^]]*\]", "", body)
    assert cut == len(yaml.safe_load(body)["grasps"]) >= 3
    old = tmp_path / "v3.yaml"
    old.write_text(seal(body))
    grasps = graspgen.read_grasp_list(str(old))
    assert np.array_equal(grasps.close_directions, grasps.approach_directions)
    again = tmp_path / "again.yaml"
    subprocess.run([str(bindir / "graspgen"), "thin", str(old), "3", "--out", str(again)], check=True,
                   stdout=subprocess.DEVNULL, timeout=120)
    doc = yaml.safe_load(again.read_text())
    assert doc["format"] == "graspgen-grasp-list/4"
    for g in doc["grasps"]:
        assert g["motion"]["approach"]["close_direction"] == g["motion"]["approach"]["direction"]
    # and a /4 list without it is bad input
    bad = tmp_path / "bad.yaml"
    bad.write_text(seal(body.replace('format: "graspgen-grasp-list/3"', 'format: "graspgen-grasp-list/4"')))
    r = subprocess.run([str(bindir / "graspgen"), "verify", str(bad)], capture_output=True, text=True, timeout=120)
    assert r.returncode == 2 and "close_direction" in r.stderr, r.stderr


def test_a_list_without_motions_reads_with_none(src, motion_list):
    plain = graspgen.read_grasp_list(str(motion_list.with_name("box_sah.yaml")))
    assert not plain.has_motion.any() and plain[0].motion is None
    assert np.isnan(plain.pregrasp).all() and np.isnan(plain.approach_distances).all()


def test_thin_and_shake_carry_the_motions_unchanged(bindir, motion_list, tmp_path):
    before = by_frame(motion_list)
    thin = tmp_path / "thin.yaml"
    subprocess.run([str(bindir / "graspgen"), "thin", str(motion_list), "3", "--out", str(thin)], check=True,
                   stdout=subprocess.DEVNULL, timeout=120)
    shaken = tmp_path / "shaken.yaml"
    subprocess.run([str(bindir / "graspgen"), "shake", str(thin), "--out", str(shaken), "--threads", "2"], check=True,
                   stdout=subprocess.DEVNULL, timeout=300)
    for path in (thin, shaken):
        after = by_frame(path)
        assert len(after) == 3
        for frame, g in after.items():
            assert g["motion"] == before[frame]["motion"], path
    assert all("shake" in g for g in by_frame(shaken).values())
    # and verify reads the shaken list
    subprocess.run([str(bindir / "graspgen"), "verify", str(shaken)], check=True, stdout=subprocess.DEVNULL, timeout=300)


def test_a_bad_motion_is_bad_input_naming_file_line_and_fix(bindir, motion_list, tmp_path):
    text = motion_list.read_text()
    body = text[: text.rindex("check: {grasps: ")]
    at = body.index("backoff: 0.01,")
    bad = tmp_path / "bad.yaml"
    bad.write_text(seal(body[:at] + "backoff: -0.01," + body[at + len("backoff: 0.01,"):]))
    r = subprocess.run([str(bindir / "graspgen"), "verify", str(bad)], capture_output=True, text=True, timeout=120)
    assert r.returncode == 2, r.stderr
    assert str(bad) + ":line " in r.stderr and "expected motion.approach.backoff >= 0" in r.stderr, r.stderr
    assert "(fix: regenerate the list with graspgen" in r.stderr, r.stderr


def test_lists_with_motions_validate_against_the_v4_schemas(src, motion_list):
    doc = yaml.safe_load(motion_list.read_text())
    validator(src, "grasp_list-4.schema.json").validate(doc)
    assert not validator(src, "grasp_list-2.schema.json").is_valid(doc)  # /2 does not take a /4 list
    assert not validator(src, "grasp_list-3.schema.json").is_valid(doc)  # nor /3
    yv = validator(src, "grasp_list-4.schema.json")
    import copy
    for b in [lambda d: d["grasps"][0]["motion"].pop("squeeze"),
              lambda d: d["grasps"][0]["motion"]["approach"].update(distance=-1),
              lambda d: d["grasps"][0]["motion"]["retreat"].update(direction=[1, 0]),
              lambda d: d["grasps"][0]["motion"]["approach"].pop("backoff"),
              lambda d: d["grasps"][0]["motion"]["approach"].pop("close_direction"),
              lambda d: d["grasps"][1]["motion"]["approach"].update(close_direction=[0, 0, -2]),
              lambda d: d["grasps"][0]["motion"].update(pregrasp={})]:
        d = copy.deepcopy(doc)
        b(d)
        assert not yv.is_valid(d)
    grasps = graspgen.read_grasp_list(str(motion_list))
    rows = list(csv.reader(grasps.csv().splitlines()))
    cols = rows[0]
    names = grasps.joint_names
    tail = ["approach_x", "approach_y", "approach_z", "approach_distance", "pregrasp_backoff", "close_x", "close_y", "close_z",
            "retreat_x", "retreat_y", "retreat_z", "retreat_distance"] + ["pregrasp_" + j for j in names] + ["squeeze_" + j for j in names]
    assert cols[-len(tail):] == tail
    table = {"columns": cols, "rows": [dict(zip(cols, map(cell, r))) for r in rows[1:]]}
    validator(src, "grasp_list-4.csv.schema.json").validate(table)
    from test_list_schema import check_csv_invariants
    check_csv_invariants(table, "box_sah with motions")
    for i, r in enumerate(table["rows"]):
        assert r["approach_distance"] == grasps.approach_distances[i]
        assert [r["close_" + k] for k in "xyz"] == list(grasps.close_directions[i])
        assert [r["squeeze_" + j] for j in names] == list(grasps.squeeze[i])


def test_moveit_export_fills_every_field(bindir, motion_list, tmp_path):
    out = tmp_path / "grasps.moveit.yaml"
    r = subprocess.run([str(bindir / "graspgen"), "export", str(motion_list), "--format", "moveit", "--out", str(out),
                        "--frame-id", "box"], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    # read with Debian's python3 and yaml, as a user would
    check = r"""
import sys, yaml
msgs = yaml.safe_load(open(sys.argv[1]))
fields = ["id", "pre_grasp_posture", "grasp_posture", "grasp_pose", "grasp_quality", "pre_grasp_approach",
          "post_grasp_retreat", "post_place_retreat", "max_contact_force", "allowed_touch_objects"]
for m in msgs:
    assert sorted(m) == sorted(fields), sorted(m)
    for k in ("pre_grasp_posture", "grasp_posture"):
        t = m[k]
        assert t["joint_names"] and t["points"] and set(t["header"]) == {"stamp", "frame_id"}
        for p in t["points"]:
            assert len(p["positions"]) == len(t["joint_names"]) and p["time_from_start"]["sec"] >= 1
    assert m["grasp_pose"]["header"]["frame_id"] == "box"
    for k in ("pre_grasp_approach", "post_grasp_retreat", "post_place_retreat"):
        g = m[k]
        assert g["direction"]["header"]["frame_id"] == "box" and set(g["direction"]["vector"]) == {"x", "y", "z"}
        assert g["desired_distance"] > 0 and g["min_distance"] == g["desired_distance"]
    assert m["allowed_touch_objects"] == ["box"]
print(len(msgs))
"""
    r = subprocess.run([PYTHON, "-c", check, str(out)], capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    msgs = yaml.safe_load(out.read_text())
    grasps = graspgen.read_grasp_list(str(motion_list))
    assert int(r.stdout) == len(grasps) == len(msgs)
    for i, m in enumerate(msgs):
        o = m["grasp_pose"]["pose"]["orientation"]
        w, x, y, z = grasps.quaternions[i]  # the list is (w, x, y, z); MoveIt (x, y, z, w)
        assert [o["x"], o["y"], o["z"], o["w"]] == [x, y, z, w]
        p = m["grasp_pose"]["pose"]["position"]
        assert [p["x"], p["y"], p["z"]] == list(grasps.positions[i])
        assert m["id"] == "grasp_%d" % (i + 1)
        assert m["pre_grasp_posture"]["joint_names"] == grasps.joint_names
        assert m["pre_grasp_posture"]["points"][0]["positions"] == list(grasps.pregrasp[i])
        points = m["grasp_posture"]["points"]
        assert points[0]["positions"] == list(grasps.joints[i]) and points[1]["positions"] == list(grasps.squeeze[i])
        a = m["pre_grasp_approach"]
        if i % 2 == 0:  # closes along its approach: MoveIt's one line is both
            assert [a["direction"]["vector"][k] for k in "xyz"] == list(grasps.approach_directions[i])
            assert math.isclose(a["desired_distance"], grasps.approach_distances[i] + grasps.pregrasp_backoffs[i], rel_tol=1e-15)
        else:  # lifted: the line that ends at the grasp is the close's
            assert [a["direction"]["vector"][k] for k in "xyz"] == list(grasps.close_directions[i]) == [0, 0, -1]
            assert a["desired_distance"] == grasps.pregrasp_backoffs[i]
        back = m["post_place_retreat"]
        assert [back["direction"]["vector"][k] for k in "xyz"] == [-a["direction"]["vector"][k] for k in "xyz"]
        assert m["post_grasp_retreat"]["desired_distance"] == grasps.retreat_distances[i]
        assert m["grasp_quality"] == grasps.epsilon[i]


def test_dexgraspbench_export_matches_the_list(bindir, motion_list, tmp_path):
    grasps = graspgen.read_grasp_list(str(motion_list))
    n, J = len(grasps), len(grasps.joint_names)
    out = tmp_path / "box.npy"
    r = subprocess.run([str(bindir / "graspgen"), "export", str(motion_list), "--format", "dexgraspbench", "--out", str(out),
                        "--object-path", "/data/box_processed"], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    d = np.load(out, allow_pickle=True).item()
    assert d["obj_path"] == "/data/box_processed" and d["obj_scale"] == grasps.header["object_scale"]
    assert list(d["obj_pose"]) == [0, 0, 0, 1, 0, 0, 0]
    assert d["joint_names"] == grasps.joint_names and list(d["ranks"]) == list(range(1, n + 1))
    for k in ("pregrasp_qpos", "grasp_qpos", "squeeze_qpos"):
        assert d[k].shape == (n, 7 + J), k
    for k, joints in (("grasp_qpos", grasps.joints), ("squeeze_qpos", grasps.squeeze), ("pregrasp_qpos", grasps.pregrasp)):
        assert np.array_equal(d[k][:, 3:7], grasps.quaternions), k  # w first, as MuJoCo
        assert np.array_equal(d[k][:, 7:], joints), k
    assert np.array_equal(d["grasp_qpos"][:, :3], grasps.positions)
    pre = grasps.positions - grasps.pregrasp_backoffs[:, None] * grasps.close_directions
    assert np.allclose(d["pregrasp_qpos"][:, :3], pre, atol=1e-15, rtol=0)
    assert not np.array_equal(d["pregrasp_qpos"][:, :3], d["grasp_qpos"][:, :3])
    # a folder: one dict per grasp, as the benchmark's evaluator loads it
    folder = tmp_path / "graspdata"
    r = subprocess.run([str(bindir / "graspgen"), "export", str(motion_list), "--format", "dexgraspbench", "--out", str(folder)],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    assert sorted(p.name for p in folder.iterdir()) == sorted("%d.npy" % i for i in range(n))
    one = np.load(folder / "1.npy", allow_pickle=True).item()
    assert one["rank"] == 2 and one["obj_path"] == grasps.header["object_mesh"]
    for k in ("pregrasp_qpos", "grasp_qpos", "squeeze_qpos"):
        assert one[k].shape == (7 + J,) and np.array_equal(one[k], d[k][1])


def test_exports_refuse_a_list_without_motions(bindir, motion_list, tmp_path):
    plain = motion_list.with_name("box_sah.yaml")
    for fmt, out in (("moveit", tmp_path / "m.yaml"), ("dexgraspbench", tmp_path / "d.npy")):
        r = subprocess.run([str(bindir / "graspgen"), "export", str(plain), "--format", fmt, "--out", str(out)],
                           capture_output=True, text=True, timeout=120)
        assert r.returncode == 2, (fmt, r.stderr)
        assert "has no motion" in r.stderr and "regenerate the list with the planner's motions" in r.stderr, r.stderr
        assert str(plain) in r.stderr and "grasp 1" in r.stderr, r.stderr
        assert not out.exists()


def test_graspselect_reads_a_list_with_motions(src, bindir, motion_list, tmp_path):
    config = src / "config"
    selection = tmp_path / "select.yaml"
    selection.write_text("""grasps: %s
robot: %s
scene: %s
object: {position: [0, 0, 0.8], rpy_deg: [0, 0, 0]}
ring: {inner_radius: 0.5, outer_radius: 1.1, base_height: 0.0, yaw: face_object, yaw_jitter_deg: 20}
base_samples: 10
seed: 1
solutions: 1
threads: 2
output: {dir: %s, name: box_select}
""" % (motion_list, config / "robots" / "ur5_sah.yaml", config / "scenes" / "mug_table.yaml", tmp_path / "out"))
    r = subprocess.run([str(bindir / "graspselect"), str(selection)], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    # the made-up ways in (straight at the box's origin) are checked, not trusted: the summary
    # counts every grasp as one with a motion, and a solution, if any, has its stand-off (the
    # shipped selections' solutions do: test_selection_schema.py)
    summary = json.loads((tmp_path / "out" / "box_select.summary.json").read_text())
    assert summary["approach"]["grasps_without_motion"] == 0, summary["approach"]
    sols = yaml.safe_load((tmp_path / "out" / "box_select.yaml").read_text())["solutions"]
    assert all("standoff" in s for s in sols)
    # here each made-up pre-grasp is the grasp's own closed posture, 1 cm back: every grasp free
    # at the grasp hits the box (or the table) on its way in, and is counted so
    free = summary["grasps_considered"]["tried"] - summary["grasps_considered"]["hand_in_collision"]
    assert free > 0 and summary["approach"]["grasps_blocked"] == free, summary
    reasons = summary["failures_by_reason"]
    assert reasons.get("approach_hand_vs_object", 0) + reasons.get("approach_hand_vs_scene", 0) == free, reasons
