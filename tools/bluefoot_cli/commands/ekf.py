"""`tools/bluefoot ekf`: the RM48's attitude EKF (firmware/lib/attitude, float32) on a recorded IMU.

IN: a CSV with a header row; columns t (s), gx gy gz (rad/s), ax ay az (m/s^2), optionally a2x a2y
a2z (a second accelerometer at the robot model's mounting points) and mx my mz (any consistent
unit), in any order. OUT: t,roll,pitch,yaw in radians, one row per input row: ZYX Euler angles of
the sensor frame in an earth frame with z up and x towards magnetic north (with a magnetometer),
else x along the start heading. Details: docs/attitude.md.
"""
import math
import sys

from .. import attitude_tool, paths

NAME = "ekf"
HELP = "attitude EKF on a recorded IMU CSV: --csv IN --out OUT [--rate HZ] [--no-mag]"
NEEDS_VENV = False


def add_arguments(parser):
    parser.add_argument("--csv", required=True, type=paths.path_arg, metavar="IN",
                        help="recording (CSV with header)")
    parser.add_argument("--out", required=True, type=paths.path_arg, metavar="OUT",
                        help="estimate: t,roll,pitch,yaw")
    parser.add_argument("--rate", type=float, metavar="HZ",
                        help="sample rate; without it the rate comes from the t column")
    parser.add_argument("--no-mag", action="store_true", help="ignore the magnetometer columns")
    parser.add_argument("--no-mag-cal", action="store_true",
                        help="use the magnetometer as recorded (no hard/soft-iron fit)")
    parser.add_argument("--stats", action="store_true",
                        help="print the filter's counters (JSON) after the run")


def run(args):
    if args.rate is not None and not (math.isfinite(args.rate) and args.rate > 0):
        sys.stderr.write(f"ekf: --rate needs a positive rate in Hz (got {args.rate})\n")
        return 2
    try:
        rc, err = attitude_tool.run(args.csv, args.out, args.rate, args.no_mag,
                                    ["--no-mag-cal"] if args.no_mag_cal else [])
    except attitude_tool.AttitudeToolError as e:
        sys.stderr.write(f"ekf: {e}\n")
        return 2
    if rc != 0:
        sys.stderr.write(f"ekf: {err.strip()}\n")
        return 1
    if args.stats:
        sys.stdout.write(err)
    return 0
