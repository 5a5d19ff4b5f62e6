#!/usr/bin/env python3
"""Regenerate golden/vectors.json: hand-picked field values of every packet type and the exact
frame bytes the Python codec makes of them. The C++ tests (src/golden_test.cpp) and the Python
tests (python/tests/test_golden.py) both encode every vector's fields to its bytes and decode its
bytes to its fields, so the two codecs are held to the same bytes.

Run only when the schema changes on purpose: `python3 exi_protocol/golden/make_golden.py`.
"""
import json
import math
import random
import os
import struct
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(os.path.dirname(HERE), "python"))

import bluefoot_exi as exi  # noqa: E402


def f32(x):
    """x rounded to float32 (the value a float32 field really carries)."""
    return struct.unpack("<f", struct.pack("<f", x))[0]


def status(**kw):
    s = {"master_toggles": 0, "power_toggles": 0, "battery_voltage_dV": 0, "power_faults": 0,
         "feedback_toggles": 0, "network_info": 0}
    s.update(kw)
    return s


STANDING_Q = [0, 7854, -15708, 7854] * 4  # 1e-4 rad: hip yaw 0, lateral hip +pi/4, knee -pi/2, ankle +pi/4

VECTORS = [
    ("gs_empty_script", "GsToTm4c", 0, dict(status(master_toggles=1, network_info=0x0001), script="")),
    ("gs_walk_script", "GsToTm4c", 17, dict(status(master_toggles=2, power_toggles=0x0F,
                                                   network_info=0x0101), script="walk(0.06, 0.0)")),
    ("gs_longest_script", "GsToTm4c", 255, dict(status(master_toggles=0x82), script="x" * 199 + ";")),
    ("tm4c_gs_zero", "Tm4cToGs", 0, dict(status(), joint_position_100urad=[0] * 16)),
    ("tm4c_gs_standing", "Tm4cToGs", 1, dict(status(master_toggles=2, power_toggles=0x0F,
                                                    battery_voltage_dV=121, feedback_toggles=0x0F,
                                                    network_info=0x0302), joint_position_100urad=STANDING_Q)),
    ("tm4c_rm48_extremes", "Tm4cToRm48", 200, dict(status(power_faults=0xC1, battery_voltage_dV=255,
                                                          network_info=0xFFFF),
                                                   joint_position_100urad=[-32768, 32767] * 8)),
    ("tm4c_rm48_standing", "Tm4cToRm48", 201, dict(status(master_toggles=2, battery_voltage_dV=118,
                                                          feedback_toggles=0x05, network_info=0x0702),
                                                   joint_position_100urad=STANDING_Q)),
    ("rm48_tm4c_standing", "Rm48ToTm4c", 9, dict(status(master_toggles=2, network_info=0x0703),
                                                 joint_command_100urad=STANDING_Q)),
    ("rm48_tm4c_ramp", "Rm48ToTm4c", 10, dict(status(), joint_command_100urad=[i * 1000 - 8000 for i in range(16)])),
    ("rm48_odroid_level", "Rm48ToOdroid", 3, dict(
        status(master_toggles=2, feedback_toggles=0x0F, network_info=0x0703),
        orientation_rad=[0.0, 0.0, f32(math.pi / 2)], angular_rate_radps=[0.0, 0.0, 0.0],
        trunk_position_m=[0.0, 0.0, f32(0.12)],
        foot_position_m=[f32(v) for v in (0.13, 0.13, -0.12, -0.13, 0.13, -0.12, -0.13, -0.13, -0.12,
                                          0.13, -0.13, -0.12)])),
    ("rm48_odroid_odd_floats", "Rm48ToOdroid", 4, dict(
        status(network_info=0x0003),
        orientation_rad=[f32(-0.0), f32(1e-40), f32(-3.4e38)], angular_rate_radps=[f32(0.1), f32(-0.2), f32(1.5)],
        trunk_position_m=[f32(12.5), f32(-7.25), f32(0.3)], foot_position_m=[f32(0.001 * i) for i in range(12)])),
    ("odroid_rm48_trot", "OdroidToRm48", 50, dict(
        status(network_info=0x0704), forward_velocity_mps=f32(0.08), turning_rate_radps=f32(-0.1),
        trunk_pose_rad=[f32(0.02), f32(-0.01), 0.0],
        foothold_m=[f32(v) for v in (0.2, 0.13, 0.0, -0.06, 0.13, 0.0, -0.06, -0.13, 0.0, 0.2, -0.13, 0.0)],
        trunk_position_m=[f32(0.07), 0.0, f32(0.12)])),
    ("odroid_rm48_zero", "OdroidToRm48", 51, dict(status(), forward_velocity_mps=0.0, turning_rate_radps=0.0,
                                                  trunk_pose_rad=[0.0] * 3, foothold_m=[0.0] * 12,
                                                  trunk_position_m=[0.0] * 3)),
    ("tm4c_rm48_script", "Tm4cToRm48Script", 202, dict(status(network_info=0x0702), script="stand()")),
    ("tm4c_rm48_script_bytes", "Tm4cToRm48Script", 203, dict(status(), script="set(\"gain\", 1.5)\n\t\u00e9")),
]


def damaged_stream(vectors):
    """A deterministic byte stream of the vectors' frames with garbage, false syncs, one-bit damage,
    truncation and an oversize header, and what a decoder must make of it (both decoders are held to
    the same delivered frames and the same counters)."""
    rng = random.Random(77)
    frames = [bytes.fromhex(v["hex"]) for v in vectors]
    out, delivered = bytearray(), []
    for rnd in range(6):
        for i, f in enumerate(frames):
            out += bytes(rng.getrandbits(8) for _ in range(rng.randrange(12)))
            kind = rng.randrange(8)
            if kind == 0:                                  # one bit flipped: rejected
                b = bytearray(f)
                bit = rng.randrange(len(b) * 8)
                b[bit // 8] ^= 1 << (bit % 8)
                out += b
            elif kind == 1:                                # cut short: rejected
                out += f[:rng.randrange(1, len(f))]
            elif kind == 2:                                # false sync right before it
                out += bytes([exi.codec.SYNC0, exi.codec.SYNC1]) + f
                delivered.append(vectors[i]["name"])
            else:
                out += f
                delivered.append(vectors[i]["name"])
    out += exi.codec.frame(exi.SCHEMA.by_name("GsToTm4c"), 0, b"z" * 240)   # oversize
    out += frames[3]
    delivered.append(vectors[3]["name"])
    dec = exi.StreamDecoder()
    got = dec.push(bytes(out))
    assert len(got) == len(delivered)
    return {"hex": bytes(out).hex(), "delivered": delivered,
            "counters": dict(dec.counters, buffered_bytes=dec.buffered)}


def main():
    vectors = []
    for name, ptype, seq, fields in VECTORS:
        raw = exi.encode(ptype, fields, seq=seq)
        text_hex = {k: v.encode("utf-8", "surrogateescape").hex() for k, v in fields.items() if isinstance(v, str)}
        vectors.append({"name": name, "type": ptype, "seq": seq, "fields": fields, "text_hex": text_hex,
                        "hex": raw.hex()})
    doc = {"comment": "EXI golden vectors: fields and their exact frame bytes (docs/protocol.md). "
                      "Generated by golden/make_golden.py; verified by the C++ and the Python tests.",
           "crc": "CRC-16/CCITT-FALSE", "crc_check_value": f"0x{exi.CHECK_VALUE:04X}",
           "schema_hashes": {p.name: f"0x{p.schema_hash:04X}" for p in exi.SCHEMA.packets},
           "vectors": vectors,
           "stream": damaged_stream(vectors)}
    with open(os.path.join(HERE, "vectors.json"), "w") as fh:
        json.dump(doc, fh, indent=1)
        fh.write("\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
