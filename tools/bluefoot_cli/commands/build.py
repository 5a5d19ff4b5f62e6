"""`tools/bluefoot build`: configure and build one or more CMake presets.

`build firmware` builds both chip presets and prints their size tables (see firmware docs).
"""
import sys

from .. import cmake_build, paths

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
    try:
        cmake_build.build(preset, jobs=jobs, quiet=False)
    except cmake_build.BuildError as e:
        sys.stderr.write(f"build: {e}\n")
        return 1
    return 0


def after_build_hooks(preset):
    """Reports that belong to a finished build (firmware size table), if the build provides one."""
    from .. import firmware_report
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
