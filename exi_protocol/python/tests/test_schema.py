"""The schema loader enforces the format's rules, and docs/protocol.md shows what the schema says."""
import os
import subprocess
import sys

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
EXI = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.dirname(HERE))

from bluefoot_exi import schema as S  # noqa: E402

with open(S.SCHEMA_PATH) as fh:
    GOOD = fh.read()


def load_text(tmp_path, text):
    p = tmp_path / "s.toml"
    p.write_text(text)
    return S.load(str(p))


def test_the_real_schema_loads():
    s = S.load()
    assert len(s.packets) == 7 and sum(f.size for f in s.status_fields) == 7


@pytest.mark.parametrize("old,new,msg", [
    ('{ name = "power_faults", type = "u8"', '{ name = "power_faults", type = "u16"', "7 bytes"),
    ("id = 0x02", "id = 0x01", "unique"),
    ('type = "i16", count = 16, unit = "1e-4 rad", doc = "Commanded',
     'type = "i32", count = 16, unit = "1e-4 rad", doc = "Commanded', "unknown type"),
    ('unit = "m/s", doc = "Commanded forward', 'unit = "", doc = "Commanded forward', "non-empty 'unit'"),
    ('link = "tm4c_to_gs"', 'link = "nowhere"', "unknown link"),
    ('sync = [0xB1, 0xF0]', 'sync = [0xB1, 0xB1]', "two different bytes"),
])
def test_broken_schemas_are_refused(tmp_path, old, new, msg):
    assert old in GOOD
    with pytest.raises(S.SchemaError, match=msg):
        load_text(tmp_path, GOOD.replace(old, new, 1))


def test_text_must_be_last(tmp_path):
    bad = GOOD.replace('0-200 bytes." },\n]', '0-200 bytes." },\n  { name = "tail", type = "u8", unit = "1", doc = "x" },\n]', 1)
    with pytest.raises(S.SchemaError, match="last field"):
        load_text(tmp_path, bad)


def test_a_unit_change_changes_the_schema_hash(tmp_path):
    s2 = load_text(tmp_path, GOOD.replace('unit = "m/s", doc = "Commanded forward',
                                          'unit = "mm/s", doc = "Commanded forward', 1))
    before = {p.name: p.schema_hash for p in S.load().packets}
    after = {p.name: p.schema_hash for p in s2.packets}
    assert before["OdroidToRm48"] != after["OdroidToRm48"]
    assert {k: v for k, v in before.items() if k != "OdroidToRm48"} == \
           {k: v for k, v in after.items() if k != "OdroidToRm48"}


def test_docs_protocol_md_matches_the_schema():
    r = subprocess.run([sys.executable, "-B", os.path.join(EXI, "codegen", "generate_doc.py"), "--check"],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
