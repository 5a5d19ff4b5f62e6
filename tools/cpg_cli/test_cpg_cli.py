"""`tools/bluefoot cpg` end to end: the gaits lock from seeded random starts, the reported
figures agree with an independent recomputation from the raw oscillator trace, gait changes,
determinism and clear errors."""
import json
import math
import os
import subprocess

import pytest

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BLUEFOOT = os.path.join(REPO, "tools", "bluefoot")
BUILD = os.environ.get("BLUEFOOT_BUILD_DIR") or os.path.join(REPO, "build", "host")
TOOL = os.path.join(BUILD, "tools", "cpg_cli", "bluefoot_cpg_tool")
TROT = [0.0, 0.5, 0.0, 0.5]
WALK = [0.0, 0.75, 0.25, 0.5]  # lateral-sequence walk: FL, RR, FR, RL


def cpg(*args, ok=True):
    r = subprocess.run([BLUEFOOT, "cpg", "--json", *[str(a) for a in args]], capture_output=True,
                       text=True)
    if ok:
        assert r.returncode == 0, r.stderr
        return json.loads(r.stdout)
    return r


def wrap_half(x):
    return x - round(x)


def pattern_error(got, want):
    return max(abs(wrap_half(g - w)) for g, w in zip(got, want))


@pytest.mark.parametrize("gait,pattern", [("trot", TROT), ("walk", WALK)])
def test_gaits_lock_from_random_starts(gait, pattern):
    for seed in (1, 7, 42, 1234):
        out = cpg("--gait", gait, "--seed", seed)
        assert out["locked"], (gait, seed)
        assert out["legs"] == ["FL", "RL", "RR", "FR"]
        assert out["pattern"] == pattern
        assert pattern_error(out["phase_offsets"], pattern) < 0.005
        assert all(0.0 <= x < 1.0 for x in out["phase_offsets"])
        assert 0.0 < out["lock_time_s"] <= 3.0
        # The limit cycle: amplitude sqrt(Gamma) = 1, period 1 / f (0.1 m/s: 1.1 Hz).
        assert abs(out["amplitude"] - 1.0) < 2e-3
        assert abs(out["period_s"] - 1.0 / out["frequency_hz"]) < 2e-3


def offsets_from_trace(y1, y2, window):
    """Own implementation of the documented measurement: atan2 phases, unwrapped differences to
    FL, trailing mean over one period; lock = the last time an offset was outside 0.02."""
    n = len(y1)
    unwrapped = []
    prev = None
    for k in range(n):
        ph = [(math.atan2(y2[k][i], y1[k][i]) / (2 * math.pi)) % 1.0 for i in range(4)]
        raw = [(ph[i] - ph[0]) % 1.0 for i in range(4)]
        prev = raw if prev is None else [p + wrap_half(r - p) for p, r in zip(prev, raw)]
        unwrapped.append(prev)
    means = [None] * n
    for k in range(window - 1, n):
        means[k] = [sum(unwrapped[j][i] for j in range(k - window + 1, k + 1)) / window
                    for i in range(4)]
    final = means[-1]
    first = n - 1
    for k in range(n - 1, window - 2, -1):
        if any(abs(wrap_half(means[k][i] - final[i])) > 0.02 for i in range(4)):
            break
        first = k
    return [x % 1.0 for x in final], first * 0.01


def test_report_matches_an_independent_recomputation():
    r = subprocess.run([TOOL, "--gait", "walk", "--seed", "9", "--duration", "20", "--trace"],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    raw = json.loads(r.stdout)
    seg = raw["initial"]
    window = int(round(seg["period_s"] / 0.01))
    offs, lock = offsets_from_trace(raw["trace"]["y1"], raw["trace"]["y2"], window)
    assert pattern_error(offs, seg["phase_offsets"]) < 1e-5
    assert abs(lock - seg["lock_time_s"]) < 0.011  # one sample
    # The raw trace really starts where the seed says: not yet locked, not on the circle.
    y1, y2 = raw["trace"]["y1"], raw["trace"]["y2"]
    assert max(abs(math.hypot(y1[0][i], y2[0][i]) - 1.0) for i in range(4)) > 0.05


def test_switch_trot_to_walk_and_back():
    for frm, to, pattern in (("trot", "walk", WALK), ("walk", "trot", TROT)):
        out = cpg("--gait", frm, "--seed", 5, "--duration", 30, "--switch-at", 12, "--to", to)
        sw = out["switch"]
        assert sw["gait"] == to and sw["at_s"] == 12
        assert sw["locked"]
        assert pattern_error(sw["phase_offsets"], pattern) < 0.005
        assert 0.0 < sw["lock_time_s"] <= 5.0  # from the switch: 2 s blend + one period
        assert abs(sw["amplitude"] - 1.0) < 2e-3


def test_speed_sets_the_period():
    slow = cpg("--gait", "walk", "--speed", 0.04)
    fast = cpg("--gait", "trot", "--speed", 0.15)
    assert abs(slow["period_s"] - 1.0 / 0.8) < 3e-3   # 0.6 + 5 * 0.04 Hz
    assert abs(fast["period_s"] - 1.0 / 1.35) < 3e-3  # 0.6 + 5 * 0.15 Hz


def test_deterministic_and_seed_dependent():
    a = cpg("--gait", "trot", "--seed", 3)
    b = cpg("--gait", "trot", "--seed", 3)
    assert a == b
    times = {cpg("--gait", "trot", "--seed", s)["lock_time_s"] for s in range(10, 15)}
    assert len(times) > 1  # the starts really differ


def test_text_output():
    r = subprocess.run([BLUEFOOT, "cpg", "--gait", "walk", "--seed", "2"], capture_output=True,
                       text=True)
    assert r.returncode == 0, r.stderr
    assert "phase offsets FL RL RR FR" in r.stdout and "lock time" in r.stdout


@pytest.mark.parametrize("args,message", [
    (["--gait", "trot", "--switch-at", "5"], "--switch-at and --to go together"),
    (["--gait", "trot", "--to", "walk"], "--switch-at and --to go together"),
    (["--gait", "trot", "--duration", "-1"], "--duration"),
    (["--gait", "trot", "--duration", "nan"], "--duration"),
    (["--gait", "trot", "--duration", "2"], "at least 4 periods"),
    (["--gait", "trot", "--switch-at", "29", "--to", "walk"], "at least 4 periods"),
    (["--gait", "trot", "--switch-at", "40", "--to", "walk"], "--switch-at must be inside"),
    (["--gait", "trot", "--seed", "-3"], "--seed"),
    (["--gait", "trot", "--seed", str(2**64)], "--seed"),
    (["--gait", "trot", "--speed", "5"], "--speed"),
])
def test_errors_are_clear(args, message):
    r = cpg(*args, ok=False)
    assert r.returncode == 2
    assert message in r.stderr
    assert "Traceback" not in r.stderr


def test_the_tool_refuses_out_of_range_seeds_itself():
    r = subprocess.run([TOOL, "--gait", "trot", "--seed", str(2**64)], capture_output=True,
                       text=True)
    assert r.returncode == 2 and "--seed" in r.stderr


def test_unknown_gait_is_refused():
    r = cpg("--gait", "gallop", ok=False)
    assert r.returncode == 2 and "invalid choice" in r.stderr
