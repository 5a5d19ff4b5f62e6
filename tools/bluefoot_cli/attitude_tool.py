"""Runs bluefoot_attitude_tool, the host build of the firmware's attitude EKF (C++), so that the
Python tools run the same float32 filter as the RM48."""
import os
import subprocess

from . import paths

TARGET = "bluefoot_attitude_tool"


class AttitudeToolError(RuntimeError):
    pass


def executable(build=True):
    """Path of the tool in the host build tree (BLUEFOOT_BUILD_DIR overrides); built if missing."""
    build_dir = os.environ.get("BLUEFOOT_BUILD_DIR") or paths.build_dir("host")
    exe = os.path.join(build_dir, "tools", "attitude_cli", TARGET)
    if not os.path.exists(exe) and build:
        if not os.path.exists(os.path.join(build_dir, "CMakeCache.txt")):
            r = subprocess.run(["cmake", "--preset", "host", "-Wno-dev"], cwd=paths.REPO,
                               stdout=subprocess.DEVNULL)
            if r.returncode != 0:
                raise AttitudeToolError("configuring the host preset failed")
        r = subprocess.run(["cmake", "--build", build_dir, "-j", "2", "--target", TARGET],
                           cwd=paths.REPO, stdout=subprocess.DEVNULL)
        if r.returncode != 0:
            raise AttitudeToolError(f"building {TARGET} failed")
    if not os.path.exists(exe):
        raise AttitudeToolError(f"{exe} not found (tools/bluefoot build host)")
    return exe


def run(csv_in, csv_out, rate_hz=None, no_mag=False, extra=()):
    """Runs the filter on `csv_in`, writing `csv_out`; returns (returncode, stderr text)."""
    cmd = [executable(), "--csv", csv_in, "--out", csv_out]
    if rate_hz is not None:
        cmd += ["--rate", repr(float(rate_hz))]
    if no_mag:
        cmd.append("--no-mag")
    cmd += list(extra)
    r = subprocess.run(cmd, capture_output=True, text=True)
    return r.returncode, r.stderr
