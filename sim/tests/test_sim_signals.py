"""Stopping the simulator (issue 14): `tools/bluefoot sim`, the bluefoot_sim binary and the
multi-process lockstep run end, with everything they started, on SIGTERM, SIGINT, SIGHUP and when
their parent is SIGKILLed; a requested log stays readable and the summary says interrupted."""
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

import proc_tree as pt  # noqa: E402

BUILD = os.environ.get("BLUEFOOT_BUILD_DIR") or os.path.join(REPO, "build", "host")
SIM = os.path.join(BUILD, "sim", "bluefoot_sim")
DEMO = os.path.join(BUILD, "sim", "bluefoot_sil_demo")
SCENARIO = os.path.join(REPO, "sim", "scenarios", "stand_flat.yaml")


@pytest.fixture(autouse=True)
def _subreaper():
    pt.become_subreaper()
    yield
    pt.kill_leftovers()


def _events(path):
    """Every event of an LCM log, read with LCM's own reader (raises on a corrupt log)."""
    return [(e.channel, len(e.data)) for e in lcm.EventLog(path, "r")]


def _wait_for_log(path, timeout_s=60):
    pt.wait_for(lambda: os.path.exists(path) and os.path.getsize(path) > 10000, timeout_s,
                f"the log {path} to grow")


def test_sigterm_to_the_command_keeps_a_readable_log_and_an_interrupted_summary(tmp_path):
    out = tmp_path / "run"
    p = pt.start(pt.bluefoot("sim", "--duration", "300", "--out", str(out), "--no-plots"),
                 tmp=str(tmp_path))
    _wait_for_log(str(out / "run.lcmlog"))
    err = pt.stop_and_check(p, signal.SIGTERM)
    assert "interrupted" in err and str(out) in err, err
    s = json.load(open(out / "summary.json"))
    assert s["interrupted"] is True and s["stopped_by"] == "SIGTERM", s
    assert 0 < s["sim_time_s"] < 300 and s["duration_s"] == 300, s
    events = _events(str(out / "run.lcmlog"))
    assert len(events) > 10
    assert events[-1][0] == "RUN_METRICS"  # the log was closed after the last step, not cut
    assert s["log_sha256"] and len(s["log_sha256"]) == 64


def test_sigint_without_out_leaves_no_temporary_file(tmp_path):
    tmp = tmp_path / "tmp"
    tmp.mkdir()
    env = dict(os.environ, TMPDIR=str(tmp))
    p = pt.start(pt.bluefoot("sim", "--duration", "300"), env=env, tmp=str(tmp_path))
    pt.wait_for_process("bluefoot_sim")
    time.sleep(0.5)
    pt.stop_and_check(p, signal.SIGINT)
    assert os.listdir(tmp) == []
    assert open(p.out_path).read() == ""  # no summary table that would look complete


def test_sigkill_of_the_command_the_simulator_stops_by_itself(tmp_path):
    tmp = tmp_path / "tmp"
    tmp.mkdir()
    out = tmp_path / "run"
    p = pt.start(pt.bluefoot("sim", "--duration", "300", "--out", str(out)),
                 env=dict(os.environ, TMPDIR=str(tmp)), tmp=str(tmp_path))
    _wait_for_log(str(out / "run.lcmlog"))  # the run is under way (past the simulator's start)
    t0 = time.monotonic()
    p.kill()
    p.wait()
    pt.wait_for(lambda: not pt.live_tree(), 2.0, "the simulator to notice its parent died")
    assert time.monotonic() - t0 < 2.0
    assert os.listdir(tmp) == []
    assert _events(str(out / "run.lcmlog"))[-1][0] == "RUN_METRICS"  # closed, not cut


def test_sigkill_without_out_leaves_no_temporary_file(tmp_path):
    tmp = tmp_path / "tmp"
    tmp.mkdir()
    p = pt.start(pt.bluefoot("sim", "--duration", "300"), env=dict(os.environ, TMPDIR=str(tmp)),
                 tmp=str(tmp_path))
    pt.wait_for_process("bluefoot_sim")
    p.kill()
    p.wait()
    pt.wait_for(lambda: not pt.live_tree(), 2.0, "the simulator to stop")
    assert os.listdir(tmp) == []  # the log was an unnamed file: nothing to leave behind


@pytest.mark.parametrize("signum", [signal.SIGTERM, signal.SIGINT, signal.SIGHUP])
def test_the_binary_stops_at_a_step_and_says_interrupted(tmp_path, signum):
    log = tmp_path / "x.lcmlog"
    p = pt.start([SIM, "--scenario", SCENARIO, "--duration", "300", "--log", str(log), "--json"],
                 tmp=str(tmp_path))
    _wait_for_log(str(log))
    err = pt.stop_and_check(p, signum)
    s = json.loads(open(p.out_path).read().strip().splitlines()[-1])
    assert s["interrupted"] is True and s["stopped_by"] == signal.Signals(signum).name
    assert 0 < s["sim_time_s"] < 300 and s["steps"] == round(s["sim_time_s"] * 1000), s
    events = _events(str(log))
    assert events[-1][0] == "RUN_METRICS" and len(events) == s["log_events"], (
        len(events), s["log_events"])


def test_the_binary_stops_within_a_second_when_its_parent_is_killed(tmp_path):
    log = tmp_path / "x.lcmlog"
    # A shell as the parent; SIGKILL gives it no chance to pass anything on.
    sh = pt.start(["sh", "-c", f'"{SIM}" --scenario "{SCENARIO}" --duration 300 --log "{log}" '
                   f'--json > "{tmp_path}/sim.json" & wait'], tmp=str(tmp_path))
    _wait_for_log(str(log))
    t0 = time.monotonic()
    sh.kill()
    sh.wait()
    pt.wait_for(lambda: not pt.live_tree(), 1.5, "bluefoot_sim to stop after its parent died")
    assert time.monotonic() - t0 < 1.5
    s = json.loads(open(tmp_path / "sim.json").read())
    assert s["interrupted"] and s["stopped_by"] in ("SIGHUP", "parent exited"), s
    assert _events(str(log))[-1][0] == "RUN_METRICS"


def test_a_plain_run_says_not_interrupted(tmp_path):
    r = subprocess.run([SIM, "--scenario", SCENARIO, "--duration", "0.5", "--json"],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    s = json.loads(r.stdout)
    assert s["interrupted"] is False and "stopped_by" not in s


def _netns_ok():
    return subprocess.run(["unshare", "-n", "true"], capture_output=True).returncode == 0


MULTI = os.path.join(HERE, "multiprocess_test.sh")


def _has_socket(pid):
    try:
        return any(os.readlink(f"/proc/{pid}/fd/{fd}").startswith("socket:")
                   for fd in os.listdir(f"/proc/{pid}/fd"))
    except OSError:
        return False


def _wait_for_three_demos():
    # Running and past their start (LCM's socket is opened after the parent-death signal is set).
    pt.wait_for(lambda: len([pid for pid, c in pt.live_tree().items()
                             if c.startswith(DEMO) and _has_socket(pid)]) == 3, 30,
                "the clock and two nodes")


@pytest.mark.skipif(not _netns_ok(), reason="no network namespaces (unshare -n) here")
def test_multiprocess_run_stops_all_three_processes_and_cleans_up(tmp_path):
    tmp = tmp_path / "tmp"
    tmp.mkdir()
    p = pt.start([MULTI, DEMO, "600000"], env=dict(os.environ, TMPDIR=str(tmp)),
                 tmp=str(tmp_path))
    _wait_for_three_demos()
    pt.stop_and_check(p, signal.SIGTERM)
    assert os.listdir(tmp) == []


@pytest.mark.skipif(not _netns_ok(), reason="no network namespaces (unshare -n) here")
def test_multiprocess_nodes_end_when_the_script_is_killed(tmp_path):
    tmp = tmp_path / "tmp"
    tmp.mkdir()
    p = pt.start([MULTI, DEMO, "600000"], env=dict(os.environ, TMPDIR=str(tmp)),
                 tmp=str(tmp_path))
    _wait_for_three_demos()
    p.kill()
    p.wait()
    pt.wait_for(lambda: not pt.live_tree(), 2.0, "the SIL programs to end with their parent")
