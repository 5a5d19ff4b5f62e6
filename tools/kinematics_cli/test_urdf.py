"""`tools/bluefoot model urdf`: parse the URDF back (xml.etree) and check it against the model:
masses, inertias, lengths, joint axes and limits, and the kinematic chain against `kin fk`."""
import json
import math
import os
import random
import subprocess
import xml.etree.ElementTree as ET

import numpy as np
import pytest

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BLUEFOOT = os.path.join(REPO, "tools", "bluefoot")
PREFIX = ["fl", "rl", "rr", "fr"]
JOINTS = ["hip_yaw", "hip_lateral", "knee", "ankle"]


def run(*args):
    r = subprocess.run([BLUEFOOT, *[str(a) for a in args]], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    return r.stdout


@pytest.fixture(scope="module")
def model():
    return json.loads(run("model", "json"))


@pytest.fixture(scope="module")
def robot(tmp_path_factory):
    path = tmp_path_factory.mktemp("urdf") / "bluefoot.urdf"
    run("model", "urdf", "--out", path)
    return ET.parse(path).getroot()


def floats(text):
    return [float(v) for v in text.split()]


def test_links_and_joints(robot):
    links = {l.get("name") for l in robot.findall("link")}
    joints = {j.get("name"): j for j in robot.findall("joint")}
    assert len(links) == 1 + 4 * 5 and "trunk" in links
    assert sum(j.get("type") == "revolute" for j in joints.values()) == 16
    assert sum(j.get("type") == "fixed" for j in joints.values()) == 4
    for p in PREFIX:
        for n in JOINTS:
            j = joints[f"{p}_{n}"]
            assert floats(j.find("axis").get("xyz")) == [0, 0, 1]


def test_masses_add_up_to_the_model(robot, model):
    masses = {l.get("name"): float(l.find("inertial/mass").get("value"))
              for l in robot.findall("link")}
    total = sum(masses.values())
    assert abs(total - model["total_mass_kg"]) < 1e-6
    assert 1.85 <= total <= 1.98
    assert abs(masses["trunk"] - model["trunk"]["mass_kg"]) < 1e-9
    for p in PREFIX:
        for j in range(4):
            assert abs(masses[f"{p}_link{j + 1}"] - model["link"][j]["mass_kg"]) < 1e-9
        assert abs(masses[f"{p}_foot"] - model["foot"]["mass_kg"]) < 1e-9
    # 16 servos of 54.6 g are in there.
    servo = 4 * model["servo"]["mass_kg"] * 4
    assert abs(servo - 16 * 0.0546) < 1e-6 and total > servo


def test_inertias_and_geometry(robot, model):
    links = {l.get("name"): l for l in robot.findall("link")}
    for j in range(4):
        l = links[f"fl_link{j + 1}"]
        i = l.find("inertial/inertia")
        got = [float(i.get(k)) for k in ("ixx", "iyy", "izz")]
        assert np.allclose(got, model["link"][j]["inertia_kgm2"], rtol=1e-6)
        assert floats(l.find("collision/geometry/box").get("size")) == pytest.approx(
            model["link"][j]["size_m"], rel=1e-6)
    foot = links["rr_foot"].find("collision/geometry/sphere")
    assert float(foot.get("radius")) == pytest.approx(model["foot"]["radius_m"])
    trunk = links["trunk"].find("collision/geometry/box")
    assert floats(trunk.get("size")) == pytest.approx([0.216, 0.216, 0.153], rel=1e-6)


def test_lengths_offsets_and_limits(robot, model):
    joints = {j.get("name"): j for j in robot.findall("joint")}
    for i, p in enumerate(PREFIX):
        hip = floats(joints[f"{p}_hip_yaw"].find("origin").get("xyz"))
        assert math.hypot(hip[0], hip[1]) == pytest.approx(0.09215, rel=1e-6)
        assert math.degrees(math.atan2(hip[1], hip[0])) % 360 == pytest.approx(45 + 90 * i)
        for n, nxt in zip(JOINTS[1:] + ["foot_fixed"], range(4)):
            xyz = floats(joints[f"{p}_{n}"].find("origin").get("xyz"))
            assert xyz == pytest.approx([0.065, 0, 0], abs=1e-9)
        for j, n in enumerate(JOINTS):
            lim = joints[f"{p}_{n}"].find("limit")
            assert float(lim.get("lower")) == pytest.approx(model["joint_limit"][j]["min_rad"])
            assert float(lim.get("upper")) == pytest.approx(model["joint_limit"][j]["max_rad"])
            assert float(lim.get("effort")) == pytest.approx(1.618)


def _rpy(r, p, y):
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    return rz @ ry @ rx


def _transform(origin, angle=0.0):
    t = np.eye(4)
    t[:3, :3] = _rpy(*floats(origin.get("rpy"))) @ _rpy(0, 0, angle)
    t[:3, 3] = floats(origin.get("xyz"))
    return t


def test_urdf_chain_matches_the_firmware_fk(robot):
    # Walk the URDF joints (standard URDF semantics) and compare every foot with `kin fk`.
    joints = {j.get("name"): j for j in robot.findall("joint")}
    rng = random.Random(8)
    for k in range(8):
        leg = k % 4
        q = [rng.uniform(-1, 1) for _ in range(4)]
        trunk = [rng.uniform(-0.3, 0.3) for _ in range(6)]
        t = np.eye(4)
        t[:3, :3] = _rpy(*trunk[3:])
        t[:3, 3] = trunk[:3]
        for j, n in enumerate(JOINTS):
            t = t @ _transform(joints[f"{PREFIX[leg]}_{n}"].find("origin"), q[j])
        t = t @ _transform(joints[f"{PREFIX[leg]}_foot_fixed"].find("origin"))
        out = json.loads(run("kin", "fk", "--leg", leg + 1, "--q", *q, "--trunk", *trunk))
        assert np.allclose(t[:3, 3], out["world"]["foot_m"], atol=2e-6)
