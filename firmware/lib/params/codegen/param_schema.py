"""Loads and checks the parameter table: every `schema/<group>.toml` file (docs/parameters.md).

Standard library only: it runs at build time for every preset (the C++ generator), in the CLI
(`tools/bluefoot params`) and in the tests. A schema error is a `SchemaError` naming the file and
the parameter; nothing is half-loaded.
"""
import math
import os
import re
import tomllib
from dataclasses import dataclass, field

TYPES = ("f32", "i32", "u32", "bool")
# Range each integer type can hold (a default, min or max outside it is refused).
INT_RANGE = {"i32": (-(2**31), 2**31 - 1), "u32": (0, 2**32 - 1), "bool": (0, 1)}
IDENT = re.compile(r"^[a-z][a-z0-9_]*$")
GROUP_SPAN = 1000  # ids of a group are id_base .. id_base + 999

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_SCHEMA_DIR = os.path.join(os.path.dirname(HERE), "schema")


class SchemaError(ValueError):
    pass


@dataclass(frozen=True)
class Param:
    group: str
    name: str  # field name inside the group
    id: int
    type: str
    unit: str
    default: float
    min: float
    max: float
    doc: str
    source: str

    @property
    def full_name(self):
        return f"{self.group}.{self.name}"


@dataclass
class Group:
    name: str
    doc: str
    id_base: int
    path: str
    params: list = field(default_factory=list)

    @property
    def struct_name(self):
        return "".join(p[:1].upper() + p[1:] for p in self.name.split("_")) + "Params"

    @property
    def defaults_name(self):
        return "k" + "".join(p[:1].upper() + p[1:] for p in self.name.split("_")) + "Defaults"


def _number(where, key, value, ptype):
    if isinstance(value, bool):
        if ptype != "bool":
            raise SchemaError(f"{where}: {key} = {value} is a boolean, the type is {ptype}")
        return float(value)
    if not isinstance(value, (int, float)):
        raise SchemaError(f"{where}: {key} must be a number, got {value!r}")
    v = float(value)
    if not math.isfinite(v):
        raise SchemaError(f"{where}: {key} must be finite, got {value!r}")
    if ptype in INT_RANGE:
        if v != int(v):
            raise SchemaError(f"{where}: {key} = {value} is not an integer ({ptype})")
        lo, hi = INT_RANGE[ptype]
        if not lo <= v <= hi:
            raise SchemaError(f"{where}: {key} = {value} does not fit {ptype}")
        # The table's range columns are float32: integers beyond 2^24 would not be exact there.
        if abs(v) > 2**24:
            raise SchemaError(f"{where}: {key} = {value} is beyond 2^24, not exact in the table")
    else:
        # float32 must hold it, or the C++ default would differ from the table's.
        if abs(v) > 3.4028234663852886e38:
            raise SchemaError(f"{where}: {key} = {value} does not fit float32")
    return v


def _text(where, entry, key, required=True):
    v = entry.get(key, "")
    if not isinstance(v, str) or (required and not v.strip()):
        raise SchemaError(f"{where}: '{key}' must be a non-empty string")
    return v.strip()


def load_group(path):
    stem = os.path.splitext(os.path.basename(path))[0]
    try:
        with open(path, "rb") as f:
            data = tomllib.load(f)
    except tomllib.TOMLDecodeError as e:
        raise SchemaError(f"{path}: not valid TOML: {e}") from None
    known = {"group", "doc", "id_base", "param"}
    extra = sorted(set(data) - known)
    if extra:
        raise SchemaError(f"{path}: unknown top-level key(s) {extra}; expected {sorted(known)}")
    name = data.get("group")
    if name != stem or not isinstance(name, str) or not IDENT.match(name):
        raise SchemaError(f"{path}: 'group' must be the file's name ('{stem}', snake_case), got {name!r}")
    doc = _text(path, data, "doc")
    id_base = data.get("id_base")
    if isinstance(id_base, bool) or not isinstance(id_base, int) or id_base <= 0 or id_base % GROUP_SPAN:
        raise SchemaError(f"{path}: 'id_base' must be a positive multiple of {GROUP_SPAN}, got {id_base!r}")
    if id_base + GROUP_SPAN - 1 > 0xFFFF:
        raise SchemaError(f"{path}: id_base {id_base} leaves the 16-bit id space")
    group = Group(name=name, doc=doc, id_base=id_base, path=path)
    entries = data.get("param", [])
    if not isinstance(entries, list) or not entries:
        raise SchemaError(f"{path}: a group needs at least one [[param]]")
    keys = {"name", "id", "type", "unit", "default", "min", "max", "doc", "source"}
    seen_names, seen_ids = set(), set()
    for i, e in enumerate(entries):
        where = f"{path}: param #{i + 1}"
        if not isinstance(e, dict):
            raise SchemaError(f"{where}: must be a table")
        extra = sorted(set(e) - keys)
        if extra:
            raise SchemaError(f"{where}: unknown key(s) {extra}; expected {sorted(keys)}")
        pname = e.get("name")
        if not isinstance(pname, str) or not IDENT.match(pname):
            raise SchemaError(f"{where}: 'name' must be snake_case, got {pname!r}")
        where = f"{path}: {name}.{pname}"
        if pname in seen_names:
            raise SchemaError(f"{where}: duplicate name")
        pid = e.get("id")
        if isinstance(pid, bool) or not isinstance(pid, int) or not id_base <= pid < id_base + GROUP_SPAN:
            raise SchemaError(f"{where}: 'id' must be an integer in [{id_base}, {id_base + GROUP_SPAN - 1}], got {pid!r}")
        if pid in seen_ids:
            raise SchemaError(f"{where}: duplicate id {pid}")
        ptype = e.get("type", "f32")
        if ptype not in TYPES:
            raise SchemaError(f"{where}: 'type' must be one of {TYPES}, got {ptype!r}")
        for k in ("default", "min", "max"):
            if k not in e:
                raise SchemaError(f"{where}: '{k}' is missing")
        d = _number(where, "default", e["default"], ptype)
        lo = _number(where, "min", e["min"], ptype)
        hi = _number(where, "max", e["max"], ptype)
        if lo > hi:
            raise SchemaError(f"{where}: min {lo} > max {hi}")
        if not lo <= d <= hi:
            raise SchemaError(f"{where}: default {d} outside [{lo}, {hi}]")
        seen_names.add(pname)
        seen_ids.add(pid)
        group.params.append(Param(group=name, name=pname, id=pid, type=ptype,
                                  unit=_text(where, e, "unit"), default=d, min=lo, max=hi,
                                  doc=_text(where, e, "doc"),
                                  source=_text(where, e, "source", required=False)))
    return group


def load_table(schema_dir=DEFAULT_SCHEMA_DIR):
    """Every group of `schema_dir`, in file-name order; refuses ids or id ranges used twice."""
    paths = sorted(os.path.join(schema_dir, f) for f in os.listdir(schema_dir) if f.endswith(".toml"))
    groups = [load_group(p) for p in paths]
    bases = {}
    for g in groups:
        if g.id_base in bases:
            raise SchemaError(f"{g.path}: id_base {g.id_base} is already used by group '{bases[g.id_base]}'")
        bases[g.id_base] = g.name
    return groups


def all_params(groups):
    return [p for g in groups for p in g.params]
