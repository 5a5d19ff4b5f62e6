"""The parameter table's schema loader refuses what it must, the generator's output compiles
(covered by the C++ tests), docs/parameters.md is current and `tools/bluefoot params` works."""
import json
import os
import subprocess
import sys
import textwrap

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
PARAMS = os.path.dirname(HERE)
REPO = os.path.dirname(os.path.dirname(os.path.dirname(PARAMS)))
sys.path.insert(0, os.path.join(PARAMS, "codegen"))

import generate_params as G  # noqa: E402
import param_schema as S  # noqa: E402

GOOD = """
group = "g"
doc = "a group"
id_base = 5000

[[param]]
name = "k"
id = 5000
unit = "1"
default = 1.0
min = 0.0
max = 2.0
doc = "a gain"
"""


def write(tmp_path, name, text):
    p = tmp_path / name
    p.write_text(textwrap.dedent(text))
    return str(p)


def test_a_good_group_loads(tmp_path):
    write(tmp_path, "g.toml", GOOD)
    (g,) = S.load_table(str(tmp_path))
    assert g.struct_name == "GParams" and g.defaults_name == "kGDefaults"
    assert [p.full_name for p in g.params] == ["g.k"]


@pytest.mark.parametrize("change, message", [
    (("default = 1.0", "default = 3.0"), "outside"),
    (("min = 0.0", "min = 5.0"), "min 5.0 > max"),
    (("id = 5000", "id = 6000"), "'id' must be an integer in [5000, 5999]"),
    (("id_base = 5000", "id_base = 5001"), "multiple of 1000"),
    (('group = "g"', 'group = "other"'), "file's name"),
    (('unit = "1"', 'unit = ""'), "'unit'"),
    (('doc = "a gain"', 'doc = "a gain"\ncolour = "red"'), "unknown key"),
    (("default = 1.0", 'default = "1.0"'), "must be a number"),
    (("default = 1.0", "default = nan"), "finite"),
    (("max = 2.0", "max = 1e39"), "float32"),
    (('unit = "1"', 'unit = "1"\ntype = "f64"'), "'type' must be one of"),
    (('default = 1.0', 'default = 1.5\ntype = "i32"'), "not an integer"),
])
def test_a_bad_group_is_refused_with_file_and_reason(tmp_path, change, message):
    path = write(tmp_path, "g.toml", GOOD.replace(*change))
    with pytest.raises(S.SchemaError) as e:
        S.load_table(str(tmp_path))
    assert path in str(e.value) and message in str(e.value)


def test_integers_beyond_2_pow_24_are_refused(tmp_path):
    text = GOOD.replace('unit = "1"', 'unit = "1"\ntype = "u32"').replace("default = 1.0", "default = 1") \
               .replace("min = 0.0", "min = 0").replace("max = 2.0", "max = 20000000")
    write(tmp_path, "g.toml", text)
    with pytest.raises(S.SchemaError, match="2\\^24"):
        S.load_table(str(tmp_path))


def test_duplicates_are_refused(tmp_path):
    dup = GOOD + GOOD[GOOD.index("[[param]]"):].replace("id = 5000", "id = 5001")
    write(tmp_path, "g.toml", dup)
    with pytest.raises(S.SchemaError, match="duplicate name"):
        S.load_table(str(tmp_path))
    dup_id = GOOD + GOOD[GOOD.index("[[param]]"):].replace('name = "k"', 'name = "j"')
    write(tmp_path, "g.toml", dup_id)
    with pytest.raises(S.SchemaError, match="duplicate id"):
        S.load_table(str(tmp_path))
    write(tmp_path, "g.toml", GOOD)
    write(tmp_path, "h.toml", GOOD.replace('group = "g"', 'group = "h"'))
    with pytest.raises(S.SchemaError, match="already used by group 'g'"):
        S.load_table(str(tmp_path))


def test_generated_literals_keep_the_value():
    assert G.float_literal(1e-05) == "1e-05f"
    assert G.float_literal(2.0) == "2.0f"
    assert G.literal(-(2**31), "i32") == "(-2147483647 - 1)"
    assert G.literal(1.0, "bool") == "true"
    assert G.literal(7, "u32") == "7u"


def test_the_real_table_loads_and_every_default_is_in_range():
    groups = S.load_table()
    names = [p.full_name for p in S.all_params(groups)]
    assert len(names) == len(set(names))
    for p in S.all_params(groups):
        assert p.min <= p.default <= p.max, p.full_name


def bluefoot(*args):
    return subprocess.run([sys.executable, os.path.join(REPO, "tools", "bluefoot"), *args],
                          capture_output=True, text=True, cwd=REPO)


def test_the_docs_page_is_current():
    r = bluefoot("params", "doc", "--check")
    assert r.returncode == 0, r.stderr


def test_params_list_json_matches_the_schema():
    r = bluefoot("params", "list", "--json")
    assert r.returncode == 0, r.stderr
    rows = json.loads(r.stdout)
    assert [row["name"] for row in rows] == [p.full_name for p in S.all_params(S.load_table())]
    r = bluefoot("params", "list")
    assert r.returncode == 0 and r.stdout.splitlines()[0].split()[:2] == ["id", "name"]
