"""`tools/bluefoot sim` end to end: summary keys, --out (log, plots), determinism, bad input."""
import json
import os
import subprocess

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BLUEFOOT = os.path.join(REPO, "tools", "bluefoot")
KEYS = ["sim_time_s", "wall_time_s", "real_time_factor", "distance_m", "mean_speed_mps",
        "lateral_drift_m", "rms_roll_rad", "rms_pitch_rad", "peak_roll_rad", "peak_pitch_rad",
        "falls", "min_trunk_height_m", "seed", "log_sha256"]


def _sim(*args):
    return subprocess.run([BLUEFOOT, "sim", *args], capture_output=True, text=True, cwd=REPO)


def test_json_summary_has_the_issue_keys_and_stands():
    r = _sim("--scenario", "stand_flat", "--duration", "3", "--json")
    assert r.returncode == 0, r.stderr
    s = json.loads(r.stdout)
    for k in KEYS:
        assert k in s, k
    assert s["sim_time_s"] == 3.0
    assert s["falls"] == 0
    assert s["min_trunk_height_m"] > 0.13
    assert s["seed"] == 1
    assert len(s["log_sha256"]) == 64


def test_same_seed_same_log_hash_other_seed_other_hash():
    a = json.loads(_sim("--duration", "2", "--json").stdout)
    b = json.loads(_sim("--duration", "2", "--json").stdout)
    c = json.loads(_sim("--duration", "2", "--json", "--seed", "5").stdout)
    assert a["log_sha256"] == b["log_sha256"]
    assert a["log_sha256"] != c["log_sha256"]
    assert c["seed"] == 5


def test_out_writes_log_summary_and_plots(tmp_path):
    out = tmp_path / "run"
    r = _sim("--duration", "2", "--out", str(out), "--friction", "0.5")
    assert r.returncode == 0, r.stderr
    assert "sim_time_s" in r.stdout and "log_sha256" in r.stdout  # the table
    for f in ("run.lcmlog", "summary.json", "trunk.png", "joints.png", "contacts.png"):
        assert (out / f).stat().st_size > 500, f
    with open(out / "run.lcmlog", "rb") as f:
        assert f.read(4) == bytes([0xED, 0xA1, 0xDA, 0x01])  # LCM log event sync word
    s = json.load(open(out / "summary.json"))
    assert s["friction"] == 0.5


def test_bad_scenario_names_file_key_and_expectation(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: bad\nterrain:\n  type: slope\n  slope_deg: very\n")
    r = _sim("--scenario", str(bad))
    assert r.returncode != 0
    assert str(bad) in r.stderr and "'terrain.slope_deg'" in r.stderr, r.stderr
    assert "expected a number" in r.stderr, r.stderr


def test_unknown_scenario_name_lists_the_known_ones():
    r = _sim("--scenario", "no_such_scenario")
    assert r.returncode == 2
    assert "stand_flat" in r.stderr and "stand_slope10" in r.stderr


def test_bad_numbers_are_refused():
    assert _sim("--duration", "-1").returncode == 2
    assert _sim("--friction", "-0.1").returncode == 2


def test_empty_and_binary_scenarios_are_clear_errors(tmp_path):
    empty = tmp_path / "empty.yaml"
    empty.write_text("")
    r = _sim("--scenario", str(empty))
    assert r.returncode != 0 and str(empty) in r.stderr and "empty document" in r.stderr, r.stderr
    junk = tmp_path / "junk.yaml"
    junk.write_bytes(bytes(range(256)) * 2)
    r = _sim("--scenario", str(junk))
    assert r.returncode != 0 and str(junk) in r.stderr, r.stderr
    assert "Traceback" not in r.stderr, r.stderr


def test_seed_is_taken_exactly_and_range_checked():
    r = _sim("--duration", "0.05", "--json", "--seed", "9007199254740993")  # 2^53 + 1
    assert r.returncode == 0, r.stderr
    assert json.loads(r.stdout)["seed"] == 9007199254740993
    assert _sim("--duration", "0.05", "--seed", str(2**63)).returncode == 2


def test_a_run_that_ends_before_standing_reports_no_attitude_figures():
    s = json.loads(_sim("--scenario", "stand_flat", "--duration", "0.5", "--json").stdout)
    assert s["standing_samples"] == 0
    for k in ("rms_roll_rad", "rms_pitch_rad", "peak_roll_rad", "peak_pitch_rad",
              "min_trunk_height_m"):
        assert s[k] is None, k


def test_an_out_path_that_cannot_be_a_directory_is_a_message(tmp_path):
    f = tmp_path / "a_file"
    f.write_text("x")
    r = _sim("--duration", "0.05", "--out", str(f / "sub"))
    assert r.returncode != 0 and "Traceback" not in r.stderr and str(f) in r.stderr, r.stderr


def test_the_simulator_itself_refuses_negative_duration_and_friction():
    # bluefoot_sim once read -1 as "not given" and ran the scenario's defaults.
    exe = os.path.join(REPO, "build", "host", "sim", "bluefoot_sim")
    scn = os.path.join(REPO, "sim", "scenarios", "stand_flat.yaml")
    for flag in ("--duration", "--friction"):
        r = subprocess.run([exe, "--scenario", scn, flag, "-1", "--json"], capture_output=True,
                           text=True)
        assert r.returncode == 2 and flag in r.stderr, (flag, r.stderr)
    r = subprocess.run([BLUEFOOT, "bench", "sim", "--duration", "-1"], capture_output=True,
                       text=True)
    assert r.returncode == 2 and "--duration" in r.stderr, r.stderr


def test_the_hal_demo_refuses_impossible_fault_rates_and_times():
    exe = os.path.join(REPO, "build", "host", "sim", "bluefoot_sil_demo")
    for args in (["--ber", "2"], ["--ber", "nan"], ["--drop", "-0.1"], ["--duration-ms", "-5"],
                 ["--latency-us", "inf"], ["--seed", "1.5"]):
        r = subprocess.run([exe, "--mode", "inproc", *args], capture_output=True, text=True)
        assert r.returncode == 2 and "must be" in r.stderr, (args, r.stderr)
    r = subprocess.run([exe, "--mode", "inproc", "--duration-ms", "200", "--ber", "1e-3"],
                       capture_output=True, text=True)
    assert r.returncode == 0 and json.loads(r.stdout)["links"], r.stderr


GAIT_KEYS = ["gait", "phase_offsets", "duty_factor", "stride_frequency_hz", "mean_yaw_rate_radps",
             "energy_J", "cost_of_transport"]


def test_the_default_run_trots_with_its_gait_keys_and_plots(tmp_path):
    # The default scenario: the motion brain sits, stands up and trots at 100 mm/s.
    out = tmp_path / "run"
    r = _sim("--duration", "10", "--out", str(out), "--json")
    assert r.returncode == 0, r.stderr
    s = json.loads(r.stdout)
    for k in KEYS + GAIT_KEYS:
        assert k in s, k
    assert s["scenario"] == "trot_flat" and s["controller"] == "firmware"
    assert s["falls"] == 0
    assert s["gait"] == "trot", s["gait"]
    assert len(s["phase_offsets"]) == 4 and s["phase_offsets"][0] == 0.0
    assert all(0.0 <= x < 1.0 for x in s["phase_offsets"])
    assert 0.3 < s["duty_factor"] < 0.7
    assert 1.0 < s["stride_frequency_hz"] < 3.0
    assert s["forward_speed_mps"] > 0.05
    assert s["energy_J"] > 0 and s["cost_of_transport"] > 0
    for f in ("cpg.png", "phase_portraits.png", "gait_diagram.png", "attitude.png"):
        assert (out / f).stat().st_size > 500, f


def test_gait_speed_and_turn_act():
    a = json.loads(_sim("--duration", "10", "--json", "--speed", "0.15").stdout)
    b = json.loads(_sim("--duration", "10", "--json", "--speed", "0.0", "--turn", "0.3",
                        "--gait", "trot").stdout)
    assert a["command"]["speed_mps"] == 0.15 and a["forward_speed_mps"] > 0.1
    assert abs(b["forward_speed_mps"]) < 0.01 and b["mean_yaw_rate_radps"] > 0.2
