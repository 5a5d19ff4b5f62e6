"""Runs bluefoot_attitude_tool, the host build of the firmware's attitude EKF (C++), so that the
Python tools run the same float32 filter as the RM48."""
import os

from . import cmake_build, procs

TARGET = "bluefoot_attitude_tool"


class AttitudeToolError(RuntimeError):
    pass


def executable(build=True):
    """Path of the tool in the host build tree (BLUEFOOT_BUILD_DIR overrides); built if missing."""
    try:
        return cmake_build.host_executable(os.path.join("tools", "attitude_cli"), TARGET,
                                            build_if_missing=build)
    except cmake_build.BuildError as e:
        raise AttitudeToolError(str(e)) from None


def run(csv_in, csv_out, rate_hz=None, no_mag=False, extra=()):
    """Runs the filter on `csv_in`, writing `csv_out`; returns (returncode, stderr text)."""
    cmd = [executable(), "--csv", csv_in, "--out", csv_out]
    if rate_hz is not None:
        cmd += ["--rate", repr(float(rate_hz))]
    if no_mag:
        cmd.append("--no-mag")
    cmd += list(extra)
    r = procs.run(cmd, capture_output=True, text=True)
    return r.returncode, r.stderr
