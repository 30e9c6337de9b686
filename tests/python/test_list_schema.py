# The list format (lib/graspgen/io/format/grasp_list_format.md) against its JSON Schemas: every shipped golden CSV,
# and the YAML list the CLI writes beside it for the golden job, validates against the schema of
# its version (the YAML's format line: 3; a list of version 2 against the /2 schemas); so does a
# shaken list (lists with motions: test_motion_lists.py);
# documented invariants the schema cannot say (ranks in order, unit quaternions and normals, the
# closing count) hold; and a list that breaks the format fails the validator.
import copy
import csv
import json
import subprocess

import jsonschema
import pytest
import yaml

GOLDENS = ["box_sah", "cylinder_barrett_links", "cylinder_franka_pads", "cylinder_sah", "mug_allegro", "mug_sah", "mug_sah_links"]
FINGER_COLUMNS = ["contact", "px", "py", "pz", "nx", "ny", "nz", "triangle", "curvature_score"]


def validator(src, name):
    schema = json.loads((src / "lib" / "graspgen" / "io" / "format" / "schema" / name).read_text())
    jsonschema.Draft202012Validator.check_schema(schema)
    return jsonschema.Draft202012Validator(schema)


def major(doc):
    """the format's major version of a YAML list, e.g. 3 of graspgen-grasp-list/3.1"""
    return int(doc["format"].split("/")[1].split(".")[0])


def cell(text):
    for kind in (int, float):
        try:
            return kind(text)
        except ValueError:
            pass
    return text


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    columns = rows[0]
    return {"columns": columns, "rows": [dict(zip(columns, map(cell, r))) for r in rows[1:]]}


def norm(v):
    return sum(x * x for x in v) ** 0.5


def check_csv_invariants(doc, name):
    cols = doc["columns"]
    assert [r["rank"] for r in doc["rows"]] == list(range(1, len(doc["rows"]) + 1)), name
    for r in doc["rows"]:
        assert abs(norm([r["qw"], r["qx"], r["qy"], r["qz"]]) - 1) < 1e-9, name
        assert len(r) == len(cols), name
    # the per-finger groups: nine columns each, named F_contact ... F_curvature_score
    groups = [c[: -len("_contact")] for c in cols if c.endswith("_contact")]
    assert groups, name
    start = cols.index(groups[0] + "_contact")
    # the motion columns (version 3, when a grasp has a motion) come after the finger groups
    end = cols.index("approach_x") if "approach_x" in cols else len(cols)
    assert end - start == 9 * len(groups), name
    for g, finger in enumerate(groups):
        assert cols[start + 9 * g: start + 9 * g + 9] == [finger + "_" + c for c in FINGER_COLUMNS], name
        for r in doc["rows"]:
            if r[finger + "_contact"] == 1:
                assert abs(norm([r[finger + "_n" + a] for a in "xyz"]) - 1) < 1e-9, name


def check_yaml_invariants(doc, name):
    grasps = doc["grasps"]
    assert doc["check"]["grasps"] == len(grasps), name
    assert [g["rank"] for g in grasps] == list(range(1, len(grasps) + 1)), name
    fingers = None
    for g in grasps:
        assert abs(norm(g["palm_quaternion_wxyz"]) - 1) < 1e-9, name
        names = [f["finger"] for f in g["fingers"]]
        fingers = fingers or names
        assert names == fingers, name  # every grasp lists every finger, in planning order
        touching = [f for f in g["fingers"] + g.get("link_contacts", []) if f["status"] == "contact"]
        assert g["contact_count"] == len(touching), name
        for f in touching:
            assert abs(norm(f["normal"]) - 1) < 1e-9, name


@pytest.fixture(scope="module")
def lists(src, bindir, tmp_path_factory):
    """the YAML and CSV the CLI writes for each golden job"""
    out = tmp_path_factory.mktemp("golden_runs")
    for name in GOLDENS:
        job = src / "tests" / "golden" / "jobs" / (name + ".yaml")
        subprocess.run([str(bindir / "graspgen"), str(job), "--out", str(out), "--quiet"], check=True,
                       stdout=subprocess.DEVNULL, timeout=300)
    return out


@pytest.mark.parametrize("name", GOLDENS)
def test_golden_csv_validates(src, lists, name):
    # the CSV has no format line: its version is its YAML twin's (the run writes the golden's bytes)
    doc = read_csv(src / "tests" / "golden" / (name + ".csv"))
    assert doc["rows"], "golden %s has no grasp" % name
    version = major(yaml.safe_load((lists / (name + ".yaml")).read_text()))
    validator(src, "grasp_list-%d.csv.schema.json" % version).validate(doc)
    check_csv_invariants(doc, name)


@pytest.mark.parametrize("name", GOLDENS)
def test_golden_yaml_validates(src, lists, name):
    # the YAML twin of the shipped golden: the run writes the golden CSV's bytes beside it
    assert (lists / (name + ".csv")).read_bytes() == (src / "tests" / "golden" / (name + ".csv")).read_bytes()
    doc = yaml.safe_load((lists / (name + ".yaml")).read_text())
    assert doc["format"] == "graspgen-grasp-list/4"
    validator(src, "grasp_list-%d.schema.json" % major(doc)).validate(doc)
    check_yaml_invariants(doc, name)
    # /2 is still read: a list without motions is a /2 list but for its format line
    validator(src, "grasp_list-2.schema.json").validate(dict(doc, format="graspgen-grasp-list/2"))


def test_shaken_list_validates(src, bindir, lists, tmp_path):
    # the optional shake fields (YAML shake: {...}, CSV shake_* columns)
    out = tmp_path / "mug_shaken.yaml"
    subprocess.run([str(bindir / "graspgen"), "shake", str(lists / "mug_sah.yaml"), "--out", str(out), "--threads", "2"],
                   check=True, stdout=subprocess.DEVNULL, timeout=300)
    doc = yaml.safe_load(out.read_text())
    assert doc["grasps"] and all("shake" in g for g in doc["grasps"])
    validator(src, "grasp_list-4.schema.json").validate(doc)
    csv_doc = read_csv(out.with_suffix(".csv"))
    assert "shake_pass" in csv_doc["columns"]
    validator(src, "grasp_list-4.csv.schema.json").validate(csv_doc)


def test_broken_lists_fail_the_schema(src, lists):
    yv = validator(src, "grasp_list-4.schema.json")
    good = yaml.safe_load((lists / "mug_sah_links.yaml").read_text())
    assert yv.is_valid(good)
    breaks = [
        lambda d: d.update(format="graspgen-grasp-list/5"),
        lambda d: d.update(format="graspgen-grasp-list/3"),
        lambda d: d.update(format="graspgen-grasp-list/2"),
        lambda d: d["grasps"][0].update(palm_quaternion_wxyz=[1, 0, 0]),
        lambda d: d["grasps"][0]["fingers"][0].update(status="touching"),
        lambda d: d["grasps"][0]["fingers"][0].pop("normal"),
        lambda d: d["grasps"][0].update(rank=0),
        lambda d: d["grasps"][0]["quality"].update(robustness=1.5),
        lambda d: d.pop("check"),
        lambda d: d["header"]["hand"].pop("digest"),
    ]
    for i, b in enumerate(breaks):
        d = copy.deepcopy(good)
        b(d)
        assert not yv.is_valid(d), "break %d passed the YAML schema" % i
    cv = validator(src, "grasp_list-4.csv.schema.json")
    doc = read_csv(src / "tests" / "golden" / "mug_sah.csv")
    for b in [lambda d: d["columns"].__setitem__(5, "qx"),
              lambda d: d["rows"][0].update(thumb_contact=2),
              lambda d: d["rows"][0].update(rank="one")]:
        d = copy.deepcopy(doc)
        b(d)
        assert not cv.is_valid(d), "a broken CSV passed the CSV schema"
