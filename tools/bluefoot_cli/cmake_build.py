"""The one way the tools configure and build: `cmake --preset` if the build tree is not configured
yet, then `cmake --build` of the named targets (everything if none). Used by `build`, `sim`,
`kin`/`model` (bluefoot_kin_tool) and `bench`."""
import os
import subprocess

from . import paths, procs


class BuildError(RuntimeError):
    pass


def configured(preset, build_dir=None):
    return os.path.exists(os.path.join(build_dir or paths.build_dir(preset), "CMakeCache.txt"))


def build(preset="host", targets=(), jobs=2, quiet=True, build_dir=None):
    """Configures `preset` if needed and builds `targets` in it (or in `build_dir`, a tree of that
    preset elsewhere). Raises BuildError saying which step failed. `quiet` hides the tools'
    output except errors."""
    out = subprocess.DEVNULL if quiet else None
    if not configured(preset, build_dir):
        r = procs.run(["cmake", "--preset", preset, "-Wno-dev"], cwd=paths.REPO, stdout=out)
        if r.returncode != 0:
            raise BuildError(f"configuring the {preset} preset failed")
    where = ["--build", build_dir] if build_dir else ["--build", "--preset", preset]
    cmd = ["cmake", *where, "-j", str(jobs)]
    if targets:
        cmd += ["--target", *targets]
    r = procs.run(cmd, cwd=paths.REPO, stdout=out)
    if r.returncode != 0:
        what = ", ".join(targets) if targets else f"the {preset} preset"
        raise BuildError(f"building {what} failed (see the compiler output above)")


def host_executable(subdir, target, build_if_missing=True):
    """Path of the host program `target` in `subdir` of the host build tree (BLUEFOOT_BUILD_DIR
    overrides the tree), built first if it is missing. Raises BuildError when it cannot be had."""
    build_dir = os.environ.get("BLUEFOOT_BUILD_DIR") or paths.build_dir("host")
    exe = os.path.join(build_dir, subdir, target)
    if not os.path.exists(exe) and build_if_missing:
        build("host", [target], build_dir=build_dir)
    if not os.path.exists(exe):
        raise BuildError(f"{exe} not found (tools/bluefoot build host)")
    return exe
