"""`tools/bluefoot sim`: the headless software-in-the-loop simulation (the main job).

Runs a scenario (default: the standing test, sim/scenarios/stand_flat.yaml) in the C++ simulator,
shows progress on a terminal, prints a summary table (or one JSON object with --json), and with
--out DIR writes the LCM event log, the summary and PNG plots there.
"""
import json
import os
import sys
import tempfile

from .. import paths, procs
from ..simtools import gait_plots, plots, runner

NAME = "sim"
HELP = ("run the headless ODE simulation of BlueFoot (default: the motion brain sits, stands up "
        "and trots at 100 mm/s for 60 s on flat ground)")
NEEDS_VENV = True

# The keys of --json the issue fixes, in order (others follow).
KEYS = ["sim_time_s", "wall_time_s", "real_time_factor", "distance_m", "mean_speed_mps",
        "lateral_drift_m", "rms_roll_rad", "rms_pitch_rad", "peak_roll_rad", "peak_pitch_rad",
        "falls", "min_trunk_height_m", "seed", "log_sha256"]
# The gait's keys (motion brain runs), shown in the table after them.
GAIT_KEYS = ["gait", "phase_offsets", "duty_factor", "stride_frequency_hz", "forward_speed_mps",
             "mean_yaw_rate_radps", "energy_J", "cost_of_transport"]


def add_arguments(parser):
    parser.add_argument("--scenario", type=paths.path_arg, help="scenario name in sim/scenarios/ or a YAML/JSON file "
                        f"(default: {runner.DEFAULT_SCENARIO})")
    parser.add_argument("--duration", type=float, help="simulated seconds (default: the scenario's)")
    parser.add_argument("--seed", type=int, help="random seed (default: the scenario's)")
    parser.add_argument("--out", type=paths.path_arg, help="directory for the LCM log (run.lcmlog), summary.json and plots")
    parser.add_argument("--json", action="store_true", help="print the summary as one JSON object")
    parser.add_argument("--gait", choices=["walk", "trot"], help="override the commanded gait")
    parser.add_argument("--speed", type=float, metavar="MPS", help="override the commanded speed")
    parser.add_argument("--turn", type=float, metavar="RADPS", help="override the turn rate")
    parser.add_argument("--friction", type=float, metavar="MU", help="override the ground friction")
    parser.add_argument("--stepper", choices=["exact", "quickstep"], help="override the ODE stepper")
    parser.add_argument("--iterations", type=int, help="QuickStep iterations")
    parser.add_argument("--no-plots", action="store_true", help="with --out: skip the PNG plots")
    parser.add_argument("--multiprocess", action="store_true",
                        help="run the simulator, the lower brain and the motion brain (and, for "
                        "a scenario with goal:, the upper brain) as processes in lockstep over "
                        "LCM UDP in a private network namespace (the same summary and log as in "
                        "one process)")


def _table(summary):
    rows = [k for k in KEYS + GAIT_KEYS if k in summary] + \
        [k for k in ("stand_up", "scenario", "terrain", "friction", "stepper", "controller",
                     "us_per_step",
                     "physics_us_per_step") if k in summary]
    width = max(len(k) for k in rows)
    lines = []
    for k in rows:
        v = summary[k]
        if isinstance(v, float):
            v = f"{v:.6g}"
        elif isinstance(v, list):
            v = "[" + ", ".join(f"{x:.3f}" for x in v) + "]"
        elif v is None:
            v = "n/a (the run ended before the robot stood)"
        lines.append(f"  {k:<{width}}  {v}")
    return "\n".join(lines)


def run(args):
    # --duration, --seed, --friction, --speed, --turn and --iterations are checked by the
    # simulator against the ranges of the scenario keys they override, with the same message.
    try:
        scenario = runner.resolve_scenario(args.scenario)
    except ValueError as e:
        sys.stderr.write(f"sim: {e}\n")
        return 2
    if args.multiprocess and not runner.netns_available():
        sys.stderr.write("sim: --multiprocess needs a private network namespace (unshare -n), "
                         "which this machine refuses\n")
        return 1
    err = runner.ensure_built()
    if err:
        sys.stderr.write(f"sim: {err}\n")
        return 1
    extra = []
    for flag, val in (("--duration", args.duration), ("--seed", args.seed),
                      ("--gait", args.gait), ("--speed", args.speed), ("--turn", args.turn),
                      ("--friction", args.friction), ("--stepper", args.stepper),
                      ("--iterations", args.iterations)):
        if val is not None:
            extra += [flag, str(val)]
    tmp = None
    pass_fds = ()
    if args.out:
        os.makedirs(args.out, exist_ok=True)
        log_path = os.path.join(args.out, "run.lcmlog")
    else:
        # The log is needed only for its hash: an unnamed file (O_TMPFILE) the simulator writes
        # through /dev/fd, so nothing is left in /tmp on any exit path, even SIGKILL (issue 14).
        tmp = tempfile.TemporaryFile(prefix="bluefoot_sim_")
        pass_fds = (tmp.fileno(),)
        log_path = f"/dev/fd/{tmp.fileno()}"
    progress = runner.progress_printer()
    try:
        with procs.deferred():
            rc, summary, err_text = runner.run_sim(scenario, log_path, extra, progress=progress,
                                                   pass_fds=pass_fds,
                                                   multiprocess=args.multiprocess)
        if procs.stop_signal() is not None:
            return _interrupted(args, scenario, summary, log_path, progress)
        if rc != 0 or summary is None:
            sys.stderr.write(err_text)
            return rc or 1
        if err_text:
            sys.stderr.write(err_text)
        ordered = _ordered(summary)
        if args.out and not os.path.isfile(log_path):
            # Never report a log that is not there (issue 13).
            sys.stderr.write(f"sim: the simulator wrote no log at {log_path}\n")
            return 1
        if args.out:
            with open(os.path.join(args.out, "summary.json"), "w") as f:
                json.dump(ordered, f, indent=2)
            if not args.no_plots:
                files = plots.write_plots(log_path, args.out, runner.lcmtypes_python_path(),
                                          title=summary.get("scenario", ""))
                files += gait_plots.write_gait_plots(log_path, args.out,
                                                     runner.lcmtypes_python_path(),
                                                     title=summary.get("scenario", ""))
                ordered["plots"] = files
            ordered["log"] = log_path
        if args.json:
            print(json.dumps(ordered))
        else:
            print(f"sim: scenario {os.path.relpath(scenario)}")
            print(_table(ordered))
            if args.out:
                print(f"  log and plots in {args.out}")
        return 0
    finally:
        if tmp:
            tmp.close()


def _ordered(summary):
    ordered = {k: summary[k] for k in KEYS if k in summary}
    ordered.update({k: v for k, v in summary.items() if k not in ordered})
    return ordered


def _interrupted(args, scenario, summary, log_path, progress):
    """A signal stopped the run: keep what --out asked for, marked interrupted, then raise."""
    signame = procs.signal_name(procs.stop_signal())
    if summary is None:  # the simulator ended before it could write one
        summary = {"scenario": scenario, "interrupted": True, "stopped_by": signame,
                   "sim_time_s": None}
    detail = ""
    if summary.get("interrupted") is False:
        # The signal came after the last step: the run and its summary are complete.
        detail = "the run had finished (summary complete, no plots)"
    elif summary.get("sim_time_s") is not None:
        detail = f"the run reached {summary['sim_time_s']:.3f} s of {summary.get('duration_s')} s"
    if args.out:
        summary["log"] = log_path
        with open(os.path.join(args.out, "summary.json"), "w") as f:
            json.dump(_ordered(summary), f, indent=2)
        what = "summary (interrupted)" if summary.get("interrupted") else "summary"
        detail += ("; " if detail else "") + f"log and {what} in {args.out}"
    if progress is not None:
        sys.stderr.write("\n")  # end the progress bar's line
    raise procs.Interrupted(procs.stop_signal(), detail)
