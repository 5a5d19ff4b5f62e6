"""`tools/bluefoot setup`: install what is missing, and nothing else.

Debian packages come by name from tools/setup/debian-packages.txt; Python packages go into .venv from
the pinned tools/setup/requirements.txt. Idempotent and quiet when everything is already there.
"""
import hashlib
import os
import shutil
import sys

from .. import paths, procs

NAME = "setup"
HELP = "install missing Debian packages and the Python venv (idempotent)"
NEEDS_VENV = False

PKG_LIST = os.path.join(paths.TOOLS, "setup", "debian-packages.txt")
REQUIREMENTS = os.path.join(paths.TOOLS, "setup", "requirements.txt")
STAMP = os.path.join(paths.VENV, ".bluefoot-requirements.sha256")


def add_arguments(parser):
    parser.add_argument("--quiet", action="store_true", help="print only what is installed or fails")


def _packages():
    with open(PKG_LIST) as f:
        return [ln.split("#")[0].strip() for ln in f if ln.split("#")[0].strip()]


def _installed(pkg):
    r = procs.run(["dpkg-query", "-W", "-f=${Status}", pkg], capture_output=True, text=True)
    return r.returncode == 0 and "install ok installed" in r.stdout


def _as_root(cmd):
    if os.geteuid() == 0:
        return cmd
    if shutil.which("sudo") is None:
        raise RuntimeError("not root and no sudo: run `tools/bluefoot setup` as root")
    return ["sudo"] + cmd


def _apt(missing, log):
    # With recommends, as the packages were installed when the suite was measured (docs/toolchain_notes.md 6):
    # a leaner install could pass here and fail on a fresh machine.
    env = dict(os.environ, DEBIAN_FRONTEND="noninteractive")
    log(f"setup: installing {len(missing)} Debian package(s): {' '.join(missing)}")
    procs.run(_as_root(["apt-get", "update", "-qq"]), env=env, check=False)
    r = procs.run(_as_root(["apt-get", "install", "-y", "-qq"] + missing),
                       env=env, capture_output=True, text=True)
    still = [p for p in missing if not _installed(p)]
    if still:
        sys.stderr.write(r.stdout[-4000:] + r.stderr[-4000:])
        sys.stderr.write(f"setup: FAILED to install Debian package(s): {' '.join(still)}\n")
        return 1
    return 0


def _requirements_hash():
    with open(REQUIREMENTS, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


def _base_python():
    # Debian's own interpreter when present (python3-venv is in the package list), else PATH's.
    return "/usr/bin/python3" if os.path.exists("/usr/bin/python3") else sys.executable


def _venv_current():
    if os.path.exists(paths.VENV_PYTHON) and os.path.exists(STAMP):
        with open(STAMP) as f:
            return f.read().strip() == _requirements_hash()
    return False


def _venv(log):
    want = _requirements_hash()
    if _venv_current():
        return 0
    if not os.path.exists(paths.VENV_PYTHON):
        log(f"setup: creating Python venv in {paths.VENV}")
        r = procs.run([_base_python(), "-m", "venv", paths.VENV], capture_output=True, text=True)
        if r.returncode != 0:
            sys.stderr.write(r.stdout + r.stderr + "setup: FAILED to create the venv\n")
            return 1
    log("setup: installing Python packages from tools/setup/requirements.txt")
    r = procs.run([paths.VENV_PYTHON, "-m", "pip", "install", "-q", "--disable-pip-version-check",
                        "-r", REQUIREMENTS], capture_output=True, text=True)
    if r.returncode != 0:
        sys.stderr.write(r.stdout[-4000:] + r.stderr[-4000:])
        sys.stderr.write("setup: FAILED to install the Python requirements (see pip's message above)\n")
        return 1
    with open(STAMP, "w") as f:
        f.write(want + "\n")
    return 0


def ensure(quiet=False):
    """Install what is missing; 0 on success. Prints nothing when nothing was missing."""
    log = print
    missing = [p for p in _packages() if not _installed(p)]
    venv_ok = _venv_current()
    try:
        if missing and _apt(missing, log) != 0:
            return 1
    except RuntimeError as e:
        sys.stderr.write(f"setup: {e}\n")
        return 1
    if _venv(log) != 0:
        return 1
    if not quiet:
        print("setup: everything was already installed" if not missing and venv_ok else "setup: done")
    return 0


def run(args):
    return ensure(quiet=args.quiet)
