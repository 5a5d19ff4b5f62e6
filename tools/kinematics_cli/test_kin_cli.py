"""`tools/bluefoot kin fk|ik|cog` end to end: JSON out, the right numbers, clear errors."""
import json
import math
import os
import random
import subprocess

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BLUEFOOT = os.path.join(REPO, "tools", "bluefoot")
A = 0.065
HIP = 0.09215 / math.sqrt(2.0)


def kin(*args, ok=True):
    r = subprocess.run([BLUEFOOT, "kin", *[str(a) for a in args]], capture_output=True, text=True)
    if ok:
        assert r.returncode == 0, r.stderr
        return json.loads(r.stdout)
    return r


def close(a, b, tol=1e-6):
    return all(abs(x - y) <= tol for x, y in zip(a, b)) and len(a) == len(b)


def test_fk_standing_front_left():
    out = kin("fk", "--leg", 1, "--q", 0, 0, -math.pi / 2, 0)
    assert out["leg_name"] == "front_left"
    assert close(out["hip_frame"]["foot_m"], [2 * A, 0, -2 * A])
    d = HIP + 2 * A / math.sqrt(2.0)
    assert close(out["world"]["foot_m"], [d, d, -2 * A])
    assert close(out["world"]["joints_m"][0], [HIP, HIP, 0])


def test_fk_leg_order_and_trunk_pose():
    # Stretched legs: FL (+,+), RL (-,+), RR (-,-), FR (+,-); the trunk lifted by 0.2 m and yawed
    # by 90 degrees turns leg 1 to the rear-left corner.
    reach = HIP + 4 * A / math.sqrt(2.0)
    signs = {1: (1, 1), 2: (-1, 1), 3: (-1, -1), 4: (1, -1)}
    for leg, (sx, sy) in signs.items():
        out = kin("fk", "--leg", leg, "--q", 0, 0, 0, 0)
        assert close(out["world"]["foot_m"], [sx * reach, sy * reach, 0]), leg
    out = kin("fk", "--leg", 1, "--q", 0, 0, 0, 0, "--trunk", 0, 0, 0.2, 0, 0, math.pi / 2)
    assert close(out["world"]["foot_m"], [-reach, reach, 0.2])


def test_ik_inverts_fk_through_the_cli():
    rng = random.Random(4)
    for _ in range(8):
        leg = rng.randint(1, 4)
        q = [rng.uniform(-0.8, 0.8), rng.uniform(-0.8, 0.8), rng.uniform(-2.0, -0.3),
             rng.uniform(-0.8, 0.8)]
        trunk = [rng.uniform(-0.3, 0.3) for _ in range(3)] + [rng.uniform(-0.3, 0.3)
                                                              for _ in range(3)]
        fk = kin("fk", "--leg", leg, "--q", *q, "--trunk", *trunk)
        ik = kin("ik", "--leg", leg, "--p", *fk["world"]["foot_m"], "--gamma", fk["gamma_rad"],
                 "--trunk", *trunk)
        assert ik["ok"] and ik["status"] == 0 and ik["status_flags"] == []
        assert ik["error_m"] < 1e-5
        assert close(ik["q_rad"], q, 1e-3)


def test_ik_hip_frame_and_unreachable():
    ik = kin("ik", "--leg", 3, "--frame", "hip", "--p", 2 * A, 0, -2 * A, "--gamma", -math.pi / 2)
    assert ik["ok"] and close(ik["q_rad"], [0, 0, -math.pi / 2, 0], 1e-5)
    far = kin("ik", "--leg", 3, "--frame", "hip", "--p", 1.0, 0, -0.5, "--gamma", -math.pi / 2)
    assert not far["ok"] and "out_of_reach" in far["status_flags"]
    assert all(math.isfinite(v) for v in far["q_rad"] + far["foot_m"])
    assert far["error_m"] > 0.5


def test_ik_nan_and_inf_are_reported_not_crashed():
    # (argparse takes "-inf" for an option, so that one goes to the C++ tool directly.)
    exe = os.path.join(os.environ.get("BLUEFOOT_BUILD_DIR", os.path.join(REPO, "build", "host")),
                       "tools", "kinematics_cli", "bluefoot_kin_tool")
    direct = subprocess.run([exe, "ik", "--leg", "2", "--p", "0.1", "-inf", "-0.1", "--gamma",
                             "-1.5"], capture_output=True, text=True, check=True)
    outs = [json.loads(direct.stdout)]
    outs += [kin("ik", "--leg", 2, "--p", bad, 0.1, -0.1, "--gamma", -1.5) for bad in ["nan", "inf"]]
    outs.append(kin("ik", "--leg", 2, "--p", 0.1, 0.1, -0.1, "--gamma", "nan"))
    for ik in outs:
        assert ik["status_flags"] == ["invalid_input"] and not ik["ok"]
        assert all(math.isfinite(v) for v in ik["q_rad"] + ik["foot_m"])
        if None in ik["target_m"]:  # JSON has no NaN or inf: they print as null
            assert ik["error_m"] is None


def test_cog_standing():
    q = [0, 0, -math.pi / 2, 0] * 4
    out = kin("cog", "--q", *q)
    per_leg = 0.0546 * -0.065 + 0.007 * -0.0325 + 0.007 * -0.0975 + 0.009 * -0.13
    z = (0.9 * 0.03 + 4 * per_leg) / 1.9296
    assert close(out["cog_m"], [0, 0, z], 1e-6)
    assert abs(out["total_mass_kg"] - 1.9296) < 1e-5
    moved = kin("cog", "--q", *q, "--trunk", 1, 2, 3, 0, 0, 0)
    assert close(moved["cog_m"], [1, 2, 3 + z], 5e-6)  # float32 at 3 m


def test_usage_errors_are_clear():
    r = kin("fk", "--leg", 5, "--q", 0, 0, 0, 0, ok=False)
    assert r.returncode == 2 and "--leg" in r.stderr
    r = kin("cog", "--q", 0, 0, 0, ok=False)
    assert r.returncode == 2 and "--q" in r.stderr
    r = kin("ik", "--leg", 1, "--p", 0.1, 0.1, 0.1, ok=False)
    assert r.returncode == 2 and "--gamma" in r.stderr


def test_negative_numbers_in_exponent_or_inf_form_are_values():
    a = kin("ik", "--leg", 1, "--p", 0.2, 0.2, "-1e-1", "--gamma", "-1.5e0")
    b = kin("ik", "--leg", 1, "--p", 0.2, 0.2, -0.1, "--gamma", -1.5)
    assert a["q_rad"] == b["q_rad"] and a["status"] == 0
    out = kin("ik", "--leg", 1, "--p", "-inf", 0, 0, "--gamma", 0)
    assert "invalid_input" in out["status_flags"]
    assert all(math.isfinite(v) for v in out["q_rad"])


def test_fk_and_cog_refuse_non_finite_input():
    r = kin("fk", "--leg", 1, "--q", "nan", 0, 0, 0, ok=False)
    assert r.returncode == 2 and "--q needs finite numbers" in r.stderr, r.stderr
    r = kin("fk", "--leg", 1, "--q", 0, 0, 0, 0, "--trunk", 0, 0, 0, "-inf", 0, 0, ok=False)
    assert r.returncode == 2 and "--trunk needs finite numbers" in r.stderr, r.stderr
    r = kin("cog", "--q", *([0] * 15), "inf", ok=False)
    assert r.returncode == 2 and "--q needs finite numbers" in r.stderr, r.stderr


def test_ik_in_the_hip_frame_refuses_a_trunk_pose_it_would_ignore():
    r = kin("ik", "--leg", 1, "--p", 0.13, 0, -0.13, "--gamma", -1.5708, "--frame", "hip",
            "--trunk", 0, 0, 0.1, 0, 0, 0, ok=False)
    assert r.returncode == 2 and "--trunk has no effect with --frame hip" in r.stderr, r.stderr


# Issue 13: "ok" means the foot is where it was asked to be; numbers beyond float32 are refused
# like NaN; one exit-code rule (0 = result printed, 2 = refused, nothing printed).
def test_ok_means_the_foot_is_on_target_for_any_gamma():
    rng = random.Random(13)
    for mag in (0.0, 3.0, 10.0, 5e3, 1e5, 9.9e5, 1.1e6, 1e7, 1e15, 1e30, 3e38):
        leg = rng.randint(1, 4)
        q = [rng.uniform(-0.6, 0.6), rng.uniform(-0.6, 0.6), rng.uniform(-1.8, -0.4),
             rng.uniform(-0.6, 0.6)]
        fk = kin("fk", "--leg", leg, "--q", *q)
        # the same direction of link 4, plus whole turns (or an absurd angle)
        gamma = fk["gamma_rad"] + 2 * math.pi * round(mag / (2 * math.pi)) * rng.choice([-1, 1])
        ik = kin("ik", "--leg", leg, "--p", *fk["world"]["foot_m"], "--gamma", gamma)
        assert ik["ok"] == (ik["status"] == 0 and ik["on_target"]), ik
        if ik["ok"]:
            assert ik["error_m"] <= 1e-4, (mag, ik)
        if abs(gamma) <= 1e6:  # wrapped in double: whole turns change nothing
            assert ik["ok"] and ik["error_m"] < 1e-5 and close(ik["q_rad"], q, 1e-3), (mag, ik)
            assert -math.pi <= ik["gamma_rad"] <= math.pi
        else:
            assert not ik["ok"] and ik["status_flags"] == ["invalid_input"], (mag, ik)


def test_gamma_1e30_is_not_ok():
    ik = kin("ik", "--leg", 1, "--p", 0.2, 0.1, -0.1, "--gamma", 1e30)
    assert not ik["ok"] and "invalid_input" in ik["status_flags"] and not ik["on_target"], ik


def test_numbers_beyond_float32_are_refused_like_nan():
    for args in (["fk", "--leg", 1, "--q", 1e39, 0, 0, 0],
                 ["fk", "--leg", 1, "--q", 0, 0, 0, 0, "--trunk", 0, 0, 0, 0, 0, "-1e39"],
                 ["cog", "--q", *([0] * 15), 1e39],
                 ["cog", "--q", *([0] * 16), "--trunk", 3.5e38, 0, 0, 0, 0, 0]):
        r = kin(*args, ok=False)
        assert r.returncode == 2 and r.stdout == "", (args, r.stdout)
        assert "needs finite numbers" in r.stderr and "3.4e38" in r.stderr, r.stderr
    # the C++ tool itself, too (it is the one rule, not only the wrapper's)
    exe = os.path.join(os.environ.get("BLUEFOOT_BUILD_DIR", os.path.join(REPO, "build", "host")),
                       "tools", "kinematics_cli", "bluefoot_kin_tool")
    for args in (["fk", "--leg", "1", "--q", "1e39", "0", "0", "0"],
                 ["cog", "--q", *(["0"] * 15), "-1e39"]):
        r = subprocess.run([exe, *args], capture_output=True, text=True)
        assert r.returncode == 2 and r.stdout == "" and "float32" in r.stderr, r
    # ik reports them as a status (exit 0, a result printed), like NaN
    ik = kin("ik", "--leg", 1, "--p", 1e39, 0, -0.1, "--gamma", -1.5)
    assert ik["status_flags"] == ["invalid_input"] and not ik["ok"] and not ik["on_target"]
    assert 3.4e38 < 3.4028234663852886e38  # the float32 limit itself is still a number
    fk = kin("fk", "--leg", 1, "--q", 0, 0, 0, 0, "--trunk", 3.4e38, 0, 0, 0, 0, 0)
    assert fk["trunk"]["position_m"][0] > 3e38


def test_errors_of_the_tool_do_not_print_its_usage_lines():
    import sys

    sys.path.insert(0, os.path.join(REPO, "tools"))
    from bluefoot_cli import kin_tool

    try:
        kin_tool.run_text("fk", "--leg", 9, "--q", 0, 0, 0, 0)
    except kin_tool.KinToolError as e:
        assert "--leg must be" in str(e) and "usage" not in str(e), str(e)
    else:
        raise AssertionError("leg 9 accepted")
