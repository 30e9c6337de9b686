# Ctrl-C during graspgen.plan() and graspgen.select(): SIGINT sent to the process while a long run
# is under way must raise KeyboardInterrupt within a bound (the library stops at its next frame,
# grasp or base), leave the previous outputs as they were and the module usable.
import os
import signal
import threading
import time

import pytest

import graspgen

BOUND = 2.0  # s from the signal to the exception (50 ms polling + a frame; a loaded machine)


@pytest.fixture(autouse=True)
def default_sigint():
    # Python's own handler (raises KeyboardInterrupt), whatever the runner installed
    old = signal.signal(signal.SIGINT, signal.default_int_handler)
    yield
    signal.signal(signal.SIGINT, old)


def interrupted(call, after=1.0):
    """Runs call() with SIGINT sent to this process `after` s later; returns the seconds from the
    signal to the KeyboardInterrupt."""
    sent = []

    def fire():
        sent.append(time.monotonic())
        os.kill(os.getpid(), signal.SIGINT)

    timer = threading.Timer(after, fire)
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            call()  # a run too short to be interrupted fails here (DID NOT RAISE)
        raised = time.monotonic()
    finally:
        timer.cancel()
        timer.join()
    assert sent, "the call raised KeyboardInterrupt before the signal was sent"
    return raised - sent[0]


def listing(folder):
    # every file (hidden staging folders included) with its bytes
    out = {}
    for root, dirs, files in os.walk(folder):
        for d in dirs:
            out[os.path.relpath(os.path.join(root, d), folder) + "/"] = b""
        for f in files:
            p = os.path.join(root, f)
            with open(p, "rb") as fh:
                out[os.path.relpath(p, folder)] = fh.read()
    return out


def test_ctrl_c_stops_a_plan(src, tmp_path):
    golden = graspgen.Job(src / "tests" / "golden" / "jobs" / "cylinder_sah.yaml")
    small = golden.replace(threads=1, output={"dir": str(tmp_path / "out")})
    # the workspace spheres into the cache (the big job shares them) and a previous set of outputs
    first = graspgen.plan(small, write=True)
    before = listing(tmp_path / "out")
    assert len(before) == 3, sorted(before)  # csv, yaml, summary
    # 2000 x 72 grid frames on one thread: minutes of planning, stopped after 1 s
    big = small.replace(positions=2000)
    latency = interrupted(lambda: graspgen.plan(big, write=True))
    print("plan: KeyboardInterrupt %.3f s after SIGINT" % latency)
    assert latency < BOUND, "KeyboardInterrupt %.2f s after SIGINT" % latency
    # nothing half-written: the previous set as it was, no staging folder, no temporaries
    assert listing(tmp_path / "out") == before
    # the same without write (a scratch folder): still interruptible
    assert interrupted(lambda: graspgen.plan(big)) < BOUND
    # the process stays usable: a second small plan gives the same list
    assert graspgen.plan(small).csv() == first.csv() == (src / "tests" / "golden" / "cylinder_sah.csv").read_text()


def test_ctrl_c_stops_a_selection(src, tmp_path):
    job = graspgen.Job(src / "tests" / "golden" / "jobs" / "mug_sah.yaml").replace(
        output={"dir": str(tmp_path / "gen"), "name": "mug_sah", "formats": ["yaml"]})
    graspgen.plan(job, write=True)
    sel = (src / "config" / "mug_select.yaml").read_text()
    sel = sel.replace("../out/default/mug_sah.yaml", str(tmp_path / "gen" / "mug_sah.yaml"))
    sel = sel.replace("robot: robots/", "robot: %s/config/robots/" % src).replace("scene: scenes/", "scene: %s/config/scenes/" % src)
    small = sel.replace("threads: 0 ", "threads: 1 ").replace("base_samples: 50 ", "base_samples: 2 ")
    # every base of 100,000 (0.9 s per 200 on one thread), every solution: far longer than the 3 s before
    # the signal (with a million bases the interrupt came 7 s late: their result slots are made and
    # freed outside the checks)
    big = small.replace("base_samples: 2 ", "base_samples: 100000 ").replace("solutions: 5 ", "solutions: 1000000 ")
    big = big.replace("solutions_per_base: 1 ", "solutions_per_base: 1000000 ")
    assert big != small and "threads: 1 " in small
    (tmp_path / "big.yaml").write_text(big)
    (tmp_path / "small.yaml").write_text(small)
    # 3 s: past the loading of the robot, scene and list (not interruptible), into the search
    latency = interrupted(lambda: graspgen.select(tmp_path / "big.yaml", out=tmp_path / "sel"), after=3.0)
    print("select: KeyboardInterrupt %.3f s after SIGINT" % latency)
    assert latency < BOUND, "KeyboardInterrupt %.2f s after SIGINT" % latency
    assert listing(tmp_path / "sel") == {}  # nothing written (the folder made, its staging removed)
    r = graspgen.select(tmp_path / "small.yaml", out=tmp_path / "sel")
    assert r["summary"]["bases_sampled"] >= 1 and r["outputs"]
