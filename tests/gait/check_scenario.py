#!/usr/bin/env python3
"""Runs one gait scenario through bluefoot_sim and asserts its metrics (docs/gait.md, "Scenario
metrics"). One ctest entry per scenario (tests/gait/CMakeLists.txt), so they run in parallel.

  check_scenario.py SIM SCENARIO [--duration S] [--speed V] [--speed-tol F] [--lateral-ratio F]
                    [--trot-tol D] [--yaw-rate W] [--yaw-tol F] [--max-roll R] [--twice]
Exit 0 when every given bound holds; otherwise prints each failed bound and exits 1.
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

TROT = [0.0, 0.5, 0.0, 0.5]


def circ(a, b):
    d = abs(a - b) % 1.0
    return min(d, 1.0 - d)


WALL_CLOCK = ("wall_time_s", "real_time_factor", "us_per_step", "physics_us_per_step",
              "sensors_us_per_step", "harness_log_us_per_step")


def strip_wall_clock(summary):
    """The summary without the figures measured on the wall clock (never simulation data)."""
    s = {k: v for k, v in summary.items() if k not in WALL_CLOCK}
    if "firmware" in s:
        s["firmware"] = {k: v for k, v in s["firmware"].items()
                         if k not in ("app_us_per_step", "app_wall_s")}
    return s


def run(sim, scenario, duration, log, speed=None):
    cmd = [sim, "--scenario", scenario, "--json", "--log", log]
    if speed is not None:
        cmd += ["--speed", str(speed)]
    if duration:
        cmd += ["--duration", str(duration)]
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    return json.loads(out)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("sim")
    ap.add_argument("scenario")
    ap.add_argument("--duration", type=float)
    ap.add_argument("--override-speed", type=float, help="run the scenario at this speed")
    ap.add_argument("--speed", type=float, help="commanded forward speed, m/s")
    ap.add_argument("--speed-tol", type=float, default=0.15)
    ap.add_argument("--lateral-ratio", type=float, help="|lateral| / forward travel at most")
    ap.add_argument("--trot-tol", type=float, help="phase_offsets within this of the trot's")
    ap.add_argument("--gait", help="detected gait must be this")
    ap.add_argument("--yaw-rate", type=float, help="commanded yaw rate, rad/s")
    ap.add_argument("--yaw-tol", type=float, default=0.15)
    ap.add_argument("--max-roll", type=float, help="RMS roll and pitch at most, rad")
    ap.add_argument("--min-travel", type=float, help="forward travel over the window at least, m")
    ap.add_argument("--twice", action="store_true", help="two runs give byte-identical logs")
    a = ap.parse_args()

    failures = []
    with tempfile.TemporaryDirectory() as tmp:
        j = run(a.sim, a.scenario, a.duration, os.path.join(tmp, "a.lcmlog"), a.override_speed)
        if a.twice:
            k = run(a.sim, a.scenario, a.duration, os.path.join(tmp, "b.lcmlog"), a.override_speed)
            with open(os.path.join(tmp, "a.lcmlog"), "rb") as fa, open(
                    os.path.join(tmp, "b.lcmlog"), "rb") as fb:
                if fa.read() != fb.read():
                    failures.append("the two runs' logs differ")
            if strip_wall_clock(j) != strip_wall_clock(k):
                failures.append("the two runs' summaries differ (beyond wall-clock timings)")
    fw = j.get("firmware", {})
    summary = {key: j.get(key) for key in (
        "falls", "forward_speed_mps", "lateral_speed_mps", "phase_offsets", "gait",
        "duty_factor", "stride_frequency_hz", "mean_yaw_rate_radps", "rms_roll_rad",
        "rms_pitch_rad", "energy_J", "cost_of_transport")}
    summary["state"] = fw.get("state")
    summary["fault"] = fw.get("fault")
    print(json.dumps(summary))
    if j["falls"] != 0:
        failures.append(f"falls = {j['falls']}")
    if fw.get("fault") != "none":
        failures.append(f"motion brain fault: {fw.get('fault')}")
    if fw.get("state") != "walk":
        failures.append(f"motion brain ends in state {fw.get('state')}, not walk")
    v = j["forward_speed_mps"]
    if a.speed is not None and abs(v - a.speed) > a.speed_tol * abs(a.speed):
        failures.append(f"forward speed {v:.4f} m/s not within {a.speed_tol:.0%} of {a.speed}")
    if a.lateral_ratio is not None:
        lat = abs(j["lateral_speed_mps"])
        if lat > a.lateral_ratio * abs(v):
            failures.append(f"lateral drift {lat:.4f} m/s over {a.lateral_ratio:.0%} of {v:.4f}")
    if a.trot_tol is not None:
        off = j["phase_offsets"]
        if off is None:
            failures.append("no phase offsets (too few strides)")
        else:
            bad = [i for i in range(4) if circ(off[i], TROT[i]) > a.trot_tol]
            if bad:
                failures.append(f"phase_offsets {off} not within {a.trot_tol} of the trot's")
    if a.gait is not None and j["gait"] != a.gait:
        failures.append(f"gait detected {j['gait']}, expected {a.gait}")
    if a.yaw_rate is not None:
        w = j["mean_yaw_rate_radps"]
        if abs(w - a.yaw_rate) > a.yaw_tol * abs(a.yaw_rate):
            failures.append(f"yaw rate {w:.4f} rad/s not within {a.yaw_tol:.0%} of {a.yaw_rate}")
    if a.max_roll is not None:
        for key in ("rms_roll_rad", "rms_pitch_rad"):
            if j[key] is None or j[key] > a.max_roll:
                failures.append(f"{key} {j[key]} above {a.max_roll}")
    if a.min_travel is not None:
        travel = v * j["gait_window_s"]
        if travel < a.min_travel:
            failures.append(f"forward travel {travel:.3f} m under {a.min_travel} m")
    for f in failures:
        print("FAILED:", f, file=sys.stderr)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
