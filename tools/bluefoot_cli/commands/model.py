"""`tools/bluefoot model`: the robot model, as JSON or as a URDF for any URDF viewer."""
import json
import sys

from .. import kin_tool, paths, urdf

NAME = "model"
HELP = "the robot model: `model json` (every constant) or `model urdf [--out FILE]`"
NEEDS_VENV = False


def add_arguments(parser):
    sub = parser.add_subparsers(dest="model_command", metavar="json|urdf", required=True)
    sub.add_parser("json", help="print the RobotModel as JSON")
    u = sub.add_parser("urdf", help="write a URDF of the robot (links, joints, limits, inertias)")
    u.add_argument("--out", type=paths.path_arg, help="file to write (default: stdout)")


def run(args):
    try:
        model = kin_tool.model()
    except kin_tool.KinToolError as e:
        sys.stderr.write(f"model: {e}\n")
        return 2
    if args.model_command == "json":
        print(json.dumps(model, indent=2))
        return 0
    text = urdf.urdf_from_model(model)
    if args.out:
        with open(args.out, "w") as f:
            f.write(text)
        print(f"model: wrote {args.out}")
    else:
        sys.stdout.write(text)
    return 0
