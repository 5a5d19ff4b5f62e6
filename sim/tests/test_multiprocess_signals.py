"""Stopping a multi-process run (issue 14's rules for issue 11's three processes): SIGTERM or
SIGINT to `tools/bluefoot sim --multiprocess` or to `bluefoot_sim --multiprocess` ends the
simulator and both lockstep nodes with an interrupted summary that still holds the nodes' fields;
SIGKILL of the simulator ends the nodes by themselves."""
import json
import os
import signal
import subprocess
import sys
import time

import lcm
import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(REPO, "tools", "bluefoot_cli", "tests"))
sys.path.insert(0, os.path.join(REPO, "tools"))

import proc_tree as pt  # noqa: E402
from bluefoot_cli.simtools import runner  # noqa: E402

BUILD = os.environ.get("BLUEFOOT_BUILD_DIR") or os.path.join(REPO, "build", "host")
SIM = os.path.join(BUILD, "sim", "bluefoot_sim")
SCENARIO = os.path.join(REPO, "sim", "scenarios", "lower_brain_stand.yaml")

pytestmark = pytest.mark.skipif(not runner.netns_available(),
                                reason="no network namespaces (unshare -n) here")


@pytest.fixture(autouse=True)
def _subreaper():
    pt.become_subreaper()
    yield
    pt.kill_leftovers()


def _has_socket(pid):
    try:
        return any(os.readlink(f"/proc/{pid}/fd/{fd}").startswith("socket:")
                   for fd in os.listdir(f"/proc/{pid}/fd"))
    except OSError:
        return False


def _sims():
    # bluefoot_sim processes (the command runs the build it chooses: match the program's name).
    return [pid for pid, c in pt.live_tree().items()
            if os.path.basename(c.split(" ")[0]) == "bluefoot_sim" and _has_socket(pid)]


def _wait_for_three(log, min_bytes):
    # The master and its two nodes, past their start, and the run under way (its log grows).
    pt.wait_for(lambda: len(_sims()) == 3, 30, "the simulator and its two lockstep nodes")
    pt.wait_for(lambda: os.path.exists(log) and os.path.getsize(log) > min_bytes, 60,
                f"the log {log} to grow")


def _last_event(path):
    last = None
    for e in lcm.EventLog(path, "r"):
        last = e.channel
    return last


def _assert_nodes_counted(s):
    # Fields only the nodes compute: the lower brain's enable and its bus counters, the RM48 end's
    # receive counters (a master alone would report zeros and no event).
    assert [e["cause"] for e in s["safety_events"]][:1] == ["command"], s["safety_events"]
    assert s["links"]["servo_bus"]["packets"] > 0, s["links"]
    assert s["links"]["tm4c_rm48"]["packets"] > 0, s["links"]


@pytest.mark.parametrize("signum", [signal.SIGTERM, signal.SIGINT])
def test_the_command_stops_all_three_with_an_interrupted_summary(tmp_path, signum):
    out = tmp_path / "run"
    p = pt.start(pt.bluefoot("sim", "--scenario", SCENARIO, "--duration", "300",
                             "--multiprocess", "--out", str(out), "--no-plots"),
                 tmp=str(tmp_path))
    _wait_for_three(str(out / "run.lcmlog"), 3_000_000)  # past the enable at 0.304 s
    err = pt.stop_and_check(p, signum)
    assert "interrupted" in err, err
    s = json.load(open(out / "summary.json"))
    assert s["interrupted"] is True and s["stopped_by"] == signal.Signals(signum).name, s
    assert 0.3 < s["sim_time_s"] < 300, s
    _assert_nodes_counted(s)
    assert _last_event(str(out / "run.lcmlog")) == "RUN_METRICS"  # closed after a step, not cut


def test_the_binary_stops_at_a_step_and_takes_its_nodes_along(tmp_path):
    log = tmp_path / "x.lcmlog"
    p = pt.start(runner.in_private_netns([SIM, "--scenario", SCENARIO, "--duration", "300",
                                          "--log", str(log), "--json", "--multiprocess"]),
                 tmp=str(tmp_path))
    _wait_for_three(str(log), 3_000_000)
    pt.stop_and_check(p, signal.SIGTERM)  # the master alone: it stops its nodes
    s = json.loads(open(p.out_path).read().strip().splitlines()[-1])
    assert s["interrupted"] is True and s["stopped_by"] == "SIGTERM", s
    assert s["steps"] == round(s["sim_time_s"] * 1000), s
    _assert_nodes_counted(s)


def test_the_nodes_end_when_the_simulator_is_killed(tmp_path):
    log = tmp_path / "x.lcmlog"
    p = pt.start(runner.in_private_netns([SIM, "--scenario", SCENARIO, "--duration", "300",
                                          "--log", str(log), "--json", "--multiprocess"]),
                 tmp=str(tmp_path))
    _wait_for_three(str(log), 100_000)
    t0 = time.monotonic()
    p.kill()
    p.wait()
    pt.wait_for(lambda: not pt.live_tree(), 1.5, "the nodes to end with the simulator")
    assert time.monotonic() - t0 < 1.5


def test_a_node_that_dies_ends_the_run_with_a_lockstep_error(tmp_path):
    log = tmp_path / "x.lcmlog"
    p = pt.start(runner.in_private_netns([SIM, "--scenario", SCENARIO, "--duration", "300",
                                          "--log", str(log), "--json", "--multiprocess"]),
                 tmp=str(tmp_path))
    _wait_for_three(str(log), 100_000)
    node = [pid for pid in _sims() if "--lockstep-node" in pt.live_tree()[pid]][0]
    os.kill(node, signal.SIGKILL)
    rc = p.wait(5)
    err = open(p.err_path).read()
    assert rc == 6, (rc, err)
    assert "lockstep" in err, err
    pt.wait_for(lambda: not pt.live_tree(), 3.0, "the other node to end")


def test_a_controller_that_writes_the_world_directly_is_refused():
    # The stand-up test controller sets the servo goals in the world: it has no processor.
    r = subprocess.run(runner.in_private_netns(
        [SIM, "--scenario", os.path.join(REPO, "sim", "scenarios", "stand_flat.yaml"),
         "--duration", "1", "--json", "--multiprocess"]), capture_output=True, text=True)
    assert r.returncode == 3, (r.returncode, r.stderr)
    assert "key 'controller'" in r.stderr and "firmware" in r.stderr, r.stderr
    assert r.stdout == ""
