"""The one way the tools configure and build: `cmake --preset` if the build tree is not configured
yet, then `cmake --build` of the named targets (everything if none). Used by `build`, `sim`,
`kin`/`model` (bluefoot_kin_tool) and `bench`."""
import os
import subprocess

from . import paths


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
        r = subprocess.run(["cmake", "--preset", preset, "-Wno-dev"], cwd=paths.REPO, stdout=out)
        if r.returncode != 0:
            raise BuildError(f"configuring the {preset} preset failed")
    where = ["--build", build_dir] if build_dir else ["--build", "--preset", preset]
    cmd = ["cmake", *where, "-j", str(jobs)]
    if targets:
        cmd += ["--target", *targets]
    r = subprocess.run(cmd, cwd=paths.REPO, stdout=out)
    if r.returncode != 0:
        what = ", ".join(targets) if targets else f"the {preset} preset"
        raise BuildError(f"building {what} failed (see the compiler output above)")
