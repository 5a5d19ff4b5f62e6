"""Argument parsing and dispatch. Each command is a module in bluefoot_cli/commands/ with

    NAME = "sim"            # the sub-command word
    HELP = "one line"       # shown by `tools/bluefoot --help`
    NEEDS_VENV = True       # re-run inside .venv (after set-up) before run() is called
    def add_arguments(parser): ...
    def run(args) -> int: ...
"""
import argparse
import importlib
import os
import pkgutil
import re
import sys

from . import paths, procs
from .commands import __path__ as _commands_path


def load_modules(package_path, package):
    """The modules of `package` that define NAME (sub-commands, benchmarks), in name order."""
    mods = []
    for info in sorted(pkgutil.iter_modules(package_path), key=lambda m: m.name):
        mod = importlib.import_module(f"{package}.{info.name}")
        if hasattr(mod, "NAME"):
            mods.append(mod)
    return mods


def _load_commands():
    return load_modules(_commands_path, "bluefoot_cli.commands")


# argparse takes only "-5" and "-.5" for negative numbers; "-1e-3", "-inf" and a list such as
# "-0.1,0.2,0" would be read as unknown options. This matcher accepts every value the commands
# parse as numbers (float(), int(x, 0), comma-separated lists of them).
_NUMBER = r"(?:\d+\.?\d*(?:[eE][-+]?\d+)?|\.\d+(?:[eE][-+]?\d+)?|0[xX][0-9a-fA-F]+|inf(?:inity)?|nan)"
NEGATIVE_NUMBER = re.compile(rf"^-{_NUMBER}(?:,\s*-?{_NUMBER})*,?$", re.IGNORECASE)


def accept_negative_numbers(parser):
    """Makes `parser` and every sub-parser below it take any negative number as a value."""
    parser._negative_number_matcher = NEGATIVE_NUMBER
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            for child in action.choices.values():
                accept_negative_numbers(child)
    return parser


def build_parser(mods):
    parser = argparse.ArgumentParser(
        prog="tools/bluefoot",
        description="BlueFoot quadruped: set-up, build, simulation, tests and tools.",
    )
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for mod in mods:
        p = sub.add_parser(mod.NAME, help=mod.HELP, description=mod.HELP)
        mod.add_arguments(p)
        p.set_defaults(_module=mod)
    return accept_negative_numbers(parser)


def main(argv):
    """Runs one command; SIGTERM, SIGINT or SIGHUP stop it and what it started (procs.py): one
    line on stderr, exit status 128 + signal."""
    procs.install()
    try:
        return _main(argv)
    except procs.Interrupted as e:
        procs.finish()
        name = argv[0] if argv and not argv[0].startswith("-") else ""
        sys.stderr.write(e.line(name) + "\n")
        return e.exit_code


def _main(argv):
    mods = _load_commands()
    parser = build_parser(mods)
    if not argv:
        parser.print_help()
        return 2
    args = parser.parse_args(argv)
    mod = getattr(args, "_module", None)
    if mod is None:
        parser.print_help()
        return 2
    if getattr(mod, "NEEDS_VENV", False) and not paths.in_venv():
        from .commands import setup

        rc = setup.ensure(quiet=True)
        if rc != 0:
            return rc
        os.execv(paths.VENV_PYTHON, [paths.VENV_PYTHON, os.path.join(paths.TOOLS, "bluefoot")] + argv)
    try:
        return mod.run(args)
    except BrokenPipeError:
        # The reader went away (`... | head`): not an error of ours; silence the flush at exit.
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 0
    except OSError as e:
        # A file or directory the user named cannot be read or written: say which, no traceback.
        where = f": {e.filename}" if e.filename else ""
        sys.stderr.write(f"tools/bluefoot {mod.NAME}: {e.strerror or e}{where}\n")
        return 1
