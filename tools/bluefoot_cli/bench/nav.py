"""`tools/bluefoot bench nav`: the navigation success rate and SPL over many seeds (issue 12).

Runs bluefoot_nav_sim (the walking robot with the upper brain in the loop) on a nav_* scenario for
seeds 1..N (default: nav_random, 50 seeds), several runs at a time, and prints one row per seed
and the summary: success rate (goal within 0.15 m, no fall), mean SPL, mean time to the goal and
the upper brain's CPU per simulated second. Exit 1 when the success rate is under --min-success.
"""
import concurrent.futures
import json
import os
import sys

from .. import cmake_build, paths, procs
from ..simtools import runner

NAME = "nav"
HELP = "navigation success rate and mean SPL over seeds (nav_random, 50 seeds)"


def add_arguments(parser):
    parser.add_argument("--scenario", default="nav_random", help="a nav_* scenario (default nav_random)")
    parser.add_argument("--seeds", type=int, default=50, help="seeds 1..N (default 50)")
    parser.add_argument("--jobs", type=int, default=2, help="runs at a time (default 2)")
    parser.add_argument("--min-success", type=float, default=0.9,
                        help="fail below this success rate (default 0.9, the issue's goal)")
    parser.add_argument("--json", action="store_true", help="print the per-seed results as JSON")
    parser.add_argument("--multiprocess", action="store_true",
                        help="each run in four lockstep processes, the upper brain the fourth "
                        "(docs/upper_brain.md, 'As its own process'), each in its own network "
                        "namespace")


def _one(exe, scenario, seed, multiprocess=False):
    cmd = [exe, "--scenario", scenario, "--seed", str(seed), "--json"]
    if multiprocess:
        cmd = runner.in_private_netns(cmd + ["--multiprocess"])
    r = procs.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        return {"seed": seed, "error": r.stderr.strip() or f"exit {r.returncode}"}
    return json.loads(r.stdout)


def run(args):
    if args.seeds < 1 or args.jobs < 1 or not 0.0 <= args.min_success <= 1.0:
        sys.stderr.write("bench nav: --seeds and --jobs must be >= 1, --min-success in [0, 1]\n")
        return 2
    try:
        scenario = runner.resolve_scenario(args.scenario)
    except ValueError as e:
        sys.stderr.write(f"bench nav: {e}\n")
        return 2
    try:
        cmake_build.build("host", ["bluefoot_nav_sim"])
    except cmake_build.BuildError as e:
        sys.stderr.write(f"bench nav: {e}\n")
        return 1
    exe = os.path.join(paths.build_dir("host"), "upper_brain", "bluefoot_nav_sim")
    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        results = list(pool.map(lambda s: _one(exe, scenario, s, args.multiprocess),
                                range(1, args.seeds + 1)))
    if args.json:
        print(json.dumps(results))
        return 0
    print(f"Navigation, {os.path.relpath(scenario)}, seeds 1..{args.seeds} "
          "(walking robot, upper brain in the loop):")
    print("| seed | boxes | reached | time to goal s | path m | shortest m | SPL | falls | "
          "upper CPU % of one core |")
    print("|---|---|---|---|---|---|---|---|---|")
    ok = [r for r in results if "error" not in r]
    for r in results:
        if "error" in r:
            print(f"| {r['seed']} | error: {r['error'][:60]} | | | | | | | |")
            continue
        t = r["time_to_goal_s"]
        print(f"| {r['seed']} | {r['obstacles']} | {'yes' if r['goal_reached'] else 'NO'} | "
              f"{'' if t is None else f'{t:.1f}'} | {r['path_length_m']:.2f} | "
              f"{r['shortest_path_m'] or 0:.2f} | {r['spl']:.3f} | {r['falls']} | "
              f"{100 * r['upper']['cpu_share_one_core']:.1f} |")
    n = len(results)
    reached = [r for r in ok if r["goal_reached"]]
    rate = len(reached) / n
    spl = sum(r["spl"] for r in ok) / n
    times = [r["time_to_goal_s"] for r in reached]
    cpu = [r["upper"]["cpu_share_one_core"] for r in ok]
    print()
    print(f"success rate {100 * rate:.1f} % ({len(reached)}/{n}), mean SPL {spl:.3f}, "
          f"mean time to goal {sum(times) / max(1, len(times)):.1f} s, "
          f"upper brain CPU {100 * sum(cpu) / max(1, len(cpu)):.1f} % of one core, "
          f"wall {sum(r['wall_time_s'] for r in ok):.1f} s for "
          f"{sum(r['sim_time_s'] for r in ok):.1f} simulated s "
          f"({'four processes' if args.multiprocess else 'one process'} each) "
          f"(goal: success >= {100 * args.min_success:.0f} %)")
    return 0 if rate >= args.min_success and len(ok) == n else 1
