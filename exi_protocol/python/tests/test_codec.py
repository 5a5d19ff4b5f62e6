"""The Python EXI codec: CRC check value, seeded round trips of every type, golden vectors, and the
stream decoder's rejections (same rules and counters as the C++ StreamDecoder)."""
import json
import math
import os
import random
import struct
import sys

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))

import bluefoot_exi as exi  # noqa: E402
from bluefoot_exi import codec  # noqa: E402

GOLDEN = os.path.join(os.path.dirname(os.path.dirname(HERE)), "golden", "vectors.json")


def random_fields(ptype, rng):
    out = {}
    for f in ptype.fields:
        if f.is_text:
            out[f.name] = "".join(chr(rng.randrange(32, 127)) for _ in range(rng.randrange(f.count + 1)))
            continue
        vals = []
        for _ in range(f.count):
            if f.type == "f32":
                while True:
                    (x,) = struct.unpack("<f", struct.pack("<I", rng.getrandbits(32)))
                    if math.isfinite(x):
                        break
                vals.append(x)
            else:
                lo, hi = codec._RANGE[f.type]
                vals.append(rng.randint(lo, hi))
        out[f.name] = vals if f.array else vals[0]
    return out


def test_crc_check_value():
    assert exi.crc16_ccitt_false(b"123456789") == 0x29B1 == exi.CHECK_VALUE
    assert exi.crc16_ccitt_false(b"") == 0xFFFF


def test_every_type_round_trips_random_fields():
    rng = random.Random(20261213)
    for ptype in exi.SCHEMA.packets:
        for k in range(300):
            fields = random_fields(ptype, rng)
            raw = exi.encode(ptype.name, fields, seq=k % 256)
            got = exi.StreamDecoder().push(raw)
            assert len(got) == 1
            assert got[0].type == ptype.name and got[0].seq == k % 256
            assert got[0].fields == fields
            assert len(raw) == codec.HEADER_SIZE + ptype.min_payload + codec.CRC_SIZE + (
                len(fields[ptype.text_field.name]) if ptype.text_field else 0)


def test_every_packet_starts_with_the_seven_byte_status_vector():
    names = [f.name for f in exi.SCHEMA.status_fields]
    assert names == ["master_toggles", "power_toggles", "battery_voltage_dV", "power_faults",
                     "feedback_toggles", "network_info"]
    for p in exi.SCHEMA.packets:
        assert [f.name for f in p.fields[:6]] == names
        assert p.fields[6].offset == 7
        assert all(f.unit for f in p.fields)


def test_layout_sizes_follow_errata_6():
    s = exi.SCHEMA
    assert s.by_name("Tm4cToGs").max_payload == 7 + 16 * 2
    assert s.by_name("Rm48ToOdroid").max_payload == 7 + (3 + 3 + 3 + 12) * 4
    assert s.by_name("OdroidToRm48").max_payload == 7 + (1 + 1 + 3 + 12 + 3) * 4
    assert s.by_name("GsToTm4c").max_payload == 7 + 200
    assert s.max_frame == 10 + 207 + 2


def test_defaults_are_zero_and_missing_fields_take_them():
    raw = exi.encode("Rm48ToTm4c", {"battery_voltage_dV": 5}, seq=3)
    (pkt,) = exi.StreamDecoder().push(raw)
    assert pkt.fields["joint_command_100urad"] == [0] * 16
    assert pkt.fields["battery_voltage_dV"] == 5 and pkt.fields["master_toggles"] == 0


@pytest.mark.parametrize("ptype,fields", [
    ("Tm4cToGs", {"joint_position_100urad": [40000] + [0] * 15}),
    ("Tm4cToGs", {"joint_position_100urad": [0] * 15}),
    ("Tm4cToGs", {"master_toggles": 256}),
    ("Tm4cToGs", {"master_toggles": 1.5}),
    ("Tm4cToGs", {"no_such_field": 1}),
    ("GsToTm4c", {"script": "x" * 201}),
    ("OdroidToRm48", {"forward_velocity_mps": float("nan")}),
    ("OdroidToRm48", {"turning_rate_radps": float("inf")}),
    ("OdroidToRm48", {"turning_rate_radps": 1e39}),
    ("NoSuchType", {}),
])
def test_encode_refuses_bad_values(ptype, fields):
    with pytest.raises(exi.EncodeError):
        exi.encode(ptype, fields)


def load_golden():
    with open(GOLDEN) as fh:
        return json.load(fh)


def test_golden_vectors_encode_to_their_bytes():
    doc = load_golden()
    assert doc["crc_check_value"] == "0x29B1"
    assert {v["type"] for v in doc["vectors"]} == {p.name for p in exi.SCHEMA.packets}
    for v in doc["vectors"]:
        assert exi.encode(v["type"], v["fields"], seq=v["seq"]).hex() == v["hex"], v["name"]


def test_golden_vectors_decode_to_their_fields():
    doc = load_golden()
    stream = b"".join(bytes.fromhex(v["hex"]) for v in doc["vectors"])
    dec = exi.StreamDecoder()
    got = dec.push(stream)
    assert [(p.type, p.seq, p.fields) for p in got] == [(v["type"], v["seq"], v["fields"])
                                                        for v in doc["vectors"]]
    assert dec.counters["delivered"] == len(doc["vectors"])
    assert sum(dec.counters[k] for k in codec.COUNTER_NAMES 
               if k not in ("delivered", "seq_gaps", "seq_resets")) == 0


def test_golden_schema_hashes_are_current():
    doc = load_golden()
    assert doc["schema_hashes"] == {p.name: f"0x{p.schema_hash:04X}" for p in exi.SCHEMA.packets}


def test_every_single_bit_flip_is_rejected():
    rng = random.Random(2)
    for ptype in exi.SCHEMA.packets:
        good = exi.encode(ptype.name, random_fields(ptype, rng), seq=10)
        nxt = exi.encode("Rm48ToTm4c", {}, seq=11)
        for bit in range(len(good) * 8):
            bad = bytearray(good)
            bad[bit // 8] ^= 1 << (bit % 8)
            got = exi.StreamDecoder().push(bytes(bad) + nxt)
            assert [p.seq for p in got] == [11], (ptype.name, bit)


def test_garbage_between_frames_loses_nothing_and_invents_nothing():
    rng = random.Random(3)
    dec = exi.StreamDecoder()
    expected, got, pushed, seq = [], [], 0, 0
    while pushed < 200_000:
        garbage = bytes(rng.getrandbits(8) for _ in range(rng.randrange(40)))
        if garbage and rng.random() < 0.2:
            garbage = bytes([codec.SYNC0, codec.SYNC1]) + garbage
        ptype = rng.choice(exi.SCHEMA.packets)
        raw = bytearray(exi.encode(ptype.name, random_fields(ptype, rng), seq=seq))
        seq = (seq + 1) & 0xFF
        if rng.random() < 0.1:
            at = rng.randrange(len(raw))
            raw[at] ^= 1 + rng.randrange(255)  # overwritten: must not be delivered
        else:
            expected.append(bytes(raw))
        for chunk in (garbage, bytes(raw)):
            got += dec.push(chunk)
            pushed += len(chunk)
    assert len(got) == len(expected)
    for p, raw in zip(got, expected):
        assert exi.encode(p.type, p.fields, seq=p.seq) == raw
    c = dec.counters
    delivered_bytes = sum(len(r) for r in expected)
    assert delivered_bytes + c["discarded_bytes"] + dec.buffered == pushed


def test_counters_by_kind():
    p = exi.SCHEMA.by_name("Rm48ToOdroid")
    payload = codec.encode_payload(p, {})
    nxt = exi.encode("Rm48ToTm4c", {}, seq=2)
    nan = bytearray(payload)
    nan[7:11] = struct.pack("<f", float("nan"))
    bad_crc = bytearray(codec.frame(p, 1, payload))
    bad_crc[-1] ^= 0x80
    cases = [
        (codec.frame(p, 1, payload, version=2), "version_mismatch"),
        (codec.frame(p, 1, payload, schema_hash=p.schema_hash ^ 1), "schema_mismatch"),
        (codec.frame(p, 1, bytes(nan)), "bad_value"),
        (bytes(bad_crc), "bad_crc"),
        (codec.frame(p, 1, payload + b"\0"), "bad_length"),
        (codec.frame(exi.SCHEMA.by_name("GsToTm4c"), 1, b"a" * 208), "oversize"),
    ]
    unknown = bytearray(codec.frame(p, 1, payload))
    unknown[3] = 0x7E
    unknown[8:10] = struct.pack("<H", exi.crc16_ccitt_false(bytes(unknown[:8])))
    cases.append((bytes(unknown), "unknown_type"))  # rejected on its header, before the frame CRC
    for raw, counter in cases:
        dec = exi.StreamDecoder()
        got = dec.push(raw + nxt)
        assert [q.seq for q in got] == [2], counter
        assert dec.counters[counter] == 1, counter


def test_sequence_gaps():
    dec = exi.StreamDecoder()
    for s in (250, 251, 254, 255, 0, 1, 5, 5):
        dec.push(exi.encode("Rm48ToTm4c", {}, seq=s))
    assert dec.counters["seq_gaps"] == 5 and dec.counters["seq_resets"] == 1


def test_types_description_lists_units():
    desc = exi.types_description()
    assert [d["name"] for d in desc] == [p.name for p in exi.SCHEMA.packets]
    for d in desc:
        for f in d["fields"]:
            assert f["unit"] and f["type"] and f["doc"]
    json.dumps(desc)


def test_golden_damaged_stream():
    doc = load_golden()
    s = doc["stream"]
    raw = {v["name"]: bytes.fromhex(v["hex"]) for v in doc["vectors"]}
    dec = exi.StreamDecoder()
    got = dec.push(bytes.fromhex(s["hex"]))
    assert [exi.encode(p.type, p.fields, seq=p.seq) for p in got] == [raw[n] for n in s["delivered"]]
    assert dict(dec.counters, buffered_bytes=dec.buffered) == s["counters"]
    assert s["counters"]["bad_crc"] + s["counters"]["bad_header_crc"] > 10
