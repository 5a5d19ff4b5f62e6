"""Encoder, payload decoder and streaming decoder for EXI frames, built from the schema at import.

Packets are plain dicts of field name -> value (status vector fields first, flat): ints for integer
fields, floats for f32 (the float32 value as a Python float), lists for arrays, str for text (UTF-8;
undecodable bytes survive as surrogate escapes). The frame layout and the decoder's checks and
counters are the same as the C++ StreamDecoder's (docs/protocol.md "Framing and resync").
"""
import math
import struct
from dataclasses import dataclass
from typing import Dict, List, Optional

from . import schema as _schema
from .crc import crc16_ccitt_false

SCHEMA = _schema.load()
HEADER_SIZE = _schema.HEADER_SIZE
CRC_SIZE = _schema.CRC_SIZE
MAX_PAYLOAD = SCHEMA.max_payload
MAX_FRAME = SCHEMA.max_frame
SYNC0, SYNC1 = SCHEMA.sync

_FMT = {"u8": "B", "u16": "H", "i16": "h", "u32": "I", "f32": "f"}
_RANGE = {"u8": (0, 0xFF), "u16": (0, 0xFFFF), "i16": (-0x8000, 0x7FFF), "u32": (0, 0xFFFFFFFF)}

# Rejection counters of StreamDecoder, in the order of the C++ DecoderCounters struct.
COUNTER_NAMES = ("delivered", "bad_header_crc", "version_mismatch", "oversize", "unknown_type",
                 "schema_mismatch", "bad_length", "bad_crc", "bad_value", "seq_gaps", "seq_resets",
                 "discarded_bytes")


class EncodeError(ValueError):
    """A field value does not fit its wire type, or a field name is unknown."""


@dataclass
class Packet:
    type: str
    seq: int
    fields: Dict[str, object]


def _ptype(type_name):
    try:
        return SCHEMA.by_name(type_name)
    except KeyError:
        raise EncodeError(f"unknown packet type '{type_name}' (know: "
                          f"{', '.join(p.name for p in SCHEMA.packets)})") from None


def default_fields(type_name: str) -> Dict[str, object]:
    """Every field of `type_name` at its default: zero numbers, zero arrays, empty text."""
    out = {}
    for f in _ptype(type_name).fields:
        zero = 0.0 if f.type == "f32" else 0
        out[f.name] = "" if f.is_text else ([zero] * f.count if f.array else zero)
    return out


def _pack_scalar(f, v):
    if f.type == "f32":
        if isinstance(v, bool) or not isinstance(v, (int, float)):
            raise EncodeError(f"{f.name}: {v!r} is not a number")
        if not math.isfinite(v):
            raise EncodeError(f"{f.name}: {v!r} is not finite")
        try:
            return struct.pack("<f", v)
        except OverflowError:
            raise EncodeError(f"{f.name}: {v!r} does not fit float32") from None
    if isinstance(v, bool) or not isinstance(v, int):
        raise EncodeError(f"{f.name}: {v!r} is not an integer")
    lo, hi = _RANGE[f.type]
    if not lo <= v <= hi:
        raise EncodeError(f"{f.name}: {v} is outside {lo}..{hi} ({f.type})")
    return struct.pack("<" + _FMT[f.type], v)


def encode_payload(ptype, fields: Dict[str, object]) -> bytes:
    unknown = set(fields) - {f.name for f in ptype.fields}
    if unknown:
        raise EncodeError(f"{ptype.name} has no field {', '.join(sorted(unknown))}")
    out = bytearray()
    for f in ptype.fields:
        v = fields.get(f.name)
        if v is None:
            v = default_fields(ptype.name)[f.name]
        if f.is_text:
            raw = v.encode("utf-8", "surrogateescape") if isinstance(v, str) else bytes(v)
            if len(raw) > f.count:
                raise EncodeError(f"{f.name}: {len(raw)} bytes, at most {f.count}")
            out += raw
        elif f.array:
            if not isinstance(v, (list, tuple)) or len(v) != f.count:
                raise EncodeError(f"{f.name}: needs a list of exactly {f.count} values")
            for x in v:
                out += _pack_scalar(f, x)
        else:
            out += _pack_scalar(f, v)
    return bytes(out)


def frame(ptype, seq: int, payload: bytes, version: Optional[int] = None,
          schema_hash: Optional[int] = None) -> bytes:
    """Wrap `payload` in header and CRCs. version/schema_hash override only for tests of rejection."""
    if not 0 <= seq <= 255 or len(payload) > 255:
        raise EncodeError("seq must be 0..255 and the payload at most 255 bytes")
    h = bytearray([SYNC0, SYNC1, SCHEMA.version if version is None else version, ptype.id, seq,
                   len(payload)])
    h += struct.pack("<H", ptype.schema_hash if schema_hash is None else schema_hash)
    h += struct.pack("<H", crc16_ccitt_false(bytes(h)))
    body = bytes(h) + payload
    return body + struct.pack("<H", crc16_ccitt_false(body))


def encode(type_name: str, fields: Optional[Dict[str, object]] = None, seq: int = 0) -> bytes:
    """The complete frame of one packet. Missing fields take their defaults."""
    ptype = _ptype(type_name)
    return frame(ptype, seq, encode_payload(ptype, fields or {}))


def payload_valid(ptype, payload: bytes) -> bool:
    """Content checks beyond the CRC: every float32 finite (never NaN towards a servo)."""
    for f in ptype.fields:
        if f.type == "f32":
            for i in range(f.count):
                (x,) = struct.unpack_from("<f", payload, f.offset + 4 * i)
                if not math.isfinite(x):
                    return False
    return True


def decode_payload(ptype, payload: bytes) -> Dict[str, object]:
    """Fields of a payload whose length the caller has checked (min_payload..max_payload)."""
    out = {}
    for f in ptype.fields:
        if f.is_text:
            out[f.name] = payload[f.offset:].decode("utf-8", "surrogateescape")
        elif f.array:
            out[f.name] = list(struct.unpack_from("<" + _FMT[f.type] * f.count, payload, f.offset))
        else:
            (out[f.name],) = struct.unpack_from("<" + _FMT[f.type], payload, f.offset)
    return out


class StreamDecoder:
    """Byte-stream decoder: same rules and counters as bluefoot::exi::StreamDecoder (C++)."""

    def __init__(self):
        self.counters = {k: 0 for k in COUNTER_NAMES}
        self._buf = bytearray()
        self._last_seq = None

    @property
    def buffered(self) -> int:
        """Bytes held for a frame not yet complete."""
        return len(self._buf)

    def push(self, data: bytes) -> List[Packet]:
        """Feed bytes; returns the packets completed by them, in order."""
        out = []
        for b in data:
            if not self._buf and b != SYNC0:
                self.counters["discarded_bytes"] += 1
                continue
            self._buf.append(b)
            self._process(out)
        return out

    def _examine(self):
        """('more',) | ('drop', counter or None) | ('deliver', ptype, frame_len)."""
        buf = self._buf
        if buf[0] != SYNC0:
            return ("drop", None)
        if len(buf) < 2:
            return ("more",)
        if buf[1] != SYNC1:
            return ("drop", None)
        if len(buf) < HEADER_SIZE:
            return ("more",)
        if crc16_ccitt_false(bytes(buf[:8])) != struct.unpack_from("<H", buf, 8)[0]:
            return ("drop", "bad_header_crc")
        if buf[2] != SCHEMA.version:
            return ("drop", "version_mismatch")
        n = buf[5]
        if n > MAX_PAYLOAD:
            return ("drop", "oversize")
        ptype = SCHEMA.by_id(buf[3])
        if ptype is None:
            return ("drop", "unknown_type")
        if struct.unpack_from("<H", buf, 6)[0] != ptype.schema_hash:
            return ("drop", "schema_mismatch")
        if not ptype.min_payload <= n <= ptype.max_payload:
            return ("drop", "bad_length")
        total = HEADER_SIZE + n + CRC_SIZE
        if len(buf) < total:
            return ("more",)
        if crc16_ccitt_false(bytes(buf[:total - CRC_SIZE])) != struct.unpack_from("<H", buf, total - 2)[0]:
            return ("drop", "bad_crc")
        if not payload_valid(ptype, bytes(buf[HEADER_SIZE:HEADER_SIZE + n])):
            return ("drop", "bad_value")
        return ("deliver", ptype, total)

    def _process(self, out):
        while self._buf:
            step = self._examine()
            if step[0] == "more":
                return
            if step[0] == "deliver":
                ptype, total = step[1], step[2]
                seq = self._buf[4]
                self._count_seq(seq)
                payload = bytes(self._buf[HEADER_SIZE:total - CRC_SIZE])
                out.append(Packet(ptype.name, seq, decode_payload(ptype, payload)))
                self.counters["delivered"] += 1
                del self._buf[:total]
                continue
            if step[1] is not None:
                self.counters[step[1]] += 1
            # Re-scan the bytes after the rejected start: the next packet may begin inside them.
            nxt = self._buf.find(bytes([SYNC0]), 1)
            cut = len(self._buf) if nxt < 0 else nxt
            self.counters["discarded_bytes"] += cut
            del self._buf[:cut]

    def _count_seq(self, seq):
        if self._last_seq is not None:
            gap = (seq - self._last_seq - 1) & 0xFF
            if gap < 128:
                self.counters["seq_gaps"] += gap
            else:
                self.counters["seq_resets"] += 1
        self._last_seq = seq


def types_description() -> List[Dict[str, object]]:
    """Every packet type with its fields, wire types, units and docs (for `exi types`)."""
    out = []
    for p in SCHEMA.packets:
        fields = []
        for f in p.fields:
            d = {"name": f.name, "type": f.type, "count": f.count, "offset": f.offset, "unit": f.unit,
                 "doc": f.doc}
            if f.is_text:
                d["max_bytes"] = f.count
            if f.bits:
                d["bits"] = [{"name": b.name, "shift": b.shift, "width": b.width, "doc": b.doc}
                             for b in f.bits]
            fields.append(d)
        out.append({"name": p.name, "id": p.id, "link": p.link.name, "baud": p.link.baud, "rate_hz": p.rate_hz, "doc": p.doc,
                    "schema_hash": f"0x{p.schema_hash:04X}", "min_payload": p.min_payload,
                    "max_payload": p.max_payload, "max_frame": p.max_frame, "fields": fields})
    return out
