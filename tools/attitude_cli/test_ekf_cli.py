"""`tools/bluefoot ekf` on generated recordings (accuracy against the generating truth) and on
malformed files (errors naming line and column, no partial OUT)."""
import json
import os
import subprocess
import sys

import numpy as np
import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(REPO, "tools"))
from bluefoot_cli import imu_recording as R  # noqa: E402

BLUEFOOT = os.path.join(REPO, "tools", "bluefoot")


def ekf(tmp_path, csv, *extra, out_name="out.csv"):
    out = tmp_path / out_name
    r = subprocess.run([sys.executable, BLUEFOOT, "ekf", "--csv", str(csv), "--out", str(out),
                        *extra], capture_output=True, text=True, cwd=REPO)
    return r, out


@pytest.fixture(scope="module")
def recording():
    return R.generate(duration_s=60.0, rate_hz=286.0, seed=4, second_accel=True)


def errors(rec, out):
    t, rpy = R.read_estimate(out)
    assert len(t) == len(rec["t"])
    q = R.quats_from_rpy(rpy)
    return R.inclination_error(q, rec["q"]), R.heading_error(q, rec["q"])


def rms_deg(x):
    return float(np.degrees(np.sqrt(np.mean(np.square(x)))))


def test_hand_held_recording_with_magnetometer(tmp_path, recording):
    csv = tmp_path / "in.csv"
    R.write_csv(recording, csv, accel2=False)
    r, out = ekf(tmp_path, csv)
    assert r.returncode == 0, r.stderr
    inc, head = errors(recording, out)
    # Consumer 9-axis part, hard/soft iron in microtesla, fast rotations, translations and a
    # magnetic disturbance (imu_recording.py); measured 1.5 deg and 3.6 deg, worst tilt 5.8 deg.
    assert rms_deg(inc) < 3.0
    assert rms_deg(head) < 8.0
    assert float(np.degrees(np.max(inc))) < 8.0


def test_without_magnetometer_yaw_is_relative_to_the_start(tmp_path, recording):
    csv = tmp_path / "in.csv"
    R.write_csv(recording, csv, mag=False, accel2=False)
    r, out = ekf(tmp_path, csv)
    assert r.returncode == 0, r.stderr
    inc, head = errors(recording, out)
    assert rms_deg(inc) < 3.0
    _, rpy = R.read_estimate(out)
    assert abs(rpy[0, 2]) < 1e-6  # yaw starts at zero
    rel = np.angle(np.exp(1j * (head - head[0])))
    # The first 20 s (rest and slow rotations): the heading drifts only with the gyro errors
    # (the generator's 1 % scale and cross-axis errors over about 5 rad turned: measured 4.9).
    first = recording["t"] - recording["t"][0] < 20.0
    assert rms_deg(rel[first]) < 6.0
    # --no-mag on a file with magnetometer columns gives the same result.
    csv2 = tmp_path / "in_mag.csv"
    R.write_csv(recording, csv2, accel2=False)
    r2, out2 = ekf(tmp_path, csv2, "--no-mag", out_name="out2.csv")
    assert r2.returncode == 0
    assert np.allclose(R.read_estimate(out)[1], R.read_estimate(out2)[1], atol=1e-6)


def test_column_order_extra_columns_and_rate(tmp_path):
    rec = R.generate(duration_s=8.0, rate_hz=200.0, seed=2, jitter=False, t0=0.0)
    a, b = tmp_path / "a.csv", tmp_path / "b.csv"
    R.write_csv(rec, a)
    R.write_csv(rec, b, columns=["mz", "ax", "gz", "t", "my", "gy", "ay", "mx", "az", "gx"])
    ra, oa = ekf(tmp_path, a, out_name="oa.csv")
    rb, ob = ekf(tmp_path, b, out_name="ob.csv")
    assert ra.returncode == 0 and rb.returncode == 0
    assert open(oa).read() == open(ob).read()
    assert open(oa).readline().strip() == "t,roll,pitch,yaw"
    # --rate: the rate from the option instead of t (the same here: no jitter).
    rr, orr = ekf(tmp_path, a, "--rate", "200", out_name="or.csv")
    assert rr.returncode == 0
    assert np.allclose(R.read_estimate(orr)[1], R.read_estimate(oa)[1], atol=2e-4)


def test_second_accelerometer_columns(tmp_path, recording):
    # The two accelerometers at the robot model's mounting points (4 cm off the gyro): with
    # their columns the lever-arm terms are removed; the first one's alone would carry them.
    csv = tmp_path / "in.csv"
    R.write_csv(recording, csv)
    assert "a2x" in open(csv).readline()
    r, out = ekf(tmp_path, csv)
    assert r.returncode == 0, r.stderr
    inc, _ = errors(recording, out)
    assert rms_deg(inc) < 3.0


def test_repeated_stamps_and_gaps_in_a_recording(tmp_path, recording):
    # A logger's faults: every 50th row written twice (the same stamp), 0.5 s of rows lost while
    # moving, and 3 s lost (longer than reinit_gap_s: a re-start). One OUT row per IN row, the
    # events counted, and the inclination still good after the gaps.
    keep = np.ones(len(recording["t"]), dtype=bool)
    t = recording["t"] - recording["t"][0]
    keep[(t > 20.0) & (t < 20.5)] = False
    keep[(t > 40.0) & (t < 43.0)] = False
    idx = np.flatnonzero(keep)
    idx = np.sort(np.concatenate([idx, idx[::50]]))
    rec = {k: v[idx] for k, v in recording.items()}
    csv = tmp_path / "in.csv"
    R.write_csv(rec, csv, accel2=False)
    r, out = ekf(tmp_path, csv, "--stats")
    assert r.returncode == 0, r.stderr
    stats = json.loads([ln for ln in r.stdout.splitlines() if ln.startswith('{"rows"')][-1])
    assert stats["repeated_time"] >= len(idx[::50]) // 2
    assert stats["gaps"] >= 2 and stats["reinits"] == 1
    inc, _ = errors(rec, out)
    assert np.all(np.isfinite(inc))
    tt = rec["t"] - rec["t"][0]
    # The first gap falls in the 4 rad/s segment: what the body did in it is unknown (measured
    # up to 30 deg off at its end); within 0.5 s the tilt is found again. Measured: 1.93 deg RMS
    # overall (1.51 without the faults), worst 5.1 deg outside the 0.5 s after each gap, 2.0 deg
    # RMS after the re-start.
    settled = ~(((tt > 20.5) & (tt < 21.0)) | ((tt > 43.0) & (tt < 43.5)))
    assert rms_deg(inc) < 3.0
    assert float(np.degrees(np.max(inc[settled]))) < 8.0
    assert rms_deg(inc[tt > 45.0]) < 3.0


def test_nan_rows_are_counted_not_fatal(tmp_path):
    rec = R.generate(duration_s=5.0, rate_hz=200.0, seed=6, disturbance=False)
    rec["gyro"][100:110, 1] = np.nan
    rec["accel"][200:205, 2] = np.inf
    csv = tmp_path / "in.csv"
    R.write_csv(rec, csv)
    r, out = ekf(tmp_path, csv, "--stats")
    assert r.returncode == 0, r.stderr
    assert '"rejected_nonfinite": 10' in r.stdout
    assert '"accel_nonfinite": 5' in r.stdout
    t, rpy = R.read_estimate(out)
    assert len(t) == len(rec["t"]) and np.all(np.isfinite(rpy))


GOOD = "t,gx,gy,gz,ax,ay,az\n0,0,0,0,0,0,9.81\n0.01,0,0,0,0,0,9.81\n"


@pytest.mark.parametrize("text,where,what", [
    ("t,gx,gy,gz,ax,ay\n0,0,0,0,0,0\n", ":1:", "missing column 'az'"),
    ("t,gx,gy,gz,ax,ay,az\n0,0,0,0,0,0,9.81\n0.01,0,abc,0,0,0,9.81\n", ":3:3 (column 'gy')",
     "not a number"),
    ("gx,t,gy,gz,ax,ay,az\n0,0.02,0,0,0,0,9.81\n0,0.01,0,0,0,0,9.81\n", ":3:2 (column 't')",
     "backwards"),
    ("t,gx,gy,gz,ax,ay,az\n0,0,0,0,0,0,9.81\n0.01,0,0,0,0\n", ":3:", "expected 7 fields"),
    ("t,gx,gy,gz,ax,ay,az,mx,my\n0,0,0,0,0,0,9.81,1,2\n", ":1:", "missing column 'mz'"),
    ("", ":1:", "empty file"),
    ("t,gx,gy,gz,ax,ay,az\n", ":2:", "no data rows"),
    ("t,gx,gy,gz,ax,ay,az\n0,0,0,0,0,0,9.81\n,0,0,0,0,0,9.81\n", ":3:1 (column 't')",
     "not a number"),
])
def test_malformed_files_name_line_and_column_and_write_nothing(tmp_path, text, where, what):
    csv = tmp_path / "bad.csv"
    csv.write_text(text)
    r, out = ekf(tmp_path, csv)
    assert r.returncode != 0
    assert where in r.stderr and what in r.stderr, r.stderr
    assert not out.exists()
    assert not os.path.exists(str(out) + ".partial")


def test_good_file_and_bad_rate(tmp_path):
    csv = tmp_path / "good.csv"
    csv.write_text(GOOD)
    r, out = ekf(tmp_path, csv)
    assert r.returncode == 0 and out.exists()
    r, out = ekf(tmp_path, csv, "--rate", "-5", out_name="x.csv")
    assert r.returncode != 0 and not out.exists()
