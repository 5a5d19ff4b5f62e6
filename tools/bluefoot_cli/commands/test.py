"""`tools/bluefoot test`: set up what is missing, build host and chip targets, run every ctest suite.

This is the command CI runs (.ci/run). Nothing is skipped silently: a suite that cannot be built or
run fails the command.
"""
import os
import sys
import time

from .. import paths, procs
from . import build

NAME = "test"
HELP = "set up, build host + host-asan + tm4c123 + rm48, and run the whole ctest suite"
NEEDS_VENV = True

# host-asan: the same host suite built Debug with AddressSanitizer and UBSan, so a memory error in
# any C++ code (simulator, tools, firmware on the host) fails CI, not only in the fuzz target.
SUITES = ["host", "host-asan", "tm4c123", "rm48"]


def add_arguments(parser):
    parser.add_argument("-j", "--jobs", type=int, default=2, help="parallel jobs (default 2)")
    parser.add_argument("-R", "--regex", help="only tests matching this ctest regex")
    parser.add_argument("--preset", action="append", choices=SUITES,
                        help="only these presets (repeatable; default: all four)")


def run(args):
    presets = args.preset or SUITES
    t0 = time.monotonic()
    results = []
    for preset in presets:
        rc = build.build_preset(preset, args.jobs)
        if rc == 0 and preset in ("tm4c123", "rm48"):
            rc = build.after_build_hooks(preset)
        if rc != 0:
            results.append((preset, "build failed"))
            continue
        cmd = ["ctest", "--preset", preset, "-j", str(args.jobs), "--no-tests=error"]
        if args.regex:
            cmd += ["-R", args.regex]
        env = dict(os.environ, BLUEFOOT_VENV_PYTHON=paths.VENV_PYTHON)
        r = procs.run(cmd, cwd=paths.REPO, env=env)
        results.append((preset, "passed" if r.returncode == 0 else "FAILED"))
    print(f"\nbluefoot test: {time.monotonic() - t0:.0f} s")
    for preset, status in results:
        print(f"  {preset:10s} {status}")
    return 0 if all(s == "passed" for _, s in results) else 1
