"""Exports of a grasp list with motions (format /3) that need numpy; `graspgen export --format
dexgraspbench` runs this module: python3 -m graspgen.export LIST.yaml --format dexgraspbench --out OUT

DexGraspBench (the benchmark of BODex, ICRA 2025, github.com/JYChen18/DexGraspBench) loads each
grasp with np.load(path, allow_pickle=True).item(): a dict of obj_scale, obj_pose, obj_path and the
hand's pregrasp_qpos, grasp_qpos, squeeze_qpos, each [x, y, z, qw, qx, qy, qz, joints...]
(lib/graspgen/io/format/exports.md says where each comes from in the list).
"""
import argparse
import os
import sys
import tempfile

import numpy

from . import _graspgen, read_grasp_list, InputError, Error

QPOS_KEYS = ("pregrasp_qpos", "grasp_qpos", "squeeze_qpos")


def _save(path, data):
    """np.save of a dict (a pickled 0-d object array), replacing path atomically"""
    folder = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(prefix=".graspgen-export-", suffix=".npy", dir=folder)
    try:
        with os.fdopen(fd, "wb") as f:
            numpy.save(f, data, allow_pickle=True)
        os.replace(tmp, path)
    except BaseException:
        os.unlink(tmp)
        raise


def dexgraspbench_arrays(grasps, path="", object_path=""):
    """the arrays of every grasp of a GraspList with motions: obj_scale, obj_pose (7), obj_path, hand,
    joint_names, ranks (N) and pregrasp_qpos, grasp_qpos, squeeze_qpos (N x (7 + joints))"""
    d = _graspgen._dexgraspbench_arrays(grasps, path, object_path)
    d["obj_scale"] = float(d["obj_scale"])
    d["ranks"] = numpy.asarray(d["ranks"], dtype=numpy.int64)
    return d


def dexgraspbench(grasps, out, path="", object_path=""):
    """writes a GraspList with motions for DexGraspBench. out ending in .npy: one dict with all
    grasps (the qpos arrays N x (7 + joints)); else a folder of one dict per grasp, 0.npy, 1.npy ...
    in rank order, each as the benchmark's evaluator loads it (qpos vectors 7 + joints). Returns
    the files written."""
    d = dexgraspbench_arrays(grasps, path, object_path)
    if out.endswith(".npy"):
        _save(out, d)
        return [out]
    if os.path.exists(out) and not os.path.isdir(out):
        raise InputError("%s: --out: expected a folder or a .npy file name, got a file (fix: give a folder or FILE.npy)" % out)
    os.makedirs(out, exist_ok=True)
    files = []
    for i, rank in enumerate(d["ranks"]):
        one = {k: d[k] for k in ("obj_scale", "obj_pose", "obj_path", "hand", "joint_names")}
        one.update({k: d[k][i].copy() for k in QPOS_KEYS})
        one["rank"] = int(rank)
        files.append(os.path.join(out, "%d.npy" % i))
        _save(files[-1], one)
    return files


def main(argv=None):
    p = argparse.ArgumentParser(prog="python3 -m graspgen.export", description=__doc__.split("\n\n")[0])
    p.add_argument("list", help="grasp list (YAML of format /3 with motions)")
    p.add_argument("--format", required=True, choices=["dexgraspbench"])
    p.add_argument("--out", required=True, help="FILE.npy (all grasps in one dict) or a folder (one .npy per grasp)")
    p.add_argument("--object-path", default="", help="obj_path: the object's MeshProcess folder (default: the list's mesh)")
    a = p.parse_args(argv)
    try:
        grasps = read_grasp_list(a.list)
        files = dexgraspbench(grasps, a.out, a.list, a.object_path)
    except InputError as e:
        print("error: %s" % e, file=sys.stderr)
        return 2
    except OSError as e:  # an unwritable --out: the user's to fix
        print("error: %s: cannot write: %s (fix: choose a writable --out)" % (a.out, e.strerror or e), file=sys.stderr)
        return 2
    except Error as e:
        print("error: %s" % e, file=sys.stderr)
        return 1
    print("%s: %d grasps for DexGraspBench (%s)" % (a.out, len(grasps), "one file" if len(files) == 1 and a.out.endswith(".npy") else "%d files" % len(files)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
