"""`tools/bluefoot kin`: forward/inverse kinematics and the COG of BlueFoot, printed as JSON.

Runs the firmware's float32 kinematics (bluefoot_kin_tool). Legs 1..4 = front-left, rear-left,
rear-right, front-right; metres and radians; trunk = x y z roll pitch yaw in the world frame.

Exit codes, one rule for fk, ik and cog (docs/running.md): 0 = the JSON result was printed; 2 = the
command line was refused and nothing printed (a usage error; for fk and cog a number not finite
in float32: NaN, inf, or beyond +-3.4e38 such as 1e39). ik prints a result for every number; one
it cannot use (not finite in float32, |gamma| > 1e6 rad) gives status_flags ["invalid_input"], and
"ok" is true only when the status is clean and the forward kinematics of the angles it returns
put the foot within 0.1 mm of the target ("on_target"). gamma is wrapped into (-pi, pi].
"""
import argparse
import sys

from .. import kin_tool

NAME = "kin"
HELP = "leg kinematics: fk, ik and cog of the robot model, as JSON"
NEEDS_VENV = False


def _shared_options():
    """--leg and --trunk, declared once and shared by the sub-commands (argparse parents)."""
    leg = argparse.ArgumentParser(add_help=False)
    leg.add_argument("--leg", type=int, required=True, choices=[1, 2, 3, 4],
                     help="1 front-left, 2 rear-left, 3 rear-right, 4 front-right")
    trunk = argparse.ArgumentParser(add_help=False)
    trunk.add_argument("--trunk", type=float, nargs=6, metavar="V",
                       help="trunk pose in the world frame: x y z [m] roll pitch yaw [rad] "
                            "(default zeros)")
    return leg, trunk


def add_arguments(parser):
    sub = parser.add_subparsers(dest="kin_command", metavar="fk|ik|cog", required=True)
    leg, trunk = _shared_options()
    fk = sub.add_parser("fk", parents=[leg, trunk],
                        help="joint and foot positions of one leg (eq. 4.1-4.9)")
    fk.add_argument("--q", type=float, nargs=4, required=True, metavar="Q",
                    help="q1 q2 q3 q4 [rad]: hip yaw, lateral hip, knee, ankle")
    ik = sub.add_parser("ik", parents=[leg, trunk],
                        help="joint angles for a foot position (eq. 4.10-4.11)")
    ik.add_argument("--p", type=float, nargs=3, required=True, metavar="P",
                    help="foot position x y z [m] (world frame, or hip frame with --frame hip)")
    ik.add_argument("--gamma", type=float, required=True,
                    help="angle of link 4 in the leg plane [rad] (-pi/2: pointing down)")
    ik.add_argument("--frame", choices=["world", "hip"], default="world")
    cog = sub.add_parser("cog", parents=[trunk], help="centre of gravity (eq. 5.11)")
    cog.add_argument("--q", type=float, nargs=16, required=True, metavar="Q",
                     help="16 joint angles [rad], leg by leg (leg 1 q1..q4, leg 2 ...)")


def _trunk(args):
    return ["--trunk", *args.trunk] if args.trunk else []


FLOAT32_MAX = 3.4028234663852886e38


def _non_finite(args):
    """The first option holding a number not finite in float32 (NaN, inf, |x| > FLOAT32_MAX), for
    fk and cog (ik reports it as a status)."""
    import math

    for name in ("q", "trunk"):
        vals = getattr(args, name, None) or []
        if any(not math.isfinite(v) or abs(v) > FLOAT32_MAX for v in vals):
            return name
    return None


def run(args):
    if args.kin_command == "ik" and args.frame == "hip" and args.trunk:
        # The hip frame rides on the trunk: a trunk pose changes nothing there, so refuse it
        # rather than print a pose that was not used.
        sys.stderr.write("kin ik: --trunk has no effect with --frame hip (the hip frame moves "
                         "with the trunk); leave one of them out\n")
        return 2
    if args.kin_command in ("fk", "cog"):
        bad = _non_finite(args)
        if bad:
            sys.stderr.write(f"kin {args.kin_command}: --{bad} needs finite numbers, within "
                             f"+-3.4e38 as the float32 kinematics computes (got "
                             f"{' '.join(str(v) for v in getattr(args, bad))})\n")
            return 2
    try:
        if args.kin_command == "fk":
            out = kin_tool.run_text("fk", "--leg", args.leg, "--q", *args.q, *_trunk(args))
        elif args.kin_command == "ik":
            out = kin_tool.run_text("ik", "--leg", args.leg, "--p", *args.p, "--gamma", args.gamma,
                               "--frame", args.frame, *_trunk(args))
        else:
            out = kin_tool.run_text("cog", "--q", *args.q, *_trunk(args))
    except kin_tool.KinToolError as e:
        sys.stderr.write(f"kin: {e}\n")
        return 2
    sys.stdout.write(out)
    return 0
