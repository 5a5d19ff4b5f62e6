"""`tools/bluefoot sim`: the headless software-in-the-loop simulation (the main job)."""
import sys

NAME = "sim"
HELP = "run the headless ODE simulation of BlueFoot walking (not built yet)"
NEEDS_VENV = True


def add_arguments(parser):
    parser.add_argument("--scenario", help="scenario name or file")


def run(args):
    sys.stderr.write("sim: the simulator is not built yet (issue: the ODE simulator and SIL harness). "
                     "Nothing was run.\n")
    return 1
