"""`tools/bluefoot params`: the parameter table (docs/parameters.md): list it, or regenerate its page."""
import json
import sys

from .. import params as P

NAME = "params"
HELP = "the parameter table: `params list [--json]`, `params doc [--check]`"
NEEDS_VENV = False


def add_arguments(parser):
    sub = parser.add_subparsers(dest="params_command", metavar="list|doc", required=True)
    ls = sub.add_parser("list", help="print every parameter (id, name, unit, default, range)")
    ls.add_argument("--json", action="store_true", help="one JSON array of rows")
    d = sub.add_parser("doc", help="write docs/parameters.md from the schema files")
    d.add_argument("--check", action="store_true",
                   help="write nothing; exit 1 when docs/parameters.md is not current")


def run(args):
    try:
        groups = P.load_table()
    except P.SchemaError as e:
        sys.stderr.write(f"params: {e}\n")
        return 2
    if args.params_command == "list":
        rows = P.rows(groups)
        if args.json:
            print(json.dumps(rows, indent=2))
            return 0
        width = max([len(r["name"]) for r in rows] + [4])
        print(f"{'id':>5}  {'name':<{width}}  {'type':<4}  {'default':>10}  {'min':>10}  {'max':>10}  unit")
        for r in rows:
            print(f"{r['id']:>5}  {r['name']:<{width}}  {r['type']:<4}  {r['default']:>10g}  "
                  f"{r['min']:>10g}  {r['max']:>10g}  {r['unit']}")
        return 0
    text = P.render_doc(groups)
    if args.check:
        try:
            with open(P.DOC_PATH) as f:
                current = f.read() == text
        except FileNotFoundError:
            current = False
        if not current:
            sys.stderr.write("params: docs/parameters.md is stale: run `tools/bluefoot params doc`\n")
            return 1
        print("params: docs/parameters.md is current")
        return 0
    with open(P.DOC_PATH, "w") as f:
        f.write(text)
    print(f"params: wrote {P.DOC_PATH} ({len(P.rows(groups))} parameters)")
    return 0
