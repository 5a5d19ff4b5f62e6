"""`tools/bluefoot build`: configure and build one or more CMake presets.

`build firmware` builds both chip presets and prints their size tables (see firmware docs).
"""
import subprocess
import sys

from .. import paths, procs

NAME = "build"
HELP = "configure and build: host, host-asan, tm4c123, rm48, firmware (both chips) or all"
NEEDS_VENV = True

GROUPS = {
    "firmware": ["tm4c123", "rm48"],
    "all": ["host", "tm4c123", "rm48"],
}


def add_arguments(parser):
    parser.add_argument("what", nargs="*", default=["host"],
                        help="presets or groups (default: host); groups: firmware, all")
    parser.add_argument("-j", "--jobs", type=int, default=2, help="parallel build jobs (default 2)")


def expand(names):
    out = []
    for n in names:
        for p in GROUPS.get(n, [n]):
            if p not in paths.PRESETS:
                raise SystemExit(f"build: unknown preset or group '{n}' (know: "
                                 f"{', '.join(list(paths.PRESETS) + list(GROUPS))})")
            if p not in out:
                out.append(p)
    return out


def build_preset(preset, jobs=2):
    """Configure (if needed) and build `preset`; returns the exit code."""
    r = procs.run(["cmake", "--preset", preset, "-Wno-dev"], cwd=paths.REPO,
                  stdout=subprocess.DEVNULL if _configured(preset) else None)
    if r.returncode != 0:
        sys.stderr.write(f"build: configuring preset '{preset}' failed\n")
        return r.returncode
    r = procs.run(["cmake", "--build", "--preset", preset, "-j", str(jobs)], cwd=paths.REPO)
    if r.returncode != 0:
        sys.stderr.write(f"build: building preset '{preset}' failed\n")
    return r.returncode


def _configured(preset):
    import os
    return os.path.exists(os.path.join(paths.build_dir(preset), "CMakeCache.txt"))


def after_build_hooks(preset):
    """Reports that belong to a finished build (firmware size table), if the build provides one."""
    try:
        from . import firmware_report  # provided by the firmware images work
    except ImportError:
        return 0
    return firmware_report.report(preset)


def run(args):
    for preset in expand(args.what):
        rc = build_preset(preset, args.jobs)
        if rc != 0:
            return rc
        if preset in ("tm4c123", "rm48"):
            rc = after_build_hooks(preset)
            if rc != 0:
                return rc
    return 0
