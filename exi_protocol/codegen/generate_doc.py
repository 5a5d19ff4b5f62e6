#!/usr/bin/env python3
"""Write the byte tables of docs/protocol.md from the schema (between the GENERATED markers).

    generate_doc.py --write    rewrite the tables in docs/protocol.md
    generate_doc.py --check    exit 1 if docs/protocol.md is not what the schema gives (a test runs this)
Standard library only.
"""
import argparse
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(os.path.dirname(HERE), "python"))

from bluefoot_exi import schema as S  # noqa: E402

DOC = os.path.join(os.path.dirname(os.path.dirname(HERE)), "docs", "protocol.md")
BEGIN = "<!-- BEGIN GENERATED TABLES (exi_protocol/codegen/generate_doc.py --write) -->"
END = "<!-- END GENERATED TABLES -->"


def _type(f):
    if f.is_text:
        return f"text, 0..{f.count} bytes"
    return f"{f.type}[{f.count}]" if f.array else f.type


def _size(f):
    return f"0..{f.count}" if f.is_text else str(f.size)


def _meaning(f):
    text = f.doc
    if f.bits:
        text += " " + "; ".join(
            f"bit {b.shift}{'-' + str(b.shift + b.width - 1) if b.width > 1 else ''} `{b.name}`: {b.doc}"
            for b in f.bits)
    return text.replace("|", "\\|")


def tables(sch):
    o = []
    o.append("### Master status vector (payload bytes 0-6 of every packet)\n\n")
    o.append(f"{sch.status_doc}\n\n| payload offset | frame offset | size | type | unit | field | meaning |\n"
             "|---|---|---|---|---|---|---|\n")
    for f in sch.status_fields:
        o.append(f"| {f.offset} | {f.offset + S.HEADER_SIZE} | {_size(f)} | {_type(f)} | {f.unit} | "
                 f"`{f.name}` | {_meaning(f)} |\n")
    o.append("\n### Packet types\n\n| id | type | link | baud | rate, Hz | payload, bytes | frame, bytes | "
             "schema hash |\n|---|---|---|---|---|---|---|---|\n")
    for p in sch.packets:
        pay = (f"{p.min_payload}..{p.max_payload}" if p.min_payload != p.max_payload else str(p.max_payload))
        frame = (f"{p.min_payload + 12}..{p.max_frame}" if p.min_payload != p.max_payload else str(p.max_frame))
        o.append(f"| 0x{p.id:02X} | `{p.name}` | {p.link.doc} | {p.link.baud} | {p.rate_hz:g} | {pay} | {frame} | "
                 f"0x{p.schema_hash:04X} |\n")
    for p in sch.packets:
        o.append(f"\n### 0x{p.id:02X} `{p.name}`: {p.link.doc}\n\n{p.doc}\n\n"
                 "| payload offset | frame offset | size | type | unit | field | meaning |\n"
                 "|---|---|---|---|---|---|---|\n")
        o.append(f"| 0 | {S.HEADER_SIZE} | {S.STATUS_SIZE} | status vector | - | `status` | "
                 "master status vector (table above) |\n")
        for f in p.fields[len(sch.status_fields):]:
            o.append(f"| {f.offset} | {f.offset + S.HEADER_SIZE} | {_size(f)} | {_type(f)} | {f.unit} | "
                     f"`{f.name}` | {_meaning(f)} |\n")
        end = "10 + n" if p.text_field else str(S.HEADER_SIZE + p.max_payload)
        o.append(f"| - | {end} | 2 | u16 | - | frame CRC | CRC-16/CCITT-FALSE of frame bytes 0..{end} - 1 |\n")
    return "".join(o)


def render(current, sch):
    if BEGIN not in current or END not in current:
        raise SystemExit(f"generate_doc: {DOC} lacks the GENERATED markers")
    head, rest = current.split(BEGIN, 1)
    _, tail = rest.split(END, 1)
    return head + BEGIN + "\n" + tables(sch) + END + tail


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    g = ap.add_mutually_exclusive_group(required=True)
    g.add_argument("--write", action="store_true")
    g.add_argument("--check", action="store_true")
    args = ap.parse_args()
    with open(DOC) as fh:
        current = fh.read()
    want = render(current, S.load())
    if args.check:
        if want != current:
            sys.stderr.write("docs/protocol.md is out of date with the schema: run "
                             "exi_protocol/codegen/generate_doc.py --write\n")
            return 1
        return 0
    with open(DOC, "w") as fh:
        fh.write(want)
    return 0


if __name__ == "__main__":
    sys.exit(main())
