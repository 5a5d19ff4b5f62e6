"""Loads the one EXI packet schema (exi_protocol/schema/exi_packets.toml) and derives everything that
follows from it: field offsets, payload sizes, per-type schema hashes and the frame constants.

Standard library only: the C++ generator (codegen/generate_cpp.py) imports this module at build time
for the host and both chips, and the Python codec (codec.py) uses it at import time, so both codecs
come from the same derivation.
"""
import os
import tomllib
from dataclasses import dataclass, field
from typing import List, Optional

from .crc import crc16_ccitt_false

SCHEMA_PATH = os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))),
                           "schema", "exi_packets.toml")

# Size in bytes of one element of each wire type; "text" is one byte per character.
WIRE_SIZE = {"u8": 1, "u16": 2, "i16": 2, "u32": 4, "f32": 4, "text": 1}

# Frame layout (docs/protocol.md "Frame"): sync0 sync1 version type seq length schema_hash(2)
# header_crc(2) | payload | frame_crc(2).
HEADER_SIZE = 10
CRC_SIZE = 2
STATUS_SIZE = 7


class SchemaError(ValueError):
    """The schema file breaks a rule of the format (see the comment block at its top)."""


@dataclass(frozen=True)
class Bits:
    name: str
    shift: int
    width: int
    doc: str


@dataclass(frozen=True)
class Field:
    name: str
    type: str       # wire type, a key of WIRE_SIZE
    count: int      # array length (1 = scalar); for text: the maximum length in bytes
    unit: str
    doc: str
    array: bool     # True when the schema gave a count (fixed array or text)
    offset: int     # byte offset inside the payload
    bits: List[Bits] = field(default_factory=list)

    @property
    def is_text(self) -> bool:
        return self.type == "text"

    @property
    def size(self) -> int:
        """Bytes on the wire (for text: the maximum)."""
        return WIRE_SIZE[self.type] * self.count


@dataclass(frozen=True)
class Link:
    name: str
    doc: str
    baud: int                     # bits per second on the wire
    bits_per_byte: int = 10       # UART 8N1: start bit, 8 data bits, stop bit

    @property
    def bytes_per_s(self) -> float:
        return self.baud / self.bits_per_byte


@dataclass(frozen=True)
class PacketType:
    name: str
    id: int
    link: Link
    rate_hz: float                # nominal (for event packets: the most) packets per second
    doc: str
    fields: List[Field]           # status fields first, then the packet's own
    schema_hash: int
    min_payload: int              # payload bytes with empty text
    max_payload: int              # payload bytes with the longest text

    @property
    def text_field(self) -> Optional[Field]:
        return self.fields[-1] if self.fields and self.fields[-1].is_text else None

    @property
    def max_frame(self) -> int:
        return HEADER_SIZE + self.max_payload + CRC_SIZE


@dataclass(frozen=True)
class Schema:
    name: str
    version: int
    sync: tuple
    status_doc: str
    status_fields: List[Field]
    links: List[Link]
    packets: List[PacketType]
    source_text: str

    @property
    def max_payload(self) -> int:
        return max(p.max_payload for p in self.packets)

    @property
    def max_frame(self) -> int:
        return HEADER_SIZE + self.max_payload + CRC_SIZE

    def by_name(self, name: str) -> PacketType:
        for p in self.packets:
            if p.name == name:
                return p
        raise KeyError(name)

    def by_id(self, type_id: int) -> Optional[PacketType]:
        for p in self.packets:
            if p.id == type_id:
                return p
        return None


def _fields(raw_fields, where, first_offset):
    out = []
    offset = first_offset
    names = set()
    for i, f in enumerate(raw_fields):
        for key in ("name", "type", "unit", "doc"):
            if not isinstance(f.get(key), str) or not f[key]:
                raise SchemaError(f"{where}: field {i} needs a non-empty '{key}'")
        name, wtype = f["name"], f["type"]
        if not name.isidentifier() or name in names:
            raise SchemaError(f"{where}: field name '{name}' is not a unique identifier")
        names.add(name)
        if wtype not in WIRE_SIZE:
            raise SchemaError(f"{where}.{name}: unknown type '{wtype}' (know {sorted(WIRE_SIZE)})")
        count = f.get("count", 1)
        if not isinstance(count, int) or not 1 <= count <= 255:
            raise SchemaError(f"{where}.{name}: count must be 1..255")
        if wtype == "text" and i != len(raw_fields) - 1:
            raise SchemaError(f"{where}.{name}: a text field must be the last field")
        if wtype == "text" and "count" not in f:
            raise SchemaError(f"{where}.{name}: a text field needs its maximum length as count")
        bits = []
        for b in f.get("bits", []):
            bb = Bits(b["name"], int(b["shift"]), int(b["width"]), b["doc"])
            if bb.width < 1 or bb.shift < 0 or bb.shift + bb.width > 8 * WIRE_SIZE[wtype] or count != 1:
                raise SchemaError(f"{where}.{name}: bits '{bb.name}' do not fit the field")
            bits.append(bb)
        out.append(Field(name, wtype, count, f["unit"], f["doc"], "count" in f, offset, bits))
        offset += WIRE_SIZE[wtype] * count
    return out


def _signature(p_id, p_name, fields):
    """Canonical text whose CRC is the schema hash: everything that changes the meaning of bytes."""
    parts = [f"{p_id}:{p_name}"]
    parts += [f"{f.name}:{f.type}:{f.count}:{f.unit}" for f in fields]
    return "|".join(parts).encode("ascii")


def load(path: str = SCHEMA_PATH) -> Schema:
    """Parse and check the schema file; raises SchemaError on any rule broken."""
    with open(path, "rb") as fh:
        raw_bytes = fh.read()
    raw = tomllib.loads(raw_bytes.decode("utf-8"))
    proto = raw["protocol"]
    sync = tuple(proto["sync"])
    if len(sync) != 2 or sync[0] == sync[1] or not all(0 <= s <= 255 for s in sync):
        raise SchemaError("protocol.sync must be two different bytes")
    version = int(proto["version"])
    if not 0 <= version <= 255:
        raise SchemaError("protocol.version must fit one byte")
    status_fields = _fields(raw["status"]["fields"], "status", 0)
    if sum(f.size for f in status_fields) != STATUS_SIZE:
        raise SchemaError(f"the status vector must be {STATUS_SIZE} bytes (errata 5)")
    if any(f.is_text or f.array for f in status_fields):
        raise SchemaError("status fields must be scalars")
    links = {}
    for rl in raw["link"]:
        if rl["name"] in links or int(rl["baud"]) <= 0:
            raise SchemaError(f"link '{rl['name']}' must be unique and have a positive baud")
        links[rl["name"]] = Link(rl["name"], rl["doc"], int(rl["baud"]), int(rl.get("bits_per_byte", 10)))
    packets = []
    ids, names, hashes = set(), set(), set()
    for rp in raw["packet"]:
        name, pid = rp["name"], int(rp["id"])
        if not name.isidentifier() or name in names:
            raise SchemaError(f"packet name '{name}' is not a unique identifier")
        if not 1 <= pid <= 255 or pid in ids:
            raise SchemaError(f"packet {name}: id {pid} must be unique and 1..255")
        own = _fields(rp["fields"], name, STATUS_SIZE)
        clash = {f.name for f in own} & {f.name for f in status_fields}
        if clash:
            raise SchemaError(f"packet {name}: field names {sorted(clash)} clash with the status vector")
        fields = status_fields + own
        h = crc16_ccitt_false(_signature(pid, name, fields))
        if h in hashes:
            raise SchemaError(f"packet {name}: schema hash 0x{h:04X} collides; rename a field")
        max_payload = sum(f.size for f in fields)
        text = fields[-1] if fields[-1].is_text else None
        min_payload = max_payload - (text.size if text else 0)
        if max_payload > 255:
            raise SchemaError(f"packet {name}: payload {max_payload} bytes exceeds the 1-byte length")
        if rp["link"] not in links:
            raise SchemaError(f"packet {name}: unknown link '{rp['link']}'")
        packets.append(PacketType(name, pid, links[rp["link"]], float(rp["rate_hz"]), rp["doc"], fields, h,
                                  min_payload, max_payload))
        ids.add(pid)
        names.add(name)
        hashes.add(h)
    return Schema(proto["name"], version, sync, raw["status"]["doc"], status_fields, list(links.values()), packets,
                  raw_bytes.decode("utf-8"))
