"""Issue 13 at the command line: every class of bad input gets a clear error and the documented
exit code (docs/running.md), never an abort, a hang, a false success or a lost log. The same
classes are fuzzed in-process by ScenarioFuzz (sim/scenario/scenario_fuzz_test.cpp)."""
import json
import os
import re
import subprocess

import pytest

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BLUEFOOT = os.path.join(REPO, "tools", "bluefoot")
EXE = os.path.join(REPO, "build", "host", "sim", "bluefoot_sim")
FLAT = os.path.join(REPO, "sim", "scenarios", "stand_flat.yaml")
USAGE, SCENARIO, LOG = 2, 3, 4


def _run(*args, timeout=60):
    return subprocess.run([EXE, *args], capture_output=True, text=True, errors="replace",
                          timeout=timeout)


def _scenario(tmp_path, text, name="s.yaml"):
    p = tmp_path / name
    p.write_bytes(text.encode() if isinstance(text, str) else text)
    return str(p)


def _expected(stderr):
    """The 'expected ...' part of an error, without the file's line number."""
    m = re.search(r"expected .*?(?= \(line \d+\)|$)", stderr.strip().splitlines()[-1])
    assert m, stderr
    return m.group(0)


@pytest.mark.parametrize("text,words", [
    ("? [a, b]\n: 1\n", "keys that are plain text"),
    ("terrain: {? [1]}\n", "keys that are plain text"),
    (b'name: "\xff\xfe"\n', "not valid UTF-8"),
    ("duration_s: 1\nduration_s: 2\n", "each key once"),
    ("name: a\n---\nname: b\n", "one YAML document"),
    ("seed: 010\n", "a decimal integer"),
    ("obstacles: [~]\n", "an empty entry is not all defaults"),
    ("obstacles: [{size_m: [-0.3, 0.3, 0.3]}]\n", "'obstacles[0].size_m'"),
    ("obstacles: [{size_m: [1e6, 1, 1]}]\n", "'obstacles[0].size_m'"),
    ("start_xyz_m: [1e300, 0, 0]\n", "'start_xyz_m'"),
    ("disturbances: [{time_s: 0.5, duration_s: 0.1, force_N: [1000, 0, 0]}]\n", "force_N"),
    ("disturbances: [{impulse_Ns: [100, 0, 0]}]\n", "impulse_Ns"),
    ("obstacles: [{size_m: [0.3, 0.3, 0.3], position_m: [0, 0, 0.1]}]\n",
     "an obstacle clear of the robot"),
    ("terrain: {type: stairs, distance_m: 0, stairs_rise_m: 0.2, stairs_run_m: 0.02}\n",
     "terrain clear of the robot"),
])
def test_a_bad_scenario_is_refused_before_the_run_naming_file_and_key(tmp_path, text, words):
    path = _scenario(tmp_path, text)
    r = _run("--scenario", path, "--json")
    assert r.returncode == SCENARIO, (r.returncode, r.stderr)
    assert path in r.stderr and words in r.stderr, r.stderr
    assert r.stdout == "" and "terminate called" not in r.stderr, r.stderr


def test_devices_fifos_and_huge_files_are_refused_without_hanging(tmp_path):
    fifo = tmp_path / "fifo.yaml"
    os.mkfifo(fifo)
    for path in ("/dev/zero", str(fifo), str(tmp_path)):
        r = _run("--scenario", path, timeout=20)
        assert r.returncode == SCENARIO and "not a regular file" in r.stderr, (path, r.stderr)
    big = _scenario(tmp_path, "name: big\n" + "#" * (2 << 20), "big.yaml")
    r = _run("--scenario", big, timeout=20)
    assert r.returncode == SCENARIO and "larger than" in r.stderr, r.stderr


@pytest.mark.parametrize("flag,value,file_text", [
    ("--duration", "1e13", "duration_s: 1e13\n"),
    ("--duration", "1e-9", "duration_s: 1e-9\n"),
    ("--duration", "1e9", "duration_s: 1e9\n"),
    ("--duration", "-1", "duration_s: -1\n"),
    ("--friction", "-0.1", "physics: {friction: -0.1}\n"),
    ("--friction", "1e6", "physics: {friction: 1e6}\n"),
    ("--speed", "2", "commands: [{speed_mps: 2}]\n"),
    ("--turn", "-1e3", "commands: [{turn_radps: -1e3}]\n"),
    ("--iterations", "0", "physics: {iterations: 0}\n"),
    ("--iterations", "2.5", "physics: {iterations: 2.5}\n"),
    ("--seed", "010", "seed: 010\n"),
    ("--seed", str(2**63), f"seed: {2**63}\n"),
])
def test_each_override_refuses_what_its_scenario_key_refuses_with_the_same_words(
        tmp_path, flag, value, file_text):
    r_cli = _run("--scenario", FLAT, flag, value)
    assert r_cli.returncode == USAGE and f"bluefoot_sim: {flag}: key" in r_cli.stderr, r_cli.stderr
    r_file = _run("--scenario", _scenario(tmp_path, file_text))
    assert r_file.returncode == SCENARIO, r_file.stderr
    assert _expected(r_cli.stderr) == _expected(r_file.stderr), (r_cli.stderr, r_file.stderr)


def test_a_log_that_cannot_be_opened_fails_before_the_run():
    r = _run("--scenario", FLAT, "--log", "/nonexistent/x.lcmlog", "--json")
    assert r.returncode == LOG and "/nonexistent/x.lcmlog: cannot open the log" in r.stderr
    assert r.stdout == ""


def test_a_failed_log_write_ends_the_run_naming_the_path():
    r = _run("--scenario", FLAT, "--duration", "2", "--log", "/dev/full", "--json")
    assert r.returncode == LOG and "/dev/full: writing the log failed" in r.stderr, r.stderr
    assert r.stdout == ""  # no summary of a run whose log is lost


def test_a_refused_run_writes_no_summary(tmp_path):
    out = tmp_path / "out"
    bad = _scenario(tmp_path, "obstacles: [{size_m: [0.3, 0.3, 0.3], position_m: [0, 0, 0.1]}]\n")
    r = subprocess.run([BLUEFOOT, "sim", "--scenario", bad, "--out", str(out), "--no-plots"],
                       capture_output=True, text=True)
    assert r.returncode == SCENARIO and "Traceback" not in r.stderr, r.stderr
    assert not (out / "summary.json").exists()


def test_an_unreachable_stand_up_is_in_the_json_and_the_table(tmp_path):
    # The stand controller's IK (the default controller is the motion brain).
    path = _scenario(tmp_path, "controller: {type: stand, stand_height_m: 0.3}\nduration_s: 3\n")
    r = _run("--scenario", path, "--json", "--no-sensors")
    assert r.returncode == 0, r.stderr
    s = json.loads(r.stdout)
    assert s["stand_up"] == "ik_failed" and "out_of_reach" in s["ik_status_flags"], s
    ok = json.loads(_run("--scenario", FLAT, "--duration", "3", "--json", "--no-sensors").stdout)
    assert ok["stand_up"] == "ok" and ok["ik_status_flags"] == []
    t = subprocess.run([BLUEFOOT, "sim", "--scenario", path], capture_output=True, text=True)
    assert t.returncode == 0 and re.search(r"stand_up\s+ik_failed", t.stdout), t.stdout


def test_bench_sim_checks_its_duration_like_the_scenario_key():
    for bad in ("1e9", "1e-9", "nan"):
        r = subprocess.run([BLUEFOOT, "bench", "sim", "--duration", bad], capture_output=True,
                           text=True)
        assert r.returncode == 2 and "expected a number (s) in [0.001, 86400]" in r.stderr, r.stderr
    # The bench's copy of the range is the simulator's.
    with open(os.path.join(REPO, "sim", "scenario", "scenario.h")) as f:
        h = f.read()
    assert "kMinDuration_s = 0.001;" in h and "kMaxDuration_s = 86400.0;" in h
