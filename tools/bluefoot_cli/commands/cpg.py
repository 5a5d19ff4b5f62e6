"""`tools/bluefoot cpg`: the CPG library alone, from a seeded random state, and its locking.

Runs bluefoot_cpg_tool (the firmware's float32 CPG built for the host) at the motion brain's
100 Hz: every y drawn uniformly in [-2, 2] from --seed, the gait's pattern locks, and the command
prints the settled phase offsets (legs FL, RL, RR, FR, each relative to FL, in [0, 1)), the lock
time (after which every offset stays within 0.02 of its final value), the amplitude and the
period. With --switch-at S --to GAIT the gait changes at S s and the same is reported for the new
gait (its lock time counted from S). docs/gait.md explains the measurement.
"""
import json
import math
import os
import sys

from .. import cmake_build, procs

NAME = "cpg"
HELP = "run the CPG alone from a seeded random start: phase offsets, lock time, amplitude, period"
NEEDS_VENV = False
TARGET = "bluefoot_cpg_tool"
GAITS = ("trot", "walk")


def add_arguments(parser):
    parser.add_argument("--gait", choices=GAITS, required=True, help="gait to lock")
    parser.add_argument("--seed", type=int, default=1, help="seed of the random start (>= 0)")
    parser.add_argument("--duration", type=float, default=30.0, metavar="S",
                        help="simulated seconds (default 30)")
    parser.add_argument("--speed", type=float, default=0.1, metavar="MPS",
                        help="commanded speed, sets the stride frequency (default 0.1 m/s)")
    parser.add_argument("--switch-at", type=float, metavar="S", help="change gait at S seconds")
    parser.add_argument("--to", choices=GAITS, help="gait to change to (with --switch-at)")
    parser.add_argument("--json", action="store_true", help="print JSON")


def executable(build=True):
    """The tool in the host build tree (BLUEFOOT_BUILD_DIR overrides); built if missing."""
    try:
        return cmake_build.host_executable(os.path.join("tools", "cpg_cli"), TARGET,
                                            build_if_missing=build)
    except cmake_build.BuildError as e:
        raise FileNotFoundError(str(e)) from None


def _error(msg):
    sys.stderr.write(f"cpg: {msg}\n")
    return 2


def _check(args):
    if not 0 <= args.seed < 2**64:
        return "--seed must be in 0 .. 2^64 - 1"
    if not math.isfinite(args.duration) or not 0 < args.duration <= 3600:
        return "--duration must be in (0, 3600] seconds"
    if not math.isfinite(args.speed) or not 0 <= args.speed <= 1:
        return "--speed must be in [0, 1] m/s"
    if (args.switch_at is None) != (args.to is None):
        return "--switch-at and --to go together"
    if args.switch_at is not None and (not math.isfinite(args.switch_at)
                                       or not 0 < args.switch_at < args.duration):
        return "--switch-at must be inside (0, --duration)"
    return None


def _segment(seg):
    keys = ("gait", "phase_offsets", "pattern", "lock_time_s", "locked", "amplitude", "period_s",
            "duty_factor")
    return {k: seg[k] for k in keys}


def report(args):
    """Runs the tool and returns the command's result as a dict."""
    cmd = [executable(), "--gait", args.gait, "--seed", str(args.seed),
           "--duration", repr(args.duration), "--speed", repr(args.speed)]
    if args.switch_at is not None:
        cmd += ["--switch-at", repr(args.switch_at), "--to", args.to]
    r = procs.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        raise ValueError(r.stderr.strip().replace("bluefoot_cpg_tool: ", "").splitlines()[0])
    raw = json.loads(r.stdout)
    out = {"seed": raw["seed"], "duration_s": raw["duration_s"], "speed_mps": raw["speed_mps"],
           "frequency_hz": raw["frequency_hz"], "legs": ["FL", "RL", "RR", "FR"]}
    out.update(_segment(raw["initial"]))
    if "after_switch" in raw:
        out["switch"] = dict(at_s=raw["after_switch"]["start_s"], **_segment(raw["after_switch"]))
    return out


def _text(res):
    lines = []

    def seg(title, s):
        offs = " ".join(f"{x:.4f}" for x in s["phase_offsets"])
        lock = f"{s['lock_time_s']:.2f} s" if s["locked"] else "not locked"
        lines.append(f"{title}: {s['gait']}")
        lines.append(f"  phase offsets FL RL RR FR: {offs}  (pattern "
                     f"{' '.join(f'{x:g}' for x in s['pattern'])})")
        lines.append(f"  lock time: {lock}")
        lines.append(f"  amplitude: {s['amplitude']:.4f}  period: {s['period_s']:.4f} s  "
                     f"duty factor: {s['duty_factor']:g}")

    lines.append(f"CPG from seed {res['seed']}, {res['duration_s']:g} s at "
                 f"{res['speed_mps']:g} m/s ({res['frequency_hz']:g} Hz)")
    seg("gait", res)
    if "switch" in res:
        seg(f"after the switch at {res['switch']['at_s']:g} s (lock time from the switch)",
            res["switch"])
    return "\n".join(lines) + "\n"


def run(args):
    bad = _check(args)
    if bad:
        return _error(bad)
    try:
        res = report(args)
    except (ValueError, FileNotFoundError) as e:
        return _error(str(e))
    sys.stdout.write(json.dumps(res, indent=2) + "\n" if args.json else _text(res))
    return 0 if res["locked"] and res.get("switch", {"locked": True})["locked"] else 1
