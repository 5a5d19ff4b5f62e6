"""The parameter table for the tools (firmware/lib/params/schema, docs/parameters.md)."""
import os
import sys

from . import paths

PARAMS_CODEGEN = os.path.join(paths.REPO, "firmware", "lib", "params", "codegen")
if PARAMS_CODEGEN not in sys.path:
    sys.path.insert(0, PARAMS_CODEGEN)

import param_doc  # noqa: E402
import param_schema  # noqa: E402

SchemaError = param_schema.SchemaError
DOC_PATH = os.path.join(paths.REPO, "docs", "parameters.md")


def load_table(schema_dir=param_schema.DEFAULT_SCHEMA_DIR):
    """The groups of the table, each with its params (param_schema.Group / Param)."""
    return param_schema.load_table(schema_dir)


def rows(groups):
    """One plain dict per parameter, in table order (the JSON of `params list --json`)."""
    return [{"id": p.id, "name": p.full_name, "group": p.group, "type": p.type, "unit": p.unit,
             "default": p.default, "min": p.min, "max": p.max, "doc": p.doc, "source": p.source}
            for p in param_schema.all_params(groups)]


def render_doc(groups):
    return param_doc.render(groups)
