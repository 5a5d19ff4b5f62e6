"""Where things are in the repository and its build trees."""
import os

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
TOOLS = os.path.join(REPO, "tools")
VENV = os.path.join(REPO, ".venv")
VENV_PYTHON = os.path.join(VENV, "bin", "python")
# BLUEFOOT_BUILD_ROOT: another root of the preset build trees (tests use stand-in trees there).
BUILD = os.environ.get("BLUEFOOT_BUILD_ROOT") or os.path.join(REPO, "build")
PRESETS = ("host", "host-asan", "tm4c123", "rm48")


def build_dir(preset: str) -> str:
    """The binary directory CMakePresets.json gives `preset`."""
    return os.path.join(BUILD, preset)


def in_venv() -> bool:
    return os.path.realpath(os.sys.prefix) == os.path.realpath(VENV)


def path_arg(text: str) -> str:
    """argparse type of every path argument: an empty one ("") is an error, never "not given"."""
    if text == "":
        import argparse

        raise argparse.ArgumentTypeError("an empty path names no file")
    return text
