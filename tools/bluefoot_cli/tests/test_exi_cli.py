"""`tools/bluefoot exi ...` and `tools/bluefoot bench exi`, run as a user runs them (subprocess)."""
import json
import os
import subprocess
import sys

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
BLUEFOOT = os.path.join(REPO, "tools", "bluefoot")
sys.path.insert(0, os.path.join(REPO, "exi_protocol", "python"))

import bluefoot_exi as exi  # noqa: E402

GOLDEN = os.path.join(REPO, "exi_protocol", "golden", "vectors.json")


def bf(*args, stdin=None):
    return subprocess.run([sys.executable, BLUEFOOT, *args], input=stdin, capture_output=True)


def lines(r):
    return [json.loads(ln) for ln in r.stdout.decode().splitlines()]


def test_types_lists_every_type_with_units():
    r = bf("exi", "types")
    assert r.returncode == 0, r.stderr
    doc = json.loads(r.stdout)
    assert doc["protocol"]["crc_check_value"] == "0x29B1"
    assert [t["name"] for t in doc["types"]] == [p.name for p in exi.SCHEMA.packets]
    for t in doc["types"]:
        assert t["fields"][0]["name"] == "master_toggles"
        for f in t["fields"]:
            assert f["unit"] and f["type"] in ("u8", "u16", "i16", "u32", "f32", "text")


def test_encode_matches_the_golden_bytes():
    with open(GOLDEN) as fh:
        v = next(x for x in json.load(fh)["vectors"] if x["name"] == "tm4c_gs_standing")
    args = ["exi", "encode", "Tm4cToGs", "--seq", str(v["seq"])]
    for k, val in v["fields"].items():
        if isinstance(val, list):
            val = ",".join(str(x) for x in val)
        if val != 0:
            args += [f"--{k}", str(val)]
    r = bf(*args)
    assert r.returncode == 0, r.stderr
    assert r.stdout.decode().strip() == v["hex"]


def test_encode_then_decode_round_trips_floats_and_text():
    r = bf("exi", "encode", "OdroidToRm48", "--seq", "9", "--forward_velocity_mps", "0.08",
           "--foothold_m", ",".join(["0.25"] * 12), "--network_info", "0x0704")
    assert r.returncode == 0, r.stderr
    hex_text = r.stdout.decode()
    spaced = " ".join(hex_text[i:i + 2] for i in range(0, len(hex_text.strip()), 2))
    d = bf("exi", "decode", "--hex", stdin=("\n  " + spaced + "\n").encode())
    assert d.returncode == 0, d.stderr
    out = lines(d)
    assert len(out) == 2
    pkt = out[0]
    assert pkt["type"] == "OdroidToRm48" and pkt["seq"] == 9
    assert pkt["fields"]["foothold_m"] == [0.25] * 12
    assert abs(pkt["fields"]["forward_velocity_mps"] - 0.08) < 1e-8
    assert pkt["fields"]["network_info"] == 0x0704 and pkt["fields"]["turning_rate_radps"] == 0.0
    assert out[1]["counters"]["delivered"] == 1

    r = bf("exi", "encode", "GsToTm4c", "--script", "walk(0.06, 0.0)", "--master_toggles", "2")
    d = bf("exi", "decode", "--hex", stdin=r.stdout)
    assert lines(d)[0]["fields"]["script"] == "walk(0.06, 0.0)"


def test_decode_raw_file_with_garbage_and_a_damaged_packet(tmp_path):
    good1 = exi.encode("Rm48ToTm4c", {"joint_command_100urad": list(range(16))}, seq=1)
    bad = bytearray(exi.encode("Tm4cToRm48", {}, seq=2))
    bad[20] ^= 0x01
    good2 = exi.encode("Tm4cToGs", {"feedback_toggles": 0x0F}, seq=4)
    path = tmp_path / "stream.bin"
    path.write_bytes(b"\x00\xb1garbage" + good1 + bytes(bad) + b"\xb1\xf0\x01" + good2 + good2[:5])
    r = bf("exi", "decode", str(path))
    assert r.returncode == 0, r.stderr
    out = lines(r)
    assert [(p["type"], p["seq"]) for p in out[:-1]] == [("Rm48ToTm4c", 1), ("Tm4cToGs", 4)]
    assert out[0]["fields"]["joint_command_100urad"] == list(range(16))
    c = out[-1]["counters"]
    assert c["delivered"] == 2 and c["bad_crc"] == 1 and c["bad_header_crc"] == 1
    assert c["seq_gaps"] == 2 and c["buffered_bytes"] == 5


def test_decode_empty_input_prints_only_counters():
    out = lines(bf("exi", "decode", stdin=b""))
    assert out == [{"counters": dict({k: 0 for k in exi.codec.COUNTER_NAMES}, buffered_bytes=0)}]


def test_errors_are_clear():
    r = bf("exi", "encode", "NoSuchType")
    assert r.returncode != 0 and b"unknown packet type 'NoSuchType'" in r.stderr
    r = bf("exi", "encode", "Tm4cToGs", "--joint_position_100urad", "1,2")
    assert r.returncode != 0 and b"exactly 16 values" in r.stderr
    r = bf("exi", "encode", "Tm4cToGs", "--master_toggles", "300")
    assert r.returncode != 0 and b"outside 0..255" in r.stderr
    r = bf("exi", "encode", "Tm4cToGs", "--master_toggles", "abc")
    assert r.returncode != 0 and b"not a valid u8" in r.stderr
    r = bf("exi", "encode", "Tm4cToGs", "--no_such_field", "1")
    assert r.returncode != 0 and b"unrecognized arguments" in r.stderr
    r = bf("exi", "encode", "GsToTm4c", "--script", "x" * 201)
    assert r.returncode != 0 and b"at most 200" in r.stderr
    r = bf("exi", "decode", "--hex", stdin=b"b1 f0 0g")
    assert r.returncode != 0 and b"non-hex character 'g'" in r.stderr
    r = bf("exi", "decode", "/no/such/file")
    assert r.returncode != 0 and b"cannot read" in r.stderr


def test_encode_help_lists_fields_with_units():
    r = bf("exi", "encode", "Rm48ToOdroid", "--help")
    assert r.returncode == 0
    text = r.stdout.decode()
    assert "--foot_position_m" in text and "[m]" in text and "[rad/s]" in text


def test_bench_exi_prints_the_link_budget_under_60_percent():
    r = subprocess.run([sys.executable, BLUEFOOT, "bench", "exi"], capture_output=True, text=True,
                       env=dict(os.environ))
    assert r.returncode == 0, r.stderr
    for link in exi.SCHEMA.links:
        assert link.name in r.stdout
    totals = [ln for ln in r.stdout.splitlines() if "= link total" in ln]
    assert len(totals) == len(exi.SCHEMA.links)
    assert all(ln.rstrip().endswith("yes") for ln in totals)
    # the RM48 -> ODROID line: 103-byte frames at 100 Hz on 22340 B/s
    assert any("10300" in ln and "46.1%" in ln for ln in totals)


def test_encode_help_without_a_type_lists_the_types():
    r = bf("exi", "encode", "--help")
    assert r.returncode == 0, r.stderr
    assert b"OdroidToRm48" in r.stdout and b"GsToTm4c" in r.stdout
    r = bf("exi", "encode")
    assert r.returncode == 2 and b"encode needs a packet type" in r.stderr


def test_negative_values_in_any_notation_are_values_not_options():
    r = bf("exi", "encode", "Rm48ToOdroid", "--trunk_position_m", "-1,-2.5e-3,-3",
           "--turning_rate_radps", "0")
    assert r.returncode != 0 and b"unrecognized arguments: --turning_rate_radps" in r.stderr
    r = bf("exi", "encode", "Rm48ToOdroid", "--trunk_position_m", "-1,-2.5e-3,-3")
    assert r.returncode == 0, r.stderr
    d = lines(bf("exi", "decode", "--hex", stdin=r.stdout))
    got = d[0]["fields"]["trunk_position_m"]
    assert got[0] == -1.0 and got[2] == -3.0 and abs(got[1] + 2.5e-3) < 1e-9
    r = bf("exi", "encode", "Rm48ToOdroid", "--orientation_rad", "-inf,0,0")
    assert r.returncode == 2 and b"not finite" in r.stderr


def test_a_closed_pipe_is_not_a_traceback():
    raw = b"".join(exi.encode("Tm4cToGs", {}, seq=i % 256) for i in range(5000))
    p = subprocess.Popen([sys.executable, BLUEFOOT, "exi", "decode"], stdin=subprocess.PIPE,
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    p.stdin.write(raw)
    p.stdin.close()
    p.stdout.readline()
    p.stdout.close()  # the reader stops after one line, as `| head -1` does
    err = p.stderr.read()
    p.wait()
    assert b"Traceback" not in err, err
