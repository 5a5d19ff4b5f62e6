"""The Python and the C++ stream decoders agree frame for frame and counter for counter on seeded
random streams of valid frames, garbage, false syncs, bit flips, truncations and forged headers.
The C++ side is the host program exi_decoder_parity (built by the host preset)."""
import os
import random
import struct
import subprocess
import sys

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))

import bluefoot_exi as exi  # noqa: E402
from bluefoot_exi import codec  # noqa: E402
from test_codec import random_fields  # noqa: E402


def parity_program():
    build = os.environ.get("BLUEFOOT_BUILD_DIR")
    if build is None:
        pytest.skip("BLUEFOOT_BUILD_DIR not set (ctest sets it)")
    exe = os.path.join(build, "exi_protocol", "exi_decoder_parity")
    assert os.path.exists(exe), f"{exe} not built"
    return exe


def damaged_stream(rng, n_frames):
    out = bytearray()
    for seq in range(n_frames):
        out += bytes(rng.getrandbits(8) for _ in range(rng.randrange(16)))
        p = rng.choice(exi.SCHEMA.packets)
        f = bytearray(exi.encode(p.name, random_fields(p, rng), seq=seq & 0xFF))
        kind = rng.randrange(10)
        if kind == 0:
            f[rng.randrange(len(f))] ^= 1 << rng.randrange(8)
        elif kind == 1:
            f = f[:rng.randrange(1, len(f))]
        elif kind == 2:
            out += bytes([codec.SYNC0, codec.SYNC1])
        elif kind == 3:  # forged header: any length, header CRC repaired
            f[5] = rng.randrange(256)
            f[8:10] = struct.pack("<H", exi.crc16_ccitt_false(bytes(f[:8])))
        elif kind == 4:  # foreign version or type, header CRC repaired
            f[2 + rng.randrange(2)] ^= 1 + rng.randrange(255)
            f[8:10] = struct.pack("<H", exi.crc16_ccitt_false(bytes(f[:8])))
        out += f
    return bytes(out)


@pytest.mark.parametrize("seed", [1, 2, 3, 4])
def test_python_and_cpp_decoders_agree(seed):
    exe = parity_program()
    data = damaged_stream(random.Random(seed), 1500)
    r = subprocess.run([exe], input=data, capture_output=True, check=True)
    lines = r.stdout.decode().splitlines()
    cpp_frames, cpp_counters = lines[:-1], dict(kv.split("=") for kv in lines[-1].split())
    dec = exi.StreamDecoder()
    got = dec.push(data)
    py_frames = [exi.encode(p.type, p.fields, seq=p.seq).hex() for p in got]
    assert py_frames == cpp_frames
    py_counters = dict(dec.counters, buffered_bytes=dec.buffered)
    assert {k: int(v) for k, v in cpp_counters.items()} == py_counters
    rejected = sum(py_counters[k] for k in ("bad_header_crc", "version_mismatch", "oversize",
                                            "unknown_type", "schema_mismatch", "bad_length", "bad_crc"))
    assert len(got) > 700 and rejected > 100
