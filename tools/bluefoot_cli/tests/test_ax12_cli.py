"""`tools/bluefoot ax12` and its codec: the golden vectors the C++ library checks too
(firmware/lib/ax12/golden/vectors.txt, Ax12Golden.EveryVectorMatches), run through the Python
codec and the command line as a user runs it."""
import json
import os
import subprocess
import sys

import pytest

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
BLUEFOOT = os.path.join(REPO, "tools", "bluefoot")
GOLDEN = os.path.join(REPO, "firmware", "lib", "ax12", "golden", "vectors.txt")
sys.path.insert(0, os.path.join(REPO, "tools"))

from bluefoot_cli import ax12_codec as ax  # noqa: E402


def bf(*args):
    return subprocess.run([sys.executable, BLUEFOOT, "ax12", *args], capture_output=True, text=True)


def vectors():
    out = []
    with open(GOLDEN) as fh:
        for line in fh:
            line = line.strip()
            if line and not line.startswith("#"):
                lhs, rhs = line.split(" = ")
                out.append((lhs.split(), rhs))
    return out


def encode(op, args):
    n = [int(a, 0) for a in args] if op != "sync-write" else None
    if op == "ping":
        return ax.encode_ping(n[0])
    if op == "read":
        return ax.encode_read(*n)
    if op == "write":
        return ax.encode_write(n[0], n[1], n[2:])
    if op == "status":
        return ax.encode_status(n[0], n[1], n[2:])
    items = [(int(i.split(":")[0]), [int(b) for b in i.split(":")[1].split(",")]) for i in args[2:]]
    return ax.encode_sync_write(int(args[0]), int(args[1]), items)


def cli_args(op, args):
    if op == "ping":
        return ["encode", "ping", "--id", args[0]]
    if op == "read":
        return ["encode", "read", "--id", args[0], "--address", args[1], "--length", args[2]]
    if op == "write":
        return ["encode", "write", "--id", args[0], "--address", args[1], "--data", *args[2:]]
    return ["encode", "sync-write", "--address", args[0], "--length", args[1], *args[2:]]


def test_golden_file_has_both_kinds():
    ops = [v[0][0] for v in vectors()]
    assert ops.count("decode") >= 15 and len(ops) - ops.count("decode") >= 15


@pytest.mark.parametrize("lhs,rhs", vectors())
def test_codec_matches_golden(lhs, rhs):
    op, args = lhs[0], lhs[1:]
    if op == "decode":
        data = bytes(int(x, 16) for x in args)
        try:
            p = ax.parse_packet(data)
            got = ("ok " if p["checksum_ok"] else "bad_checksum ") + ax.classify(p["id"], p["code"])
        except ax.ParseError as err:
            got = err.code
        assert got == rhs
    else:
        assert " ".join(f"{b:02X}" for b in encode(op, args)) == rhs


@pytest.mark.parametrize("lhs,rhs", [v for v in vectors() if v[0][0] not in ("decode", "status")])
def test_cli_encode_matches_golden(lhs, rhs):
    r = bf(*cli_args(lhs[0], lhs[1:]))
    assert r.returncode == 0, r.stderr
    assert r.stdout == rhs + "\n"


def test_numbers_in_hex_too():
    r = bf("encode", "read", "--id", "0x01", "--address", "0x2B", "--length", "1")
    assert r.stdout.strip() == "FF FF 01 04 02 2B 01 CC"


def test_decode_status_and_instruction_json():
    r = bf("decode", "FF", "FF", "01", "03", "00", "20", "DB")
    assert r.returncode == 0
    assert json.loads(r.stdout) == {"kind": "status", "id": 1, "error": [], "error_byte": 0,
                                    "parameters": [32], "checksum_ok": True}
    r = bf("decode", "FFFF010402", "2B01CC")
    assert json.loads(r.stdout) == {"kind": "instruction", "id": 1, "instruction": "READ",
                                    "parameters": [43, 1], "checksum_ok": True}
    r = bf("decode", "FF FF 05 02 24 D4")  # overload + overheating
    assert json.loads(r.stdout)["error"] == ["overheating", "overload"]
    r = bf("decode", "--kind", "status", "FF FF 01 02 01 FB")  # input voltage, not PING
    assert json.loads(r.stdout)["error"] == ["input_voltage"]


@pytest.mark.parametrize("hexes,what", [
    (["FF FF 01 02 00 FD"], "bad_checksum"),
    (["FF FF 01"], "too_short"),
    (["FE FF 01 02 00 FC"], "bad_header"),
    (["FF FF 01 05 03 0C 64 AA"], "truncated"),
    (["FF FF 01 02 00 FC 00"], "trailing_bytes"),
    (["FF FF 01 01 00 FD"], "bad_length"),
    (["FF FF 0G"], "not hex"),
    (["FFF"], "not hex"),
])
def test_decode_malformed_exits_2_naming_it(hexes, what):
    r = bf("decode", *hexes)
    assert r.returncode == 2
    assert what in r.stderr


@pytest.mark.parametrize("args,what", [
    (["encode", "read", "--id", "254", "--address", "36", "--length", "2"], "--id 254"),
    (["encode", "read", "--id", "1", "--address", "36", "--length", "0"], "--length 0"),
    (["encode", "write", "--id", "1", "--address", "30", "--data", "256"], "--data byte 256"),
    (["encode", "write", "--id", "x", "--address", "30", "--data", "1"], "not a number"),
    (["encode", "sync-write", "--address", "30", "--length", "2", "1:0"], "1 data bytes"),
    (["encode", "sync-write", "--address", "30", "--length", "2", "1"], "ID:B,B"),
    (["encode", "sync-write", "--address", "30", "--length", "2", "254:0,2"], "outside 0..253"),
])
def test_encode_bad_values_exit_2(args, what):
    r = bf(*args)
    assert r.returncode == 2
    assert what in r.stderr


def test_sync_write_longer_than_len_255_is_refused():
    items = [f"{i}:0,2" for i in range(84)]
    r = bf("encode", "sync-write", "--address", "30", "--length", "2", *items)
    assert r.returncode == 2 and "at most 253" in r.stderr
