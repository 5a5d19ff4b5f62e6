"""`tools/bluefoot bench gait`: what one 100 Hz step of the whole motion brain costs.

Prints (1) host CPU time per walking step (Google Benchmark, bluefoot_motion_brain_benchmark),
(2) the RM48's instructions per walking step under QEMU -icount shift=0 (the on-target test
motion_brain of the rm48 preset; cycles = instructions x the CPI of bench firmware, at 220 MHz)
against the 10 ms period and its 20 % budget, (3) the application's share of the simulator's
wall time in the default walking run and (4) that run's real-time factor with the whole SIL.
"""
import json
import os
import resource
import subprocess
import sys

from .. import cmake_build, paths
from .. import qemu
from .firmware import BUDGET, CHIPS

NAME = "gait"
HELP = "cost of one motion brain step: host time, RM48 instructions under QEMU, share of the sim"


def add_arguments(parser):
    parser.add_argument("--duration", type=float, default=60.0,
                        help="simulated seconds of the default walking run (default 60)")
    parser.add_argument("--no-build", action="store_true", help="use the programs as built")


def _build(preset, targets):
    try:
        cmake_build.build(preset, targets, quiet=False)
    except cmake_build.BuildError as e:
        sys.stderr.write(f"bench gait: {e}\n")
        return False
    return True


def run(args):
    host = paths.build_dir("host")
    bench = os.path.join(host, "firmware", "apps", "motion_brain",
                         "bluefoot_motion_brain_benchmark")
    sim = os.path.join(host, "sim", "bluefoot_sim")
    elf = os.path.join(paths.build_dir("rm48"), "target_tests", "motion_brain.elf")
    if not args.no_build:
        if not _build("host", ["bluefoot_motion_brain_benchmark", "bluefoot_sim"]):
            sys.stderr.write("bench gait: building the host programs failed\n")
            return 1
        if not _build("rm48", ["target_test_motion_brain"]):
            sys.stderr.write("bench gait: building the rm48 on-target test failed "
                             "(configure it first: tools/bluefoot build rm48)\n")
            return 1
    out = subprocess.run([bench, "--benchmark_format=json", "--benchmark_min_time=0.5"],
                         capture_output=True, text=True)
    if out.returncode != 0:
        sys.stderr.write(out.stderr)
        return 1
    b = json.loads(out.stdout)["benchmarks"][0]
    scale = {"ns": 1e-3, "us": 1.0, "ms": 1e3}[b.get("time_unit", "ns")]
    host_us = b["cpu_time"] * scale

    _machine, label, clk, period, cpi, why = CHIPS["rm48"]
    rc, lines = qemu.run_qemu("r5", elf, icount=True)
    parsed = qemu.parse(lines)
    instr = parsed["bench"].get("motion_brain_step_trot") if rc == 0 else None
    if instr is None:
        sys.stderr.write("\n".join(lines) + "\nbench gait: the QEMU run failed\n")
        return 1
    rm48_us = instr * cpi / clk * 1e6

    scenario = os.path.join(paths.REPO, "sim", "scenarios", "trot_flat.yaml")
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    r = subprocess.run([sim, "--scenario", scenario, "--duration", str(args.duration), "--json"],
                       capture_output=True, text=True)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu_s = (after.ru_utime + after.ru_stime) - (before.ru_utime + before.ru_stime)
    if r.returncode != 0:
        sys.stderr.write(r.stderr)
        return 1
    s = json.loads(r.stdout)
    fw = s["firmware"]
    share = fw["app_wall_s"] / s["wall_time_s"] if s["wall_time_s"] > 0 else 0.0

    frac = rm48_us * 1e-6 / period
    print("\nmotion brain, one 100 Hz step while trotting at 100 mm/s")
    print(f"  host CPU time per step          {host_us:10.2f} us   (Google Benchmark)")
    print(f"  {label} instructions per step  {instr:10d}      (QEMU -icount shift=0)")
    print(f"  {label} time per step          {rm48_us:10.1f} us   at {clk / 1e6:.0f} MHz, CPI {cpi}"
          f" ({why})")
    print(f"  share of the 10 ms period        {100 * frac:10.2f} %    (budget {100 * BUDGET:.0f} %:"
          f" {'met' if frac <= BUDGET else 'EXCEEDED'})")
    print(f"  share of the simulator's time    {100 * share:10.2f} %    (app {fw['app_us_per_step']:.2f}"
          f" us per step in SIL; sim {s['us_per_step']:.1f} us per 1 ms step)")
    print(f"  real-time factor, default walk   {s['real_time_factor']:10.2f} x   ({args.duration:g} s "
          f"trot_flat, whole SIL: physics, sensors, links, TM4C stand-in, log; wall clock)")
    print(f"  real-time factor, CPU time       {args.duration / cpu_s:10.2f} x   (the same run's "
          f"CPU seconds: what an unloaded core would give)")
    return 0 if frac <= BUDGET else 1
