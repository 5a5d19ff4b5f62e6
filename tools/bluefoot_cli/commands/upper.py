"""`tools/bluefoot upper`: run the upper brain (bluefoot_upper, docs/upper_brain.md).

On the robot: `--port /dev/ttyUSB0 --urg /dev/ttyACM0` (EXI to the RM48 over the FTDI link, the
Hokuyo URG-04LX on its USB port, optionally `--camera 0`); `--lidar xv11 --lidar-port DEV` for the
Piccolo/XV-11 instead. In SIL: `--sil`, the same program with
its serial devices simulated behind pseudo-terminals (the URG emulator fed by the simulator's
ray-cast LIDAR, an RM48 peer sending state packets) and the camera rendered by ray casting.
Prints a JSON summary; `--out DIR` also writes the elevation map as a PNG.
"""
import os
import sys

from .. import cmake_build, paths, procs

NAME = "upper"
HELP = "run the upper brain on a serial port (--port) or in SIL (--sil); JSON summary"
NEEDS_VENV = False


def add_arguments(parser):
    mode = parser.add_mutually_exclusive_group(required=True)
    mode.add_argument("--port", metavar="DEV", help="serial port of the RM48 link, e.g. /dev/ttyUSB0")
    mode.add_argument("--sil", action="store_true",
                      help="simulated URG, RM48 and camera behind pseudo-terminals")
    parser.add_argument("--urg", "--lidar-port", dest="urg", metavar="DEV",
                        help="serial port of the LIDAR (with --port): the URG-04LX's USB port, or "
                             "the XV-11's FTDI with --lidar xv11")
    parser.add_argument("--lidar", choices=["urg", "xv11"], default="urg",
                        help="the LIDAR mounted: Hokuyo URG-04LX (default, monocular head) or "
                             "Piccolo/XV-11 (stereo head; 360 deg over the trunk centre); in SIL "
                             "the simulated one")
    parser.add_argument("--baud", type=int, default=223400,
                        help="baud rate of the RM48 link (default 223400, Table 2; set through "
                             "termios2/BOTHER, errata 121)")
    parser.add_argument("--camera", type=int, metavar="N", help="OpenCV camera index (with --port)")
    parser.add_argument("--terrain", choices=["stairs", "boxes"], default="stairs",
                        help="SIL world (default stairs)")
    parser.add_argument("--duration", type=float, metavar="S",
                        help="seconds to run (default: until Ctrl-C on the robot, 12 in SIL)")
    parser.add_argument("--goal", type=float, nargs=2, metavar=("X", "Y"),
                        help="goal position in the world frame, m (SIL default 1.2 0)")
    parser.add_argument("--out", type=paths.path_arg, metavar="DIR", help="write elevation_map.png and summary.json here")
    parser.add_argument("--lcm", metavar="URL", default="udpm://239.255.76.67:7667?ttl=0",
                        help="LCM URL for the map (lcmt_elevation_map on UPPER_ELEVATION_MAP); "
                             "multicast stays on this machine (ttl=0)")


def exe_path():
    return os.path.join(paths.build_dir("host"), "upper_brain", "bluefoot_upper")


def build(quiet=True):
    try:
        cmake_build.build("host", ["bluefoot_upper"], quiet=quiet)
    except cmake_build.BuildError:
        return False
    return os.path.exists(exe_path())


def run(args):
    if args.port and not args.urg:
        sys.stderr.write("upper: --port needs --urg (the LIDAR's port)\n")
        return 2
    if args.sil and (args.urg or args.camera is not None):
        sys.stderr.write("upper: --urg and --camera are for the robot (--port), not --sil\n")
        return 2
    if args.duration is not None and not (args.duration > 0 and args.duration < 1e6):
        sys.stderr.write("upper: --duration must be a positive number of seconds\n")
        return 2
    if args.baud <= 0:
        sys.stderr.write("upper: --baud must be positive\n")
        return 2
    if args.out:
        os.makedirs(args.out, exist_ok=True)
    if not build():
        sys.stderr.write("upper: building bluefoot_upper failed\n")
        return 1
    cmd = [exe_path(), "--lidar", args.lidar]
    if args.sil:
        cmd += ["--sil", "--terrain", args.terrain]
    else:
        cmd += ["--port", args.port, "--urg", args.urg, "--baud", str(args.baud)]
        if args.camera is not None:
            cmd += ["--camera", str(args.camera)]
    if args.duration is not None:
        cmd += ["--duration", repr(args.duration)]
    if args.goal:
        cmd += ["--goal", repr(args.goal[0]), repr(args.goal[1])]
    if args.out:
        cmd += ["--out", args.out]
    cmd += ["--lcm", args.lcm]
    # SIGTERM, SIGINT, SIGHUP reach bluefoot_upper through procs (exit 128 + signal, one line).
    return procs.run(cmd).returncode
