"""Runs bluefoot_kin_tool, the host build of the firmware's robot model and kinematics (C++), so
that the Python tools never carry a copy of a robot number or of the kinematics."""
import json
import os

from . import cmake_build, paths, procs

TARGET = "bluefoot_kin_tool"


class KinToolError(RuntimeError):
    pass


def executable(build=True):
    """Path of the tool in the host build tree (BLUEFOOT_BUILD_DIR overrides); built if missing."""
    build_dir = os.environ.get("BLUEFOOT_BUILD_DIR") or paths.build_dir("host")
    exe = os.path.join(build_dir, "tools", "kinematics_cli", TARGET)
    if not os.path.exists(exe) and build:
        try:
            cmake_build.build("host", [TARGET], build_dir=build_dir)
        except cmake_build.BuildError as e:
            raise KinToolError(str(e)) from None
    if not os.path.exists(exe):
        raise KinToolError(f"{exe} not found (tools/bluefoot build host)")
    return exe


def run_text(*args):
    """Runs the tool with `args` and returns its JSON output as text."""
    r = procs.run([executable(), *[str(a) for a in args]], capture_output=True, text=True)
    if r.returncode != 0:
        # Its first line says what is wrong; its usage lines name the tool's own syntax, not the
        # command's, so they are left out (issue 13).
        first = r.stderr.strip().splitlines()[0] if r.stderr.strip() else ""
        first = first.replace(TARGET + ": ", "", 1)
        raise KinToolError(first or f"{TARGET} failed with code {r.returncode}")
    return r.stdout


def run(*args):
    """Runs the tool with `args` and returns its parsed JSON output."""
    return json.loads(run_text(*args))


def model():
    """The default RobotModel as a dict (field names as in robot_model.h)."""
    return run("model")
