"""`tools/bluefoot bench attitude`: the attitude EKF against published filters (docs/attitude.md).

Recordings: (1) SIL runs of the simulator (its IMU model sim/sensors/imu_sensor: bias, noise,
quantisation, two accelerometers, magnetometer) with SIM_TRUTH, read from the LCM log; (2)
synthetic hand-held recordings of a consumer 9-axis part (imu_recording.py: fast rotations,
translations, pauses, a magnetic disturbance; calibrated magnetometer so every filter gets the
same input). Filters: the EKF (bluefoot_attitude_tool, float32, the firmware code), Madgwick,
Mahony and a complementary filter (PyPI `ahrs`, their default gains), VQF (PyPI `vqf`, offline
and real-time versions with default parameters).

Errors: inclination = angle between estimated and true up direction in the sensor frame; heading
= twist about the vertical of q_est q_true^-1 after removing each filter's constant heading
offset (its earth frame's north may differ), as in the BROAD benchmark (Laidig et al. 2021).
Filters whose earth z points down are flipped first. Cost: the EKF's RM48 instruction count
under QEMU (attitude.elf) and, for all, host microseconds per sample in this process (the ahrs
filters are pure Python: their host cost says little about a C port).
"""
import os
import subprocess
import sys
import tempfile
import time

from .. import paths

NAME = "attitude"
HELP = "EKF vs Madgwick, Mahony, VQF and a complementary filter: RMS inclination/heading error"


def add_arguments(parser):
    parser.add_argument("--quick", action="store_true", help="shorter recordings (tests)")
    parser.add_argument("--no-sil", action="store_true", help="skip the simulator recordings")


def _sil_recording(scenario, duration, tmp):
    from ..simtools import runner

    err = runner.ensure_built()
    if err:
        raise RuntimeError(err)
    log = os.path.join(tmp, scenario + ".lcmlog")
    rc, _summary, text = runner.run_sim(runner.resolve_scenario(scenario), log,
                                        ["--duration", str(duration)])
    if rc != 0:
        raise RuntimeError(text)
    sys.path.insert(0, runner.lcmtypes_python_path())
    import lcm
    import numpy as np
    from bluefoot import lcmt_imu, lcmt_sim_truth

    imu, truth = {}, {}
    for ev in lcm.EventLog(log, "r"):
        if ev.channel == "IMU":
            m = lcmt_imu.decode(ev.data)
            imu[m.utime] = (m.gyro_radps, m.accel1_mps2, m.accel2_mps2, m.mag_T)
        elif ev.channel == "SIM_TRUTH":
            m = lcmt_sim_truth.decode(ev.data)
            truth[m.utime] = m.q_WB
    stamps = sorted(set(imu) & set(truth))
    rec = {"t": np.array(stamps) * 1e-6,
           "gyro": np.array([imu[s][0] for s in stamps], dtype=float),
           "accel": np.array([imu[s][1] for s in stamps], dtype=float),
           "accel2": np.array([imu[s][2] for s in stamps], dtype=float),
           "mag": np.array([imu[s][3] for s in stamps], dtype=float) * 1e6,  # uT
           "q": np.array([truth[s] for s in stamps], dtype=float)}
    return rec


def _run_ekf(rec, tmp):
    from .. import attitude_tool
    from .. import imu_recording as R

    csv, out = os.path.join(tmp, "in.csv"), os.path.join(tmp, "out.csv")
    R.write_csv(rec, csv)
    t0 = time.perf_counter()
    rc, err = attitude_tool.run(csv, out)
    dt = time.perf_counter() - t0
    if rc != 0:
        raise RuntimeError(err)
    _, rpy = R.read_estimate(out)
    return R.quats_from_rpy(rpy), dt


def _run_ahrs(kind, rec, rate):
    import numpy as np
    from ahrs import filters

    acc, gyr, mag = rec["accel"], rec["gyro"], rec["mag"] * 1e-3  # ahrs wants mT-ish scale
    cls = {"madgwick": filters.Madgwick, "mahony": filters.Mahony,
           "complementary": filters.Complementary}[kind]
    t0 = time.perf_counter()
    f = cls(gyr=gyr, acc=acc, mag=mag, frequency=rate)
    dt = time.perf_counter() - t0
    return np.asarray(f.Q), dt


def _run_vqf(rec, rate, offline):
    import numpy as np
    import vqf

    gyr = np.ascontiguousarray(rec["gyro"], dtype=float)
    acc = np.ascontiguousarray(rec["accel"], dtype=float)
    mag = np.ascontiguousarray(rec["mag"], dtype=float)
    t0 = time.perf_counter()
    if offline:
        out = vqf.offlineVQF(gyr, acc, mag, 1.0 / rate)
    else:
        out = vqf.VQF(1.0 / rate).updateBatch(gyr, acc, mag)
    dt = time.perf_counter() - t0
    return np.asarray(out["quat9D"]), dt


def _errors(q_est, q_true, skip):
    import numpy as np
    from .. import imu_recording as R

    # Earth z down (NED-like filters): flip about x so that it points up.
    up_true = np.stack([R.rotmat(q)[2, :] for q in q_true[skip:skip + 50]])
    up_est = np.stack([R.rotmat(q)[2, :] for q in q_est[skip:skip + 50]])
    if np.mean(np.sum(up_true * up_est, axis=1)) < 0:
        q_est = np.stack([R.qmul(np.array([0.0, 1.0, 0.0, 0.0]), q) for q in q_est])
    inc = R.inclination_error(q_est[skip:], q_true[skip:])
    head = R.heading_error(q_est[skip:], q_true[skip:])
    offset = np.angle(np.mean(np.exp(1j * head)))
    head = np.angle(np.exp(1j * (head - offset)))
    return np.degrees(np.sqrt(np.mean(inc ** 2))), np.degrees(np.sqrt(np.mean(head ** 2)))


def run(args):
    import numpy as np
    from .. import imu_recording as R

    try:
        import ahrs  # noqa: F401
        import vqf  # noqa: F401
    except ImportError as e:
        sys.stderr.write(f"bench attitude: {e} (tools/bluefoot setup installs ahrs and vqf)\n")
        return 1
    recordings = []
    with tempfile.TemporaryDirectory() as tmp:
        dur = 20.0 if args.quick else 60.0
        for seed in ((1,) if args.quick else (1, 2, 3)):
            rec = R.generate(duration_s=dur, rate_hz=286.0, seed=seed, mag_errors=False)
            recordings.append((f"hand-held seed {seed}", rec, 286.0))
        if not args.no_sil:
            for sc in ("stand_flat", "stand_push", "trot_flat"):
                try:
                    rec = _sil_recording(sc, 20.0 if args.quick else 60.0, tmp)
                except RuntimeError as e:
                    sys.stderr.write(f"bench attitude: SIL {sc}: {e}\n")
                    return 1
                recordings.append((f"SIL {sc}", rec, 100.0))
        names = ["EKF (this)", "VQF offline", "VQF", "Madgwick", "Mahony", "complementary"]
        table = {n: [] for n in names}
        cost = {n: [] for n in names}
        for label, rec, rate in recordings:
            skip = int(2.0 * rate)
            runs = {"EKF (this)": lambda: _run_ekf(rec, tmp),
                    "VQF offline": lambda: _run_vqf(rec, rate, True),
                    "VQF": lambda: _run_vqf(rec, rate, False),
                    "Madgwick": lambda: _run_ahrs("madgwick", rec, rate),
                    "Mahony": lambda: _run_ahrs("mahony", rec, rate),
                    "complementary": lambda: _run_ahrs("complementary", rec, rate)}
            for n in names:
                q, dt = runs[n]()
                table[n].append(_errors(q, rec["q"], skip))
                cost[n].append(dt / len(rec["t"]) * 1e6)
    head = f"{'filter':14s}" + "".join(f" | {lbl[:22]:>22s}" for lbl, _r, _h in recordings)
    print("\nRMS inclination / heading error [deg] (after 2 s; heading offset removed)")
    print(head + " | host us/sample")
    for n in names:
        row = f"{n:14s}" + "".join(f" | {i:9.2f} / {h:9.2f}" for i, h in table[n])
        print(row + f" | {np.mean(cost[n]):8.1f}")
    print("  EKF host cost includes the CSV round trip of bluefoot_attitude_tool; its RM48 cost "
          "under QEMU: tools/bluefoot bench firmware / docs/attitude.md.")
    return 0
