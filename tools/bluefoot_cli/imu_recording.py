"""Synthetic IMU recordings with motion-capture-like truth, for the attitude tests and the filter
comparison (docs/attitude.md): a consumer 9-axis MEMS part (MPU-9250 / ICM-20948 class) moved
by hand: rest, slow and fast rotations about every axis, translations, pauses, and a magnetic
disturbance near "furniture". The sensor errors follow the datasheets' orders of magnitude:
noise densities, turn-on bias, bias random walk, scale and cross-axis errors, quantisation, and a
magnetometer in microtesla with hard- and soft-iron errors. Seeded: the same arguments give the
same recording.

Frames: earth W with z up and x towards magnetic north (y west); truth q_WB (w, x, y, z) of the
sensor frame B. Angles: ZYX (roll, pitch, yaw), R = Rz Ry Rx.
"""
import numpy as np

G = 9.81


def qmul(a, b):
    w1, x1, y1, z1 = a
    w2, x2, y2, z2 = b
    return np.array([w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2, w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
                     w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2, w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2])


def qexp(v):
    a = np.linalg.norm(v)
    if a < 1e-12:
        return np.array([1.0, 0.5 * v[0], 0.5 * v[1], 0.5 * v[2]])
    s = np.sin(a / 2) / a
    return np.array([np.cos(a / 2), s * v[0], s * v[1], s * v[2]])


def rotmat(q):
    w, x, y, z = q
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


def rpy_from_quats(q):
    """(N, 4) quaternions -> (N, 3) roll, pitch, yaw (ZYX)."""
    w, x, y, z = q[:, 0], q[:, 1], q[:, 2], q[:, 3]
    roll = np.arctan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y))
    pitch = np.arcsin(np.clip(2 * (w * y - z * x), -1, 1))
    yaw = np.arctan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))
    return np.stack([roll, pitch, yaw], axis=1)


def quats_from_rpy(rpy):
    r, p, y = rpy[:, 0] / 2, rpy[:, 1] / 2, rpy[:, 2] / 2
    cr, sr, cp, sp, cy, sy = np.cos(r), np.sin(r), np.cos(p), np.sin(p), np.cos(y), np.sin(y)
    return np.stack([cr * cp * cy + sr * sp * sy, sr * cp * cy - cr * sp * sy,
                     cr * sp * cy + sr * cp * sy, cr * cp * sy - sr * sp * cy], axis=1)


def inclination_error(q_est, q_true):
    """Angle [rad] between the up directions of two attitude series (N, 4)."""
    ue = np.stack([rotmat(q)[2, :] for q in q_est])  # R^T e_z = third row of R
    ut = np.stack([rotmat(q)[2, :] for q in q_true])
    c = np.clip(np.sum(ue * ut, axis=1), -1, 1)
    return np.arccos(c)


def heading_error(q_est, q_true):
    """Twist about earth z [rad] of q_est q_true^-1 (defined at any tilt)."""
    conj = q_true * np.array([1, -1, -1, -1])
    d = np.stack([qmul(a, b) for a, b in zip(q_est, conj)])
    return np.angle(np.exp(1j * 2 * np.arctan2(d[:, 3], d[:, 0])))


def _smooth_noise(rng, t, bandwidth_hz, n_terms=6):
    """Zero-mean smooth random signal (a few sinusoids below bandwidth_hz), unit RMS."""
    out = np.zeros_like(t)
    for _ in range(n_terms):
        f = rng.uniform(0.05, 1.0) * bandwidth_hz
        out += np.sin(2 * np.pi * f * t + rng.uniform(0, 2 * np.pi))
    return out / np.sqrt(n_terms / 2)


def motion_profile(rng, t):
    """Body rate w_B (N, 3) [rad/s] and origin acceleration a_W (N, 3) [m/s^2] of a hand-held
    session: rest, slow rotations, pause, fast rotations, pause, translations, mixed, rest."""
    w = np.zeros((len(t), 3))
    a = np.zeros((len(t), 3))
    T = t[-1]
    seg = lambda lo, hi: (t >= lo * T) & (t < hi * T)  # noqa: E731
    ramp = lambda m: np.sin(np.pi * (t[m] - t[m][0]) / max(t[m][-1] - t[m][0], 1e-9)) ** 2  # noqa
    for lo, hi, rate, bw in ((0.06, 0.26, 0.8, 0.3), (0.32, 0.47, 4.0, 1.5), (0.72, 0.9, 2.0, 1.0)):
        m = seg(lo, hi)
        env = ramp(m)
        for k in range(3):
            w[m, k] = rate * env * _smooth_noise(rng, t[m], bw)
    for lo, hi, acc, bw in ((0.52, 0.68, 4.0, 1.5), (0.72, 0.9, 2.0, 1.0)):
        m = seg(lo, hi)
        env = ramp(m)
        for k in range(3):
            a[m, k] += acc * env * _smooth_noise(rng, t[m], bw) * (0.5 if k == 2 else 1.0)
    return w, a


def generate(duration_s=90.0, rate_hz=286.0, seed=1, disturbance=True, second_accel=False,
             accel2_B_m=(-0.02, 0.0, 0.04), accel1_B_m=(0.02, 0.0, 0.04), t0=1000.0,
             jitter=True, sensor_scale=1.0, mag_errors=True):
    """A recording: dict with t, gyro, accel, (accel2), mag (N, 3) and truth q (N, 4), rpy."""
    rng = np.random.default_rng(seed)
    n = int(duration_s * rate_hz)
    dt = 1.0 / rate_hz
    t = np.arange(n) * dt
    if jitter:  # time stamps from a real logger: up to 5 % jitter, never backwards
        t = t + rng.uniform(-0.05, 0.05, n) * dt
        t[0] = 0.0
    sub = 8  # truth integration sub-steps per sample
    tf = np.linspace(0.0, t[-1], (n - 1) * sub + 1)
    wf, af = motion_profile(rng, tf)
    q = np.array([1.0, 0.0, 0.0, 0.0])
    q = quats_from_rpy(np.array([[rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2),
                                  rng.uniform(-np.pi, np.pi)]]))[0]
    qf = np.empty((len(tf), 4))
    qf[0] = q
    for i in range(1, len(tf)):
        h = tf[i] - tf[i - 1]
        q = qmul(q, qexp(0.5 * (wf[i - 1] + wf[i]) * h))
        qf[i] = q / np.linalg.norm(q)
    idx = np.searchsorted(tf, t).clip(0, len(tf) - 1)
    qt = qf[idx]
    w_true = wf[idx]
    a_W = af[idx]
    alpha = np.gradient(wf, tf, axis=0)[idx]
    # Consumer-part errors (MPU-9250 / ICM-20948 datasheets, orders of magnitude).
    s = sensor_scale
    gyro_bias = rng.uniform(-1, 1, 3) * np.deg2rad(1.0) * s     # turn-on bias, up to 1 deg/s
    gyro_walk = np.cumsum(rng.normal(0, 2e-5 * s * np.sqrt(dt), (n, 3)), axis=0)
    gyro_M = np.eye(3) + rng.normal(0, 0.01 * s, (3, 3))        # 1 % scale, cross-axis
    gyro_nd = np.deg2rad(0.015) * s                             # deg/s/sqrt(Hz) -> rad
    acc_bias = rng.uniform(-1, 1, 3) * 0.06 * s                 # 60 mg/10: 0.06 m/s^2
    acc_M = np.eye(3) + rng.normal(0, 0.005 * s, (3, 3))
    acc_nd = 300e-6 * G * s                                     # 300 ug/sqrt(Hz)
    bw = min(rate_hz / 2, 100.0)
    dip = np.deg2rad(65.0)
    field = 50.0 * np.array([np.cos(dip), 0.0, -np.sin(dip)])   # uT, x = magnetic north
    hard = rng.uniform(-1, 1, 3) * 20.0                         # uT
    soft = np.diag(1.0 + rng.uniform(-0.05, 0.05, 3))
    if not mag_errors:  # a calibrated magnetometer
        hard, soft = np.zeros(3), np.eye(3)
    gyro = np.empty((n, 3))
    accel = np.empty((n, 3))
    accel2 = np.empty((n, 3))
    mag = np.empty((n, 3))
    r1 = np.array(accel1_B_m) if second_accel else np.zeros(3)
    r2 = np.array(accel2_B_m)
    for i in range(n):
        R = rotmat(qt[i])
        f_O = R.T @ (a_W[i] + np.array([0, 0, G]))
        w = w_true[i]
        lever = lambda r: np.cross(alpha[i], r) + np.cross(w, np.cross(w, r))  # noqa: E731
        gyro[i] = gyro_M @ w + gyro_bias + gyro_walk[i] + rng.normal(0, gyro_nd * np.sqrt(bw), 3)
        accel[i] = acc_M @ (f_O + lever(r1)) + acc_bias + rng.normal(0, acc_nd * np.sqrt(bw), 3)
        accel2[i] = f_O + lever(r2) + rng.normal(0, acc_nd * np.sqrt(bw), 3)
        m_W = field.copy()
        if disturbance and 0.40 * t[-1] < t[i] < 0.46 * t[-1]:
            # Passing a steel cabinet: +60 % of the field, turned sideways, fading in and out.
            u = (t[i] - 0.40 * t[-1]) / (0.06 * t[-1])
            m_W = m_W + np.sin(np.pi * u) ** 2 * np.array([10.0, 25.0, -15.0])
        mag[i] = soft @ (R.T @ m_W) + hard + rng.normal(0, 0.3, 3)
    # Quantisation: +-2000 deg/s, +-8 g, 0.15 uT over 16 bits.
    gyro = np.round(gyro / np.deg2rad(0.061)) * np.deg2rad(0.061)
    accel = np.round(accel / (0.244e-3 * G)) * 0.244e-3 * G
    accel2 = np.round(accel2 / (0.244e-3 * G)) * 0.244e-3 * G
    mag = np.round(mag / 0.15) * 0.15
    rec = {"t": t + t0, "gyro": gyro, "accel": accel, "mag": mag, "q": qt, "rpy": rpy_from_quats(qt)}
    if second_accel:
        rec["accel2"] = accel2
    return rec


def write_csv(rec, path, mag=True, columns=None, accel2=True):
    """Writes `rec` as the `tools/bluefoot ekf` input CSV (optionally a column order)."""
    cols = {"t": rec["t"]}
    for k, name in enumerate("xyz"):
        cols["g" + name] = rec["gyro"][:, k]
        cols["a" + name] = rec["accel"][:, k]
        if "accel2" in rec and accel2:
            cols["a2" + name] = rec["accel2"][:, k]
        if mag:
            cols["m" + name] = rec["mag"][:, k]
    order = columns or list(cols)
    with open(path, "w") as f:
        f.write(",".join(order) + "\n")
        data = np.stack([cols[c] for c in order], axis=1)
        for row in data:
            f.write(",".join(f"{v:.9g}" for v in row) + "\n")


def read_estimate(path):
    """OUT of `tools/bluefoot ekf`: (t, rpy (N, 3))."""
    d = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return d[:, 0], d[:, 1:4]
