"""`tools/bluefoot bench kinematics`: ns per call of FK/IK (all four legs), Jacobian, DLS, COG.

Builds and runs the Google Benchmark program bluefoot_kinematics_benchmark of the host preset.
"""
import json
import os
import sys

from .. import cmake_build, paths, procs

NAME = "kinematics"
HELP = "ns/call of the float32 kinematics on this host (Google Benchmark)"


def add_arguments(parser):
    parser.add_argument("--min-time", type=float, default=0.5, help="seconds per benchmark")


def run(args):
    # NaN, inf, 0 and negative times would be passed to Google Benchmark as they are (issue 13).
    if not 0 < args.min_time < float("inf"):
        sys.stderr.write("bench kinematics: --min-time must be a finite number of seconds > 0 "
                         f"(got {args.min_time})\n")
        return 2
    exe = os.path.join(paths.build_dir("host"), "firmware", "lib", "kinematics",
                       "bluefoot_kinematics_benchmark")
    try:
        cmake_build.build("host", ["bluefoot_kinematics_benchmark"], quiet=False)
    except cmake_build.BuildError as e:
        sys.stderr.write(f"bench kinematics: {e}\n")
        return 1
    if not os.path.exists(exe):
        sys.stderr.write(f"bench kinematics: {exe} was not built\n")
        return 1
    out = procs.run([exe, "--benchmark_format=json", f"--benchmark_min_time={args.min_time}"],
                         capture_output=True, text=True)
    if out.returncode != 0:
        sys.stderr.write(out.stderr)
        return out.returncode
    data = json.loads(out.stdout)
    print(f"{'benchmark':28s} {'ns/call':>10s}")
    for b in data["benchmarks"]:
        scale = {"ns": 1.0, "us": 1e3, "ms": 1e6}[b.get("time_unit", "ns")]
        print(f"{b['name']:28s} {b['cpu_time'] * scale:10.1f}")
    return 0
