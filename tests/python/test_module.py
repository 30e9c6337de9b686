# The Python module (app/python/graspgen): models, jobs from a file or keywords, plan() giving the
# CLI's bytes, numpy views, list I/O, select(), errors with the CLI's messages, the GIL released
# while planning.
import json
import subprocess
import threading
import time

import numpy as np
import pytest

import graspgen


def cli(bindir, *args):
    return subprocess.run([str(bindir / "graspgen"), *map(str, args)], capture_output=True, text=True, timeout=300)


def cli_message(result):
    # the CLI prints "error: MESSAGE" and exits 2 for bad input
    assert result.returncode == 2, result.stderr
    assert result.stderr.startswith("error: "), result.stderr
    return result.stderr[len("error: "):].rstrip("\n")


def test_load_hand_and_object(src):
    hand = graspgen.load_hand(str(src / "hands" / "sah" / "hand.yaml"))
    assert hand.name == "sah" and hand.fingers[0] == "thumb" and len(hand.fingers) == 4
    assert hand.nq == len(hand.joint_names) and hand.lower.shape == (hand.nq,)
    assert np.all(hand.lower <= hand.rest) and np.all(hand.rest <= hand.upper)
    v, t = hand.mesh()
    assert v.shape[1] == 3 and t.shape[1] == 3 and t.max() < len(v)
    obj = graspgen.load_object(str(src / "objects" / "cylinder.yaml"))
    lo, hi = obj.bounds
    assert obj.vertices.shape[1] == 3 and obj.triangles.shape[1] == 3 and len(obj.samples) > 100
    assert np.all(obj.vertices >= lo - 1e-12) and np.all(obj.vertices <= hi + 1e-12)
    # scale overrides the descriptor's
    half = graspgen.load_object(str(src / "objects" / "cylinder.yaml"), target_size=0.5 * max(hi - lo))
    assert np.allclose(half.bounds[1] - half.bounds[0], 0.5 * (hi - lo))


def test_plan_gives_the_cli_list(src):
    job = graspgen.Job(src / "tests" / "golden" / "jobs" / "cylinder_sah.yaml")
    grasps = graspgen.plan(job)
    golden = (src / "tests" / "golden" / "cylinder_sah.csv").read_text()
    assert grasps.csv() == golden  # the same bytes as the CLI's (and the golden's)
    n = len(grasps)
    assert n == golden.count("\n") - 1 and grasps.outputs == []
    assert grasps.positions.shape == (n, 3) and grasps.quaternions.shape == (n, 4) and grasps.poses.shape == (n, 4, 4)
    assert np.allclose(np.linalg.norm(grasps.quaternions, axis=1), 1)
    assert np.allclose(grasps.poses[:, :3, 3], grasps.positions)
    assert np.all(np.diff(grasps.ranks) == 1) and grasps.epsilon.shape == (n,)
    assert grasps.joints.shape == (n, len(grasps.joint_names))
    assert grasps.summary["counts"]["written"] == n and grasps.summary["counts"]["frames"] == 12 * 72
    g = grasps[0]
    assert g.rank == 1 and list(g.joints) == grasps.joint_names
    assert np.allclose(g.joint_values, grasps.joints[0])
    assert g.contact_points.shape == (g.contact_count, 3) == g.contact_normals.shape
    assert np.allclose(np.linalg.norm(g.contact_normals, axis=1), 1)
    assert g.quality == {"epsilon": g.epsilon, "curvature_quality": g.curvature_quality}  # ranking: paper
    assert np.all(np.isnan(grasps.robustness))
    assert [f["finger"] for f in g.fingers] == ["thumb", "fore", "middle", "ring"]
    # rotation of the pose = the quaternion (w, x, y, z)
    w, x, y, z = g.quaternion
    R = np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                  [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                  [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])
    assert np.allclose(g.pose[:3, :3], R)
    assert len(grasps[:3]) == 3 and grasps[-1].rank == n and [h.rank for h in grasps][:2] == [1, 2]


def test_write_and_read_back(src, tmp_path):
    grasps = graspgen.plan(graspgen.Job(src / "tests" / "golden" / "jobs" / "mug_sah_links.yaml"))  # robust ranking
    graspgen.write_grasp_list(grasps, str(tmp_path / "mug.yaml"))
    graspgen.write_grasp_list(grasps, str(tmp_path / "mug.csv"))
    back = graspgen.read_grasp_list(str(tmp_path / "mug.yaml"))
    assert (tmp_path / "mug.yaml").read_text() == grasps.yaml() and (tmp_path / "mug.csv").read_text() == grasps.csv()
    # read back: the same numbers (the reader keeps a rotation matrix: quaternions to about 1e-15)
    assert len(back) == len(grasps) and np.array_equal(back.positions, grasps.positions)
    assert np.allclose(back.quaternions, grasps.quaternions, rtol=0, atol=1e-12)
    assert np.array_equal(back.joints, grasps.joints) and np.array_equal(back.epsilon, grasps.epsilon)
    assert np.array_equal(back.robustness, grasps.robustness) and not np.any(np.isnan(back.robustness))
    for a, b in zip(back, grasps):
        assert np.array_equal(a.contact_points, b.contact_points) and np.array_equal(a.contact_normals, b.contact_normals)
        assert [f["status"] for f in a.fingers + a.link_contacts] == [f["status"] for f in b.fingers + b.link_contacts]
    assert back.header["hand_name"] == "sah" and back.header["format"] == "graspgen-grasp-list/4"
    assert back[0].link_contacts is not None and back[0].quality["robustness"] == grasps[0].quality["robustness"]
    top = grasps[:2]
    graspgen.write_grasp_list(top, str(tmp_path / "top.yaml"))
    assert len(graspgen.read_grasp_list(str(tmp_path / "top.yaml"))) == 2


def test_plan_write_gives_the_cli_files(src, bindir, tmp_path):
    job = graspgen.Job(src / "tests" / "golden" / "jobs" / "box_sah.yaml").replace(output={"dir": str(tmp_path / "py")})
    grasps = graspgen.plan(job, write=True)
    assert job.output_dir == str(tmp_path / "py") and len(grasps.outputs) >= 3
    r = cli(bindir, src / "tests" / "golden" / "jobs" / "box_sah.yaml", "--out", tmp_path / "cli", "--quiet")
    assert r.returncode == 0, r.stderr
    for suffix in (".csv", ".yaml"):
        assert (tmp_path / "py" / ("box_sah" + suffix)).read_bytes() == (tmp_path / "cli" / ("box_sah" + suffix)).read_bytes()


def test_keyword_job(src, tmp_path):
    job = graspgen.Job(hand=src / "hands" / "sah" / "hand.yaml", object=str(src / "objects" / "cylinder.yaml"),
                       surface_points=25, rolls=np.int64(2), seed=3, friction=0.5,
                       output={"dir": str(tmp_path)})
    assert job.name == "cylinder_sah" and job.seed == 3 and job.parameters["surface_points"] == "25"
    grasps = graspgen.plan(job)
    assert grasps.summary["counts"]["frames"] == 50
    assert grasps.header["job"] == "Job(keyword arguments)"
    assert job.replace(threads=2).threads == 2 and job.threads == 1
    # the same keys in a file give the same list
    (tmp_path / "same.yaml").write_text(
        "hand: %s\nobject: %s\nsurface_points: 25\nrolls: 2\nseed: 3\n" % (
            src / "hands" / "sah" / "hand.yaml", src / "objects" / "cylinder.yaml"))
    assert graspgen.plan(graspgen.Job(tmp_path / "same.yaml")).csv() == grasps.csv()


def test_errors_carry_the_cli_messages(src, bindir, tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("hand: %s\nobject: %s\nfrictoin: 0.5\n" % (src / "hands" / "sah" / "hand.yaml", src / "objects" / "box.yaml"))
    with pytest.raises(graspgen.InputError) as e:
        graspgen.Job(bad)
    assert str(e.value) == cli_message(cli(bindir, bad, "--out", tmp_path / "o"))
    assert "frictoin" in str(e.value) and e.value.file == str(bad) and e.value.fix
    assert isinstance(e.value, ValueError)
    with pytest.raises(graspgen.InputError, match="missing.yaml"):
        graspgen.Job(tmp_path / "missing.yaml")
    # keyword jobs: the same checks, the key named
    with pytest.raises(graspgen.InputError, match=r"Job\(keyword arguments\).*frictoin"):
        graspgen.Job(hand=src / "hands" / "sah" / "hand.yaml", object=src / "objects" / "box.yaml", frictoin=0.5)
    with pytest.raises(graspgen.InputError, match="friction"):
        graspgen.Job(src / "config" / "default.yaml", friction=-1)
    with pytest.raises(graspgen.InputError, match="expected a number, text"):
        graspgen.Job(hand=object())
    # a tampered list: the message `graspgen verify` prints
    grasps = graspgen.plan(graspgen.Job(src / "tests" / "golden" / "jobs" / "mug_sah.yaml"))
    text = grasps.yaml().replace("rank: 2", "rank: 2 ", 1)
    (tmp_path / "tampered.yaml").write_text(text)
    with pytest.raises(graspgen.InputError) as e:
        graspgen.read_grasp_list(str(tmp_path / "tampered.yaml"))
    assert str(e.value) == cli_message(cli(bindir, "verify", tmp_path / "tampered.yaml"))
    # an unknown major version is refused by name
    (tmp_path / "v5.yaml").write_text(text.replace("graspgen-grasp-list/4", "graspgen-grasp-list/5"))
    with pytest.raises(graspgen.InputError, match="major version 5"):
        graspgen.read_grasp_list(str(tmp_path / "v5.yaml"))
    with pytest.raises(graspgen.InputError, match="--threads"):
        graspgen.select(src / "config" / "mug_select.yaml", threads=5000)


def test_plan_releases_the_gil(src):
    job = graspgen.Job(src / "tests" / "golden" / "jobs" / "mug_allegro.yaml")
    graspgen.plan(job)  # the workspace spheres into the cache first
    started, done, spent = threading.Event(), threading.Event(), []

    def run():
        started.set()
        t0 = time.process_time()
        graspgen.plan(job)
        spent.append(time.process_time() - t0)
        done.set()

    t = threading.Thread(target=run)
    t.start()
    started.wait()
    ticks = 0
    while not done.is_set():  # runs only while the planner does not hold the GIL
        ticks += 1
        time.sleep(0.001)
    t.join()
    assert ticks >= 20, "the main thread ran %d times during a %.2f s plan" % (ticks, spent[0])


def test_select(src, tmp_path):
    job = graspgen.Job(hand=src / "hands" / "sah" / "hand.yaml", object=src / "objects" / "mug.yaml", frames="grid",
                       positions=27, orientations=72, ranking="paper", min_epsilon=0, seed=1, threads=2,
                       output={"dir": str(tmp_path / "gen"), "name": "mug_sah"})
    graspgen.plan(job, write=True)
    sel = (src / "config" / "mug_select.yaml").read_text()
    sel = sel.replace("../out/default/mug_sah.yaml", str(tmp_path / "gen" / "mug_sah.yaml"))
    sel = sel.replace("robot: robots/", "robot: %s/config/robots/" % src).replace("scene: scenes/", "scene: %s/config/scenes/" % src)
    (tmp_path / "select.yaml").write_text(sel)
    r = graspgen.select(tmp_path / "select.yaml", threads=2, out=tmp_path / "sel")
    assert r["solutions"], r["message"]
    s = r["solutions"][0]
    assert s["palm_pose"].shape == (4, 4) and s["arm_joints"] and s["hand_joints"] and s["grasp_rank"] >= 1
    assert any(o.endswith(".yaml") for o in r["outputs"]) and all(str(tmp_path / "sel") in o for o in r["outputs"])
    # every field of the YAML output, with its value (clearance, joint_limit_margin and
    # ipopt_refined were missing)
    import yaml
    written = yaml.safe_load((tmp_path / "sel" / "mug_ur5_sah.yaml").read_text())["solutions"]
    assert len(written) == len(r["solutions"])

    def pose(m, w):
        # the 4x4 pose against the YAML's position and (w, x, y, z) quaternion
        qw, qx, qy, qz = w["quaternion"]
        R = np.array([[1 - 2 * (qy * qy + qz * qz), 2 * (qx * qy - qw * qz), 2 * (qx * qz + qw * qy)],
                      [2 * (qx * qy + qw * qz), 1 - 2 * (qx * qx + qz * qz), 2 * (qy * qz - qw * qx)],
                      [2 * (qx * qz - qw * qy), 2 * (qy * qz + qw * qx), 1 - 2 * (qx * qx + qy * qy)]])
        return np.allclose(m[:3, 3], w["position"], atol=1e-12) and np.allclose(m[:3, :3], R, atol=1e-12)

    for p, w in zip(r["solutions"], written):
        assert p["base_index"] == w["base"]["index"] and list(p["base"]) == [w["base"][k] for k in ("x", "y", "yaw")]
        assert [p["grasp_rank"], p["grasp_index"], p["frame"], p["branch"]] == \
               [w["grasp"]["rank"], w["grasp"]["index"], w["grasp"]["frame_index"], w["ik_branch"]]
        for key, yk in (("base_pose", "mobile_base_pose"), ("arm_base_pose", "arm_base_pose"), ("palm_pose", "palm_pose"),
                        ("flange_pose", "flange_pose")):
            assert pose(p[key], w[yk]), key
        assert p["arm_joints"] == w["arm_joints"] and p["hand_joints"] == w["hand_joints"]
        assert p["clearance"] == w["clearance"]["distance"] and p["clearance_between"] == w["clearance"]["between"]
        assert p["joint_limit_margin"] == w["joint_limit_margin"] and p["ipopt_refined"] is w["ipopt_refined"]
        assert 0 <= p["cpu_seconds"] and 0 <= p["seconds"]
    summary = json.loads((tmp_path / "sel" / "mug_ur5_sah.summary.json").read_text())
    S = r["summary"]
    assert [S["grasps_in_list"], S["grasps_hand_in_collision"], S["hand_vs_mobile_base"], S["too_close"], S["valid"],
            S["ipopt_refined"], S["ipopt_no_gain"], S["ipopt_blocked"], S["threads"]] == \
           [summary["grasps_considered"]["in_list"], summary["grasps_considered"]["hand_in_collision"],
            summary["candidates"]["hand_vs_mobile_base"], summary["configurations"]["too_close"],
            summary["configurations"]["collision_free"], summary["configurations"]["ipopt_refined"],
            summary["configurations"]["ipopt_no_gain"], summary["configurations"]["ipopt_blocked"], summary["timing"]["threads"]]
    assert S["reasons"] == summary["failures_by_reason"] and S["obstacles"] == summary["collisions_by_obstacle"]
    assert S["links"] == summary["collisions_by_link"]


def test_plan_and_plot_example(src, tmp_path):
    # scripts/examples/plan_and_plot.py on a small job: a PNG with the grasps drawn
    import os
    import sys
    out = tmp_path / "grasps.png"
    env = dict(os.environ)
    r = subprocess.run([sys.executable, str(src / "scripts" / "examples" / "plan_and_plot.py"), "--job",
                        str(src / "tests" / "golden" / "jobs" / "mug_sah.yaml"), "--top", "2", "--out", str(out)],
                       capture_output=True, text=True, timeout=300, env=env)
    assert r.returncode == 0, r.stderr
    assert "wrote" in r.stdout and out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and out.stat().st_size > 20000


@pytest.mark.parametrize("blocked, said", [("numpy", "numpy is missing"),
                                           ("graspgen._graspgen", "its C++ part does not load")])
def test_import_under_another_interpreter(blocked, said):
    # another python3 first in PATH (pyenv, a venv) lacks Debian's numpy, or cannot load the C++
    # part built for another Python: import says so, naming both interpreters (simulated here by
    # making that import fail in a child of this interpreter)
    import sys
    code = "import sys; sys.modules[%r] = None; import graspgen" % blocked
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert r.returncode != 0
    last = r.stderr.strip().splitlines()[-1]
    assert last.startswith("ImportError: graspgen: " + said), r.stderr
    assert sys.executable in last and graspgen._BUILT_FOR in last and "fix: run it with that interpreter" in last, last
