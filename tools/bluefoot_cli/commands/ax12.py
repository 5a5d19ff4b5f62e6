"""`tools/bluefoot ax12`: encode and decode Dynamixel Protocol 1.0 packets (AX-12A;
docs/lower_brain.md). Numbers in decimal or 0x-hex.

    ax12 encode ping --id ID
    ax12 encode read --id ID --address A --length N
    ax12 encode write --id ID --address A --data B [B ...]
    ax12 encode sync-write --address A --length N ID:B,B[,...] [ID:B,B ...]
        -> one line of space-separated two-digit hex bytes
    ax12 decode [--kind instruction|status] HEX...
        -> one JSON object {kind, id, instruction | error, parameters, checksum_ok}
Malformed input: a message naming what is wrong, exit status 2.
"""
import json
import sys

from .. import ax12_codec as ax

NAME = "ax12"
HELP = "encode and decode AX-12A Protocol 1.0 packets (encode ping|read|write|sync-write, decode HEX...)"
NEEDS_VENV = False  # standard-library Python


class _Usage(ValueError):
    pass


def _number(text, what, lo, hi):
    try:
        v = int(text, 0)
    except ValueError:
        raise _Usage(f"{what} '{text}' is not a number (decimal or 0x-hex)") from None
    if not lo <= v <= hi:
        raise _Usage(f"{what} {v} is outside {lo}..{hi}")
    return v


def add_arguments(parser):
    sub = parser.add_subparsers(dest="ax12_command", metavar="ACTION", required=True)
    enc = sub.add_parser("encode", help="encode one instruction packet as hex bytes",
                         description="Print one instruction packet as space-separated hex bytes.")
    kinds = enc.add_subparsers(dest="instruction", metavar="INSTRUCTION", required=True)
    p = kinds.add_parser("ping", help="PING (0x01)")
    p.add_argument("--id", required=True, help="servo id 0..253, or 254 (broadcast)")
    r = kinds.add_parser("read", help="READ (0x02) of LENGTH bytes from ADDRESS")
    r.add_argument("--id", required=True, help="servo id 0..253")
    r.add_argument("--address", required=True, help="control table address 0..255")
    r.add_argument("--length", required=True, help="bytes to read 1..255")
    w = kinds.add_parser("write", help="WRITE (0x03) of the data bytes from ADDRESS")
    w.add_argument("--id", required=True, help="servo id 0..253, or 254 (broadcast)")
    w.add_argument("--address", required=True, help="control table address 0..255")
    w.add_argument("--data", required=True, nargs="+", help="data bytes 0..255")
    s = kinds.add_parser("sync-write", help="SYNC_WRITE (0x83) of LENGTH bytes per servo")
    s.add_argument("--address", required=True, help="control table address 0..255")
    s.add_argument("--length", required=True, help="data bytes per servo 1..255")
    s.add_argument("items", nargs="+", metavar="ID:B,B", help="a servo id and its data bytes")
    d = sub.add_parser("decode", help="decode one packet from hex bytes into JSON",
                       description="Parse one instruction or status packet. The two share one "
                                   "layout: by default a packet from the broadcast id or with a "
                                   "known instruction code (or bit 7 set) is an instruction, "
                                   "otherwise a status packet; --kind says which it is.")
    d.add_argument("--kind", choices=["instruction", "status"], help="how to read the code byte")
    d.add_argument("hex", nargs="+", metavar="HEX", help="bytes: 'FF FF 01 02 01 FB' or 'FFFF010201FB'")


def _encode(args):
    i = args.instruction
    if i == "ping":
        return ax.encode_ping(_number(args.id, "--id", 0, 254))
    if i == "read":
        return ax.encode_read(_number(args.id, "--id", 0, 253),
                              _number(args.address, "--address", 0, 255),
                              _number(args.length, "--length", 1, 255))
    if i == "write":
        data = [_number(b, "--data byte", 0, 255) for b in args.data]
        return ax.encode_write(_number(args.id, "--id", 0, 254),
                               _number(args.address, "--address", 0, 255), data)
    address = _number(args.address, "--address", 0, 255)
    length = _number(args.length, "--length", 1, 255)
    items = []
    for item in args.items:
        pid_text, sep, data_text = item.partition(":")
        if not sep or not data_text:
            raise _Usage(f"'{item}' is not ID:B,B[,...]")
        pid = _number(pid_text, f"id in '{item}'", 0, 253)
        data = [_number(b, f"data byte in '{item}'", 0, 255) for b in data_text.split(",")]
        if len(data) != length:
            raise _Usage(f"'{item}' has {len(data)} data bytes, --length is {length}")
        items.append((pid, data))
    return ax.encode_sync_write(address, length, items)


def _hex_bytes(tokens):
    out = []
    for tok in " ".join(tokens).replace(",", " ").split():
        t = tok[2:] if tok.lower().startswith("0x") else tok
        if len(t) % 2 or any(c not in "0123456789abcdefABCDEF" for c in t) or not t:
            raise _Usage(f"'{tok}' is not hex bytes (two hex digits per byte)")
        out += [int(t[k:k + 2], 16) for k in range(0, len(t), 2)]
    return bytes(out)


def _describe(p, kind):
    obj = {"kind": kind, "id": p["id"]}
    if kind == "instruction":
        obj["instruction"] = ax.INSTRUCTIONS.get(p["code"], f"0x{p['code']:02X}")
    else:
        obj["error"] = [name for bit, name in enumerate(ax.ERROR_BITS) if p["code"] >> bit & 1]
        obj["error_byte"] = p["code"]
    obj["parameters"] = p["parameters"]
    obj["checksum_ok"] = p["checksum_ok"]
    return obj


def run(args):
    try:
        if args.ax12_command == "encode":
            sys.stdout.write(" ".join(f"{b:02X}" for b in _encode(args)) + "\n")
            return 0
        data = _hex_bytes(args.hex)
        p = ax.parse_packet(data)
    except (_Usage, ax.EncodeError) as err:
        sys.stderr.write(f"ax12: {err}\n")
        return 2
    except ax.ParseError as err:
        sys.stderr.write(f"ax12: {err.code}: {err}\n")
        return 2
    kind = args.kind or ax.classify(p["id"], p["code"])
    if kind == "status" and p["code"] & 0x80:
        sys.stderr.write(f"ax12: bad_error_byte: bit 7 of a status error byte is always 0, "
                         f"got 0x{p['code']:02X}\n")
        return 2
    sys.stdout.write(json.dumps(_describe(p, kind)) + "\n")
    if not p["checksum_ok"]:
        sys.stderr.write(f"ax12: bad_checksum: checksum byte is 0x{p['checksum']:02X}, "
                         f"expected 0x{p['expected_checksum']:02X}\n")
        return 2
    return 0
