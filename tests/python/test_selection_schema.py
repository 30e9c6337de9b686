# The selection output format (lib/graspgen/io/format/selection_format.md) against its JSON Schemas:
# the YAML, CSV and summary that graspselect writes for the shipped selections (config/mug_select.yaml:
# UR5, analytic IK; config/panda_select.yaml: Panda, Ipopt refinement) validate; documented
# invariants the schema cannot say hold (order, frames, quaternion sign, the CSV equal to the
# YAML, the grasps those of the list); and outputs that break the format fail the validator.
import copy
import json
import math
import re
import subprocess

import numpy as np
import pytest
import yaml

from test_list_schema import read_csv, validator

# selection file, output name, solutions (the Panda's Ipopt refinement costs about a CPU second
# per solution: one keeps the test short)
SELECTIONS = {"mug": ("mug_select.yaml", "mug_ur5_sah", 5), "panda": ("panda_select.yaml", "mug_panda_sah", 1)}


@pytest.fixture(scope="module")
def runs(src, bindir, tmp_path_factory):
    """the outputs of the shipped selections, pointed at a small list of the mug (grid, 27 x 72)"""
    out = tmp_path_factory.mktemp("selection_runs")
    job = out / "job.yaml"
    job.write_text("hand: %s/hands/sah/hand.yaml\nobject: %s/objects/mug.yaml\nframes: grid\npositions: 27\n"
                   "orientations: 72\nranking: paper\nmin_epsilon: 0\nseed: 1\nthreads: 2\n"
                   "output: {dir: %s, name: mug_sah}\n" % (src, src, out))
    subprocess.run([str(bindir / "graspgen"), str(job), "--quiet"], check=True, stdout=subprocess.DEVNULL, timeout=300)
    runs = {}
    for key, (name, stem, solutions) in SELECTIONS.items():
        sel = (src / "config" / name).read_text()
        sel = re.sub(r"^solutions: [0-9]+", "solutions: %d" % solutions, sel, flags=re.M)
        sel = sel.replace("../out/default/mug_sah.yaml", str(out / "mug_sah.yaml"))
        sel = sel.replace("robot: robots/", "robot: %s/config/robots/" % src).replace("scene: scenes/", "scene: %s/config/scenes/" % src)
        (out / name).write_text(sel)
        subprocess.run([str(bindir / "graspselect"), str(out / name), "--threads", "2", "--quiet", "--out", str(out / key)],
                       check=True, stdout=subprocess.DEVNULL, timeout=300)
        runs[key] = {"yaml": yaml.safe_load((out / key / (stem + ".yaml")).read_text()),
                     "csv": read_csv(out / key / (stem + ".csv")),
                     "summary": json.loads((out / key / (stem + ".summary.json")).read_text()),
                     "selection": yaml.safe_load(sel)}
    runs["list"] = yaml.safe_load((out / "mug_sah.yaml").read_text())
    return runs


def rotation(q):
    w, x, y, z = q
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


@pytest.mark.parametrize("key", SELECTIONS)
def test_yaml_validates(src, runs, key):
    doc = runs[key]["yaml"]
    validator(src, "selection-1.schema.json").validate(doc)
    sols = doc["solutions"]
    assert sols, "%s found no solution: %s" % (key, doc["result"])
    assert doc["result"] == "%d solution(s) found" % len(sols)
    assert [s["solution"] for s in sols] == list(range(len(sols)))
    sel = runs[key]["selection"]
    assert len(sols) <= sel["solutions"]
    # merge order: base index, then the grasp's place in the list, then the IK branch
    order = [(s["base"]["index"], s["grasp"]["index"], s["ik_branch"]) for s in sols]
    assert order == sorted(order)
    grasps = runs["list"]["grasps"]
    p_WO = np.array(sel["object"]["position"])
    assert sel["object"]["rpy_deg"] == [0, 0, 0]  # so X_WO is the translation p_WO
    for s in sols:
        for pose in ("mobile_base_pose", "arm_base_pose", "palm_pose", "flange_pose"):
            q = s[pose]["quaternion"]
            assert abs(math.sqrt(sum(v * v for v in q)) - 1) < 1e-12 and q[0] >= 0, (key, pose)
        g = grasps[s["grasp"]["index"]]
        assert g["rank"] == s["grasp"]["rank"] and g["frame"] == s["grasp"]["frame_index"]
        assert s["hand_joints"] == g["joints"]  # the grasp's hand joints, every one by name
        # palm pose in the world: the list's palm pose (object frame) moved by X_WO
        assert np.allclose(s["palm_pose"]["position"], np.array(g["palm_position"]) + p_WO, atol=1e-12)
        assert np.allclose(rotation(s["palm_pose"]["quaternion"]), rotation(g["palm_quaternion_wxyz"]), atol=1e-12)
        # the mobile base stands on the floor at (x, y) with its yaw
        assert np.allclose(s["mobile_base_pose"]["position"], [s["base"]["x"], s["base"]["y"], sel["ring"]["base_height"]])
        yaw = s["base"]["yaw"]
        assert np.allclose(rotation(s["mobile_base_pose"]["quaternion"]),
                           [[math.cos(yaw), -math.sin(yaw), 0], [math.sin(yaw), math.cos(yaw), 0], [0, 0, 1]], atol=1e-12)
        assert s["clearance"]["distance"] >= sel.get("clearance", 0.002)


def test_ipopt_refined_is_reported(runs):
    # the Panda (ik: ipopt) refines; the UR5's analytic IK never does
    assert any(s["ipopt_refined"] for s in runs["panda"]["yaml"]["solutions"])
    assert not any(s["ipopt_refined"] for s in runs["mug"]["yaml"]["solutions"])
    assert runs["panda"]["summary"]["configurations"]["ipopt_refined"] >= 1


@pytest.mark.parametrize("key", SELECTIONS)
def test_csv_validates_and_equals_the_yaml(src, runs, key):
    doc, sols = runs[key]["csv"], runs[key]["yaml"]["solutions"]
    validator(src, "selection-1.csv.schema.json").validate(doc)
    assert len(doc["rows"]) == len(sols)
    arm, hand = list(sols[0]["arm_joints"]), list(sols[0]["hand_joints"])
    # the shipped lists carry the planner's motions: every solution checked its way in
    assert all("standoff" in s for s in sols), "a shipped selection solution without its stand-off"
    standoff = ["standoff_" + j for j in arm]
    assert doc["columns"][18:] == arm + hand + standoff
    for r, s in zip(doc["rows"], sols):
        assert len(r) == len(doc["columns"])
        assert [r["solution"], r["base_index"], r["grasp_rank"], r["grasp_index"], r["frame_index"], r["ik_branch"]] == \
               [s["solution"], s["base"]["index"], s["grasp"]["rank"], s["grasp"]["index"], s["grasp"]["frame_index"], s["ik_branch"]]
        assert [r["base_x"], r["base_y"], r["base_yaw"]] == [s["base"]["x"], s["base"]["y"], s["base"]["yaw"]]
        assert [r["palm_" + a] for a in "xyz"] == s["palm_pose"]["position"]
        assert [r["palm_q" + a] for a in "wxyz"] == s["palm_pose"]["quaternion"]
        assert [r["clearance"], r["joint_limit_margin"]] == [s["clearance"]["distance"], s["joint_limit_margin"]]
        assert [r[j] for j in arm] == list(s["arm_joints"].values())
        assert [r[j] for j in hand] == list(s["hand_joints"].values())
        assert [r["standoff_" + j] for j in arm] == list(s["standoff"]["arm_joints"].values())


@pytest.mark.parametrize("key", SELECTIONS)
def test_summary_validates(src, runs, key):
    s, sols = runs[key]["summary"], runs[key]["yaml"]["solutions"]
    validator(src, "selection_summary-1.schema.json").validate(s)
    assert s["solutions"] == len(sols) and s["result"] == runs[key]["yaml"]["result"]
    assert s["bases"]["used"] == s["bases"]["sampled"] - s["bases"]["in_collision"]
    assert s["configurations"]["collision_free"] >= len(sols)
    assert 0 <= s["timing"]["seconds_to_first_solution"] <= s["timing"]["seconds_total"]


def test_broken_outputs_fail_the_schema(src, runs):
    yv = validator(src, "selection-1.schema.json")
    good = runs["mug"]["yaml"]
    breaks = [
        lambda d: d.update(format="graspselect-solutions/2"),
        lambda d: d["solutions"][0]["palm_pose"].update(quaternion=[-0.5, 0.5, 0.5, 0.5]),  # w < 0
        lambda d: d["solutions"][0]["palm_pose"].update(quaternion=[1, 0, 0]),
        lambda d: d["solutions"][0].pop("ipopt_refined"),
        lambda d: d["solutions"][0].update(joint_limit_margin=1.5),
        lambda d: d["solutions"][0]["clearance"].update(between="wrist_3_link"),
        lambda d: d["solutions"][0]["grasp"].update(rank=0),
        lambda d: d["solutions"][0].update(arm_joints={}),
        lambda d: d.pop("hand"),
    ]
    for i, b in enumerate(breaks):
        d = copy.deepcopy(good)
        b(d)
        assert not yv.is_valid(d), "break %d passed the YAML schema" % i
    cv = validator(src, "selection-1.csv.schema.json")
    for b in [lambda d: d["columns"].__setitem__(12, "palm_qx"),
              lambda d: d["rows"][0].update(palm_qw=-0.1),
              lambda d: d["rows"][0].update(solution="one")]:
        d = copy.deepcopy(runs["mug"]["csv"])
        b(d)
        assert not cv.is_valid(d), "a broken CSV passed the CSV schema"
    sv = validator(src, "selection_summary-1.schema.json")
    for b in [lambda d: d["configurations"].pop("too_close"), lambda d: d["bases"].update(sampled=-1),
              lambda d: d.update(format="graspselect-summary/2")]:
        d = copy.deepcopy(runs["mug"]["summary"])
        b(d)
        assert not sv.is_valid(d), "a broken summary passed the summary schema"
