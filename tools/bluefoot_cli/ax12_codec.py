"""Dynamixel Protocol 1.0 (AX-12A) packets in Python, the same rules as the C++ library
firmware/lib/ax12 (protocol.h, parser.h); both are checked against
firmware/lib/ax12/golden/vectors.txt.

    instruction: FF FF ID LEN INSTR P1..PN CHK     status: FF FF ID LEN ERR P1..PN CHK
    LEN = N + 2, CHK = ~(ID + LEN + INSTR/ERR + P1 + ... + PN) & 0xFF
"""
HEADER = 0xFF
BROADCAST_ID = 0xFE
MAX_LEN = 255
MAX_PARAMS = MAX_LEN - 2

INSTRUCTIONS = {0x01: "PING", 0x02: "READ", 0x03: "WRITE", 0x04: "REG_WRITE", 0x05: "ACTION",
                0x06: "RESET", 0x83: "SYNC_WRITE"}
ERROR_BITS = ["input_voltage", "angle_limit", "overheating", "range", "checksum", "overload",
              "instruction"]


class EncodeError(ValueError):
    pass


class ParseError(ValueError):
    """A malformed packet; `code` is the C++ parse_error_name() of the failed check."""

    def __init__(self, code, message):
        super().__init__(message)
        self.code = code


def checksum(body):
    return (~sum(body)) & 0xFF


def encode_instruction(pid, code, params):
    if len(params) > MAX_PARAMS:
        raise EncodeError(f"{len(params)} parameters: at most {MAX_PARAMS} fit (LEN <= 255)")
    body = [pid, len(params) + 2, code] + list(params)
    return bytes([HEADER, HEADER] + body + [checksum(body)])


def encode_status(pid, error, params):
    return encode_instruction(pid, error, params)


def encode_ping(pid):
    return encode_instruction(pid, 0x01, [])


def encode_read(pid, address, length):
    return encode_instruction(pid, 0x02, [address, length])


def encode_write(pid, address, data):
    return encode_instruction(pid, 0x03, [address] + list(data))


def encode_sync_write(address, length, items):
    """`items`: list of (id, [length bytes])."""
    if length < 1:
        raise EncodeError("--length must be at least 1")
    params = [address, length]
    for pid, data in items:
        if len(data) != length:
            raise EncodeError(f"id {pid} has {len(data)} data bytes, --length says {length}")
        params += [pid] + list(data)
    return encode_instruction(BROADCAST_ID, 0x83, params)


def classify(pid, code):
    """'instruction' or 'status', by the rule of parser.h classify()."""
    if pid == BROADCAST_ID or code in INSTRUCTIONS or code & 0x80:
        return "instruction"
    return "status"


def parse_packet(data):
    """One whole packet -> dict(id, len, code, parameters, checksum, checksum_ok). Raises
    ParseError for a layout error; a wrong checksum is returned with checksum_ok False."""
    n = len(data)
    if n < 6:
        raise ParseError("too_short", f"{n} bytes: a packet has at least 6")
    if data[0] != HEADER or data[1] != HEADER:
        raise ParseError("bad_header", f"starts {data[0]:02X} {data[1]:02X}, expected FF FF")
    if data[2] == HEADER:
        raise ParseError("bad_id", "ID 0xFF is not valid (it reads as a header byte)")
    length = data[3]
    if length < 2:
        raise ParseError("bad_length", f"LEN {length} is less than 2")
    if n < length + 4:
        raise ParseError("truncated", f"LEN {length} needs {length + 4} bytes, got {n}")
    if n > length + 4:
        raise ParseError("trailing_bytes", f"LEN {length} needs {length + 4} bytes, got {n}")
    want = checksum(data[2:-1])
    return {"id": data[2], "len": length, "code": data[4], "parameters": list(data[5:-1]),
            "checksum": data[-1], "expected_checksum": want, "checksum_ok": want == data[-1]}
