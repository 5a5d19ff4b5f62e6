"""`tools/bluefoot exi`: encode, decode and list EXI packets (docs/protocol.md).

    exi decode [--hex] [FILE|-]        bytes (raw, or hex text with --hex) from FILE or stdin ->
                                       one JSON line per packet, then one line of counters
    exi encode TYPE [--seq N] [--FIELD VALUE ...]
                                       the frame as hex; fields left out are zero / empty;
                                       arrays as comma-separated values
    exi types                          every packet type, its fields, wire types and units (JSON)
"""
import argparse
import json
import math
import sys

from .. import argv
from .. import exi_path  # noqa: F401  (puts exi_protocol/python on sys.path)
from .. import paths

import bluefoot_exi as exi  # noqa: E402
from bluefoot_exi import codec  # noqa: E402

NAME = "exi"
HELP = "encode, decode and list EXI packets (decode [--hex] [FILE], encode TYPE ..., types)"
NEEDS_VENV = False  # the codec is standard-library Python


def add_arguments(parser):
    sub = parser.add_subparsers(dest="exi_command", metavar="ACTION", required=True)
    d = sub.add_parser("decode", help="decode a byte stream into JSON lines",
                       description="Find every EXI packet in a byte stream (garbage allowed) and print "
                                   "each as a JSON line {type, seq, fields}, then a line {counters}.")
    d.add_argument("--hex", action="store_true", help="input is hex text (any whitespace allowed)")
    d.add_argument("file", nargs="?", type=paths.path_arg,
                   help="input file; - or none: stdin")
    e = sub.add_parser("encode", help="encode one packet and print its bytes as hex",
                       description="Encode one packet; `exi encode TYPE --help` lists its fields.",
                       add_help=False)
    e.add_argument("type", nargs="?", help="packet type (see `exi types`)")
    e.add_argument("fields", nargs=argparse.REMAINDER, help="--seq N and --FIELD VALUE pairs")
    e.add_argument("-h", "--help", action="store_true", dest="encode_help",
                   help="this help, or with TYPE that type's fields")
    e.set_defaults(_encode_parser=e)
    sub.add_parser("types", help="print every packet type with fields, types and units as JSON",
                   description="Print the schema: protocol constants, then every packet type with "
                               "its fields, wire types, offsets and units, as JSON.")


def _fail(msg, code=2):
    sys.stderr.write(f"exi: {msg}\n")
    return code


def _read_input(args):
    if args.file and args.file != "-":
        try:
            with open(args.file, "rb") as fh:
                data = fh.read()
        except OSError as err:
            raise ValueError(f"cannot read {args.file}: {err.strerror}") from None
    else:
        data = sys.stdin.buffer.read()
    if not args.hex:
        return data
    text = "".join(data.decode("ascii", "replace").split())
    try:
        return bytes.fromhex(text)
    except ValueError:
        bad = next((c for c in text if c not in "0123456789abcdefABCDEF"), None)
        why = f"non-hex character {bad!r}" if bad else "an odd number of hex digits"
        raise ValueError(f"--hex input has {why}") from None


def _json_value(v):
    if isinstance(v, float) and not math.isfinite(v):
        return str(v)  # never reached for delivered packets (the decoder rejects them)
    return v


def run_decode(args):
    try:
        data = _read_input(args)
    except ValueError as err:
        return _fail(str(err))
    dec = exi.StreamDecoder()
    out = sys.stdout
    for pkt in dec.push(data):
        fields = {k: _json_value(v) for k, v in pkt.fields.items()}
        out.write(json.dumps({"type": pkt.type, "seq": pkt.seq, "fields": fields}) + "\n")
    counters = dict(dec.counters)
    counters["buffered_bytes"] = dec.buffered
    out.write(json.dumps({"counters": counters}) + "\n")
    return 0


def _parse_value(f, text):
    def one(t):
        t = t.strip()
        if f.type == "f32":
            return float(t)
        return int(t, 0)

    if f.is_text:
        return text
    if f.array:
        items = [x for x in text.replace(" ", ",").split(",") if x != ""]
        return [one(x) for x in items]
    return one(text)


def _encode_parser(ptype):
    p = argparse.ArgumentParser(prog=f"tools/bluefoot exi encode {ptype.name}",
                                description=f"{ptype.doc} Fields left out are zero (empty text). "
                                            "Arrays: comma-separated values; integers also as 0x...")
    p.add_argument("--seq", type=int, default=0, help="sequence number 0..255 (default 0)")
    for f in ptype.fields:
        kind = (f"text, at most {f.count} bytes" if f.is_text else
                f"{f.count} x {f.type}" if f.array else f.type)
        p.add_argument(f"--{f.name}", metavar="VALUE", help=f"[{f.unit}] ({kind}) {f.doc}")
    return p


def run_encode(args):
    if args.type is None:
        if args.encode_help:
            args._encode_parser.print_help()
            sys.stdout.write("\npacket types: " + ", ".join(p.name for p in exi.SCHEMA.packets) + "\n")
            return 0
        return _fail("encode needs a packet type (know: "
                     f"{', '.join(p.name for p in exi.SCHEMA.packets)})")
    try:
        ptype = exi.SCHEMA.by_name(args.type)
    except KeyError:
        return _fail(f"unknown packet type '{args.type}' (know: "
                     f"{', '.join(p.name for p in exi.SCHEMA.packets)})")
    parser = _encode_parser(ptype)
    if args.encode_help:
        parser.print_help()
        return 0
    opts = argv.parse_args(parser, args.fields)
    fields = {}
    for f in ptype.fields:
        text = getattr(opts, f.name)
        if text is None:
            continue
        try:
            fields[f.name] = _parse_value(f, text)
        except ValueError:
            return _fail(f"--{f.name}: '{text}' is not a valid {f.type}"
                         f"{' list' if f.array else ''} value")
    if not 0 <= opts.seq <= 255:
        return _fail("--seq must be 0..255")
    try:
        raw = exi.encode(ptype.name, fields, seq=opts.seq)
    except exi.EncodeError as err:
        return _fail(str(err))
    sys.stdout.write(raw.hex() + "\n")
    return 0


def run_types(_args):
    s = exi.SCHEMA
    doc = {
        "protocol": {"name": s.name, "version": s.version, "sync": [f"0x{b:02X}" for b in s.sync],
                     "header_bytes": codec.HEADER_SIZE, "crc_bytes": codec.CRC_SIZE,
                     "crc": "CRC-16/CCITT-FALSE", "crc_check_value": f"0x{exi.CHECK_VALUE:04X}",
                     "max_payload": s.max_payload, "max_frame": s.max_frame,
                     "byte_order": "little-endian"},
        "links": [{"name": ln.name, "doc": ln.doc, "baud": ln.baud, "bits_per_byte": ln.bits_per_byte}
                  for ln in s.links],
        "types": exi.types_description(),
    }
    sys.stdout.write(json.dumps(doc, indent=1) + "\n")
    return 0


def run(args):
    if args.exi_command == "decode":
        return run_decode(args)
    if args.exi_command == "encode":
        return run_encode(args)
    return run_types(args)
