"""`tools/bluefoot bench upper`: per-call costs of the upper brain and its CPU share in SIL.

From the Google Benchmark program upper_benchmark (CPU time of the benchmark thread: on a shared
machine wall time also counts the others), against the issue's budgets; then one SIL run of
bluefoot_upper (the trunk walking over the stairs, 10 Hz URG, 30 fps camera) with the CPU the
upper brain's own work took and what the whole process took (the latter includes the simulated
devices: ray casting the LIDAR and the camera, which the robot does not do).
"""
import json
import os
import resource
import sys
import tempfile

from .. import cmake_build, paths, procs
from ..commands import upper as upper_cmd

NAME = "upper"
HELP = "per-call costs of LIDAR parsing, map fusion, foothold query, goal tracking; SIL CPU share"

ROWS = [  # benchmark, what, budget (us per call) or None
    ("BM_ScipParseFullScan", "SCIP parse of one full URG scan (2.2 kB)", None),
    ("BM_Xv11ParseTurn", "XV-11 parse of one turn (90 packets, 1980 B)", None),
    ("BM_ScanProjection", "scan -> 3D points, pose per beam (682 beams)", None),
    ("BM_FuseUrgScan", "one URG scan fused into the map (projection, PCL outliers, fusion)", 2000.0),
    ("BM_FootholdCost", "one foothold cost", None),
    ("BM_BestFoothold", "foothold query (best within 4 cm)", 1000.0),
    ("BM_BestFootholdOnSurface", "foothold query on the MLS surface (what the node uses)", 1000.0),
    ("BM_SurfaceWindow", "surface of one 9 x 9 cm window (MLS normal, curvature)", None),
    ("BM_SurfaceWindowMesh", "the same with its greedy projection mesh", None),
    ("BM_MapMessage", "lcmt_elevation_map built and encoded (202 kB)", None),
    ("BM_DetectAndTrack640x480", "goal detection + Kalman, one 640x480 frame", 1e6 / 30.0),
    ("BM_RenderFrame", "SIL camera: ray-cast render of one frame (not on the robot)", None),
]


def add_arguments(parser):
    parser.add_argument("--min-time", type=float, default=0.5, help="seconds per benchmark")
    parser.add_argument("--sil-seconds", type=float, default=10.0,
                        help="length of the SIL run for the CPU share (0: skip)")
    parser.add_argument("--walk-seed", type=int, default=1,
                        help="nav_random seed of the walking run for the CPU share (0: skip)")


def run(args):
    if not 0 < args.min_time < float("inf") or not 0 <= args.sil_seconds < float("inf"):
        sys.stderr.write("bench upper: --min-time must be > 0 and --sil-seconds >= 0\n")
        return 2
    exe = os.path.join(paths.build_dir("host"), "upper_brain", "upper_benchmark")
    built = upper_cmd.build()
    try:
        if built:
            cmake_build.build("host", ["upper_benchmark"])
    except cmake_build.BuildError:
        built = False
    if not built or not os.path.exists(exe):
        sys.stderr.write("bench upper: building failed\n")
        return 1
    out = procs.run([exe, "--benchmark_format=json", f"--benchmark_min_time={args.min_time}"],
                    capture_output=True, text=True)
    if out.returncode != 0:
        sys.stderr.write(out.stderr)
        return out.returncode
    res = {}
    for b in json.loads(out.stdout)["benchmarks"]:
        scale = {"ns": 1e-3, "us": 1.0, "ms": 1e3}[b.get("time_unit", "us")]
        res[b["name"]] = b["cpu_time"] * scale
    ok = True
    print("Upper brain, one core of this machine, CPU time per call:")
    print("| what | us per call | budget | |")
    print("|---|---|---|---|")
    for name, what, budget in ROWS:
        us = res.get(name)
        if us is None:
            print(f"| {what} | missing | | |")
            ok = False
            continue
        verdict = "" if budget is None else ("ok" if us <= budget else "OVER")
        ok = ok and verdict != "OVER"
        extra = f" ({1e6 / us:.0f} fps)" if name == "BM_DetectAndTrack640x480" else ""
        print(f"| {what} | {us:.1f}{extra} | {'' if budget is None else f'{budget:.0f}'} | {verdict} |")
    if args.sil_seconds > 0:
        with tempfile.TemporaryDirectory() as d:
            before = resource.getrusage(resource.RUSAGE_CHILDREN)
            r = procs.run([upper_cmd.exe_path(), "--sil", "--duration", repr(args.sil_seconds),
                           "--lcm", "memq://", "--out", d], capture_output=True, text=True)
            after = resource.getrusage(resource.RUSAGE_CHILDREN)
            if r.returncode != 0:
                sys.stderr.write(r.stderr)
                return r.returncode
            s = json.loads(r.stdout)
        cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
        own = (s["fuse_ms_per_scan"] * s["scans"] + s["vision_ms_per_frame"] * s["frames"]) / 1e3
        wall = s["duration_s"]
        print()
        print(f"SIL run, {wall:.1f} s walking over the stairs ({s['scans']} URG scans, "
              f"{s['frames']} camera frames, {s['maps_published']} maps at {s['map_hz']:.1f} Hz):")
        print("| share of one core | % |")
        print("|---|---|")
        print(f"| upper brain's own work (map fusion + goal tracking) | {100 * own / wall:.1f} |")
        print(f"| whole process (with the simulated devices' ray casting) | {100 * cpu / wall:.1f} |")
        print(f"(goal: under 60 % of the ODROID's four cores = 240 % of one; measured here on one "
              f"core of this machine, not an ODROID)")
    if args.walk_seed > 0:
        # The whole upper brain (drivers, map, planner, field, tracking) on the walking robot:
        # bluefoot_nav_sim's thread CPU per simulated second, the camera's rendering excluded.
        try:
            cmake_build.build("host", ["bluefoot_nav_sim"])
        except cmake_build.BuildError:
            sys.stderr.write("bench upper: building bluefoot_nav_sim failed\n")
            return 1
        nav = os.path.join(paths.build_dir("host"), "upper_brain", "bluefoot_nav_sim")
        scen = os.path.join(paths.REPO, "sim", "scenarios", "nav_random.yaml")
        r = procs.run([nav, "--scenario", scen, "--seed", str(args.walk_seed), "--json"],
                      capture_output=True, text=True)
        if r.returncode != 0:
            sys.stderr.write(r.stderr)
            return r.returncode
        s = json.loads(r.stdout)
        u = s["upper"]
        print()
        print(f"Walking robot (nav_random seed {args.walk_seed}, {s['sim_time_s']:.1f} s simulated, "
              f"{u['scans']} URG scans, {u['frames']} camera frames, {u['commands']} commands):")
        print("| share of one core while walking | % |")
        print("|---|---|")
        print(f"| whole upper brain (drivers, map, planner, field, goal tracking) | "
              f"{100 * u['cpu_share_one_core']:.1f} |")
        print(f"| of which scan fusion ({u['fuse_ms_per_scan']:.2f} ms per scan) | "
              f"{100 * u['fuse_ms_per_scan'] * u['scans'] / 1e3 / s['sim_time_s']:.1f} |")
    return 0 if ok else 1
