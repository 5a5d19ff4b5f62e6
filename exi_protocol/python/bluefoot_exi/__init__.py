"""BlueFoot EXI packet protocol for Python (tools, ground station). The codec is built at import time
from the one schema file, exi_protocol/schema/exi_packets.toml; see docs/protocol.md."""
from .codec import (SCHEMA, EncodeError, Packet, StreamDecoder, decode_payload, default_fields,
                    encode, types_description)
from .crc import CHECK_VALUE, crc16_ccitt_false

__all__ = ["SCHEMA", "EncodeError", "Packet", "StreamDecoder", "decode_payload", "default_fields",
           "encode", "types_description", "CHECK_VALUE", "crc16_ccitt_false"]
