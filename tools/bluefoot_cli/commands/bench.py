"""`tools/bluefoot bench WHAT`: performance tables (never timed tests).

Each benchmark is a module in bluefoot_cli/bench/ with NAME, HELP, add_arguments(parser), run(args).
"""
from ..bench import __path__ as _bench_path

NAME = "bench"
HELP = "print performance tables (see `bench --help` for the list)"
NEEDS_VENV = True


def _modules():
    from ..main import load_modules

    return load_modules(_bench_path, "bluefoot_cli.bench")


def add_arguments(parser):
    sub = parser.add_subparsers(dest="bench", metavar="WHAT", required=True)
    for mod in _modules():
        p = sub.add_parser(mod.NAME, help=mod.HELP, description=mod.HELP)
        mod.add_arguments(p)
        p.set_defaults(_bench_module=mod)


def run(args):
    return args._bench_module.run(args)
