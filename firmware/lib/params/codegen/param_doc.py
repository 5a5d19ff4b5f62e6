"""docs/parameters.md from the parameter table (`tools/bluefoot params doc`)."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import param_schema as S  # noqa: E402

HEADER = """# Parameters

Every tunable constant of the firmware (gains, CPG constants, noise densities, gates, timeouts,
thresholds): one table, generated from `firmware/lib/params/schema/<group>.toml` by
`tools/bluefoot params doc` (a test fails when this page is stale). Physical facts of the robot
(lengths, masses, joint limits) are in the robot model instead (docs/robot_model.md).

How it works: at build time `firmware/lib/params/codegen/generate_params.py` turns each group file
into `bluefoot/params/<group>_params.h` (a struct with one field per parameter and its defaults
`k<Group>Defaults`) and all of them into `ParamSet`/`kParamDefaults` and the rows of
`bluefoot/params/param_table.h` (`param_find`, `param_set` with its range check), for the host and
both chips. Ids are stable and never reused: a group owns `id_base` .. `id_base + 999`. The schema
refuses a duplicate id or name, a default outside [min, max], an integer that float32 cannot hold
exactly (beyond 2^24) and unknown keys. `tools/bluefoot params list [--json]` prints the table
(what the ground station will read).

Adding a group: a new `schema/<group>.toml` with `group` (= the file name), `doc`, `id_base` and
`[[param]]` entries (`name`, `id`, `type` f32|i32|u32|bool (default f32), `unit`, `default`,
`min`, `max`, `doc`, optional `source`), then `tools/bluefoot params doc`.
"""


def fmt(v, ptype):
    if ptype == "bool":
        return "true" if v else "false"
    if ptype in ("i32", "u32"):
        return str(int(v))
    return f"{v:g}"


def cell(text):
    return " ".join(text.split()).replace("|", "\\|")


def render(groups):
    out = [HEADER]
    if not groups:
        out.append("\nThe table has no group yet.\n")
    for g in groups:
        out.append(f"\n## `{g.name}` (ids {g.id_base}-{g.id_base + S.GROUP_SPAN - 1})\n\n{cell(g.doc)}\n\n")
        out.append("| id | name | type | unit | default | min | max | meaning | source |\n")
        out.append("|---|---|---|---|---|---|---|---|---|\n")
        for p in g.params:
            out.append(f"| {p.id} | `{p.full_name}` | {p.type} | {cell(p.unit)} | {fmt(p.default, p.type)} | "
                       f"{fmt(p.min, p.type)} | {fmt(p.max, p.type)} | {cell(p.doc)} | {cell(p.source) or '-'} |\n")
    return "".join(out)
