"""`tools/bluefoot bench sim`: microseconds per 1 ms simulator step on the standing scenario.

Physics alone (World::step, per ODE stepper) and everything (physics, sensors, harness, LCM
publishing and the event log), from the Google Benchmark program bluefoot_sim_benchmark; then a
whole 60 s default run of bluefoot_sim with where its time goes.
"""
import json
import os
import sys

from .. import cmake_build, paths, procs
from ..simtools import runner

NAME = "sim"
HELP = "us per 1 ms step of the simulator (physics alone, everything) and the real-time factor"

GOAL_US = 25.0  # issue 4: 40x real time, everything included
DURATION_MIN_S, DURATION_MAX_S = 0.001, 86400.0  # kMinDuration_s, kMaxDuration_s


def add_arguments(parser):
    parser.add_argument("--min-time", type=float, default=1.0, help="seconds per benchmark")
    parser.add_argument("--duration", type=float, default=60.0,
                        help="simulated seconds of the whole default run (default 60)")
    parser.add_argument("--update-doc", action="store_true",
                        help="also write the tables into docs/simulator.md (Measurements)")


DOC = os.path.join(paths.REPO, "docs", "simulator.md")
BEGIN = "<!-- bench sim: begin (tools/bluefoot bench sim --update-doc writes this block) -->"
END = "<!-- bench sim: end -->"


def replace_block(text, lines, date):
    """`text` with the block between BEGIN and END replaced by `lines` (ValueError if missing)."""
    i, j = text.find(BEGIN), text.find(END)
    if i < 0 or j < i:
        raise ValueError(f"{DOC} has no '{BEGIN}' ... '{END}' block")
    block = [BEGIN, f"Measured {date} by `tools/bluefoot bench sim` (CPU time of one core; on a "
             "shared machine repeated runs vary by 10-30 %):", "", "```", *lines, "```", END]
    return text[:i] + "\n".join(block) + text[j + len(END):]


def update_doc(lines):
    import datetime

    with open(DOC, encoding="utf-8") as f:
        text = f.read()
    date = datetime.date.today().isoformat()
    with open(DOC, "w", encoding="utf-8") as f:
        f.write(replace_block(text, [ln for ln in lines if ln is not None], date))


def _stepper(iters):
    return "exact (dWorldStep)" if iters == 0 else f"QuickStep, {iters} iterations"


def run(args):
    import math

    if not (math.isfinite(args.min_time) and args.min_time > 0):
        sys.stderr.write(f"bench sim: --min-time: expected a number (s) > 0, got {args.min_time}\n")
        return 2
    # The range of the scenario key it overrides (sim/scenario/scenario.h), checked before the
    # benchmarks run rather than after.
    if not (math.isfinite(args.duration) and DURATION_MIN_S <= args.duration <= DURATION_MAX_S):
        sys.stderr.write(f"bench sim: --duration (scenario key 'duration_s'): expected a number "
                         f"(s) in [{DURATION_MIN_S:g}, {DURATION_MAX_S:g}], got {args.duration}\n")
        return 2
    exe = os.path.join(paths.build_dir("host"), "sim", "bluefoot_sim_benchmark")
    err = runner.ensure_built()
    if err is None:
        try:
            cmake_build.build("host", ["bluefoot_sim_benchmark"])
        except cmake_build.BuildError as e:
            err = str(e)
    if err or not os.path.exists(exe):
        sys.stderr.write(f"bench sim: {err or 'building the simulator benchmark failed'}\n")
        return 1
    out = procs.run([exe, "--benchmark_format=json", f"--benchmark_min_time={args.min_time}"],
                         capture_output=True, text=True)
    if out.returncode != 0:
        sys.stderr.write(out.stderr)
        return out.returncode
    lines = []

    def say(text=""):
        print(text)
        lines.extend(text.split("\n"))

    rows = {}
    air = {}
    for b in json.loads(out.stdout)["benchmarks"]:
        name, arg = b["name"].split("/")[:2]
        value = int(arg.split(":")[1])
        scale = {"ns": 1e-3, "us": 1.0, "ms": 1e3}[b.get("time_unit", "us")]
        # CPU time of the benchmark thread: on a shared machine wall time also counts the others.
        if name == "BM_ExactStepInTheAir":
            air[value] = b["cpu_time"] * scale
        elif name == "BM_PhysicsStepLcpContacts":
            air["lcp"] = b["cpu_time"] * scale
        else:
            rows.setdefault(value, {})[name] = b["cpu_time"] * scale
    say("Standing scenario (sim/scenarios/stand_flat.yaml), one 1 ms step, one core, CPU time:")
    say(f"  {'stepper':28s} {'physics us':>11s} {'everything us':>14s} {'real-time x':>12s}")
    for iters in sorted(rows, key=lambda i: (i != 0, -i)):
        p = rows[iters].get("BM_PhysicsStep", float("nan"))
        f = rows[iters].get("BM_FullStep", float("nan"))
        say(f"  {_stepper(iters):28s} {p:11.1f} {f:14.1f} {1000.0 / f:12.1f}")
    say(f"  goal: at most {GOAL_US:.0f} us per step, everything included (40x real time)")
    if air:
        say("Exact step (dWorldStep) by constraint rows, CPU time:")
        say(f"  {'in the air, 16 hinges x 5 rows (servos limp)':56s} {air.get(0, float('nan')):8.1f} us")
        say(f"  {'in the air, + 16 servo rows (96 rows)':56s} {air.get(1, float('nan')):8.1f} us")
        standing_exact = rows.get(0, {}).get("BM_PhysicsStep", float("nan"))
        lcp = air.get("lcp", float("nan"))
        say(f"  {'standing, + 4 foot contacts as 12 bounded LCP rows':56s} {lcp:8.1f} us")
        say(f"  {'standing, sticking feet as 12 unbounded rows (default)':56s} {standing_exact:8.1f} us")
    scenario = runner.resolve_scenario(None)
    rc, s, err_text = runner.run_sim(scenario, "/dev/null", ["--duration", str(args.duration)])
    if rc != 0 or s is None:
        sys.stderr.write(err_text)
        return rc or 1
    say(f"\nWhole default run, {s['sim_time_s']:.0f} s simulated ({s['stepper']}): "
          f"{s['wall_time_s']:.2f} s wall, {s['real_time_factor']:.1f}x real time, "
          f"{s['us_per_step']:.1f} us per step:")
    for key, label in (("physics_us_per_step", "physics (World::step)"),
                       ("sensors_us_per_step", "sensors (IMU, LIDAR, battery, feedback)"),
                       ("harness_log_us_per_step", "harness, LCM and the log")):
        say(f"  {label:42s} {s[key]:8.2f} us")
    if args.update_doc:
        update_doc(lines)
        print(f"\nbench sim: wrote the measurements into {DOC}")
    return 0
