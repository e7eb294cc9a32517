"""COBS + CRC-32 framing of the board protocol, the same rules as protocol/link_frame.c."""

import zlib

from . import magmpc_link_pb2 as pb
from ._limits import FRAME_SIZE, MAX_COUNT, PROTOCOL_VERSION

# The largest frame the board accepts (link_frame.h): nanopb's bound on a Frame (magmpc_link.options) + CRC,
# COBS overhead, two delimiters. _limits.py is written at build time from link_frame.h and nanopb's header.
MAX_PAYLOAD = FRAME_SIZE + 4
MAX_WIRE = MAX_PAYLOAD + MAX_PAYLOAD // 254 + 3

# Rejection kinds in the order of magmpc_link_event (-1 .. -7).
REJECT_KINDS = ("oversize", "cobs", "short", "crc", "decode", "version", "type")


def crc32(data: bytes) -> int:
    """CRC-32 (IEEE 802.3, reflected, as zlib)."""
    return zlib.crc32(data) & 0xFFFFFFFF


def cobs_encode(data: bytes) -> bytes:
    out = bytearray()
    block = bytearray()
    for b in data:
        if b == 0:
            out.append(len(block) + 1)
            out += block
            block.clear()
        else:
            block.append(b)
            if len(block) == 254:
                out.append(255)
                out += block
                block.clear()
    out.append(len(block) + 1)
    out += block
    return bytes(out)


def cobs_decode(data: bytes, limit=None) -> bytes:
    """Inverse of cobs_encode; raises ValueError on invalid COBS (or output longer than `limit`)."""
    out = bytearray()
    i = 0
    n = len(data)
    while i < n:
        code = data[i]
        if code == 0:
            raise ValueError("zero byte inside a COBS block")
        i += 1
        end = i + code - 1
        if end > n:
            raise ValueError("COBS block runs past the end")
        chunk = data[i:end]
        if 0 in chunk:
            raise ValueError("zero byte inside a COBS block")
        out += chunk
        i = end
        if limit is not None and len(out) > limit:
            raise ValueError("longer than a frame")
        if code != 255 and i < n:
            out.append(0)
    return bytes(out)


def encode(frame: "pb.Frame", seq: int) -> bytes:
    """Wire bytes of a frame (version and sequence number set here), both delimiters included."""
    f = pb.Frame()
    f.CopyFrom(frame)
    f.version = PROTOCOL_VERSION
    f.seq = seq
    payload = f.SerializeToString()
    payload += crc32(payload).to_bytes(4, "little")
    wire = b"\x00" + cobs_encode(payload) + b"\x00"
    if len(wire) > MAX_WIRE:
        raise ValueError(f"frame of {len(wire)} wire bytes, the board takes at most {MAX_WIRE}")
    return wire


def _within_limits(message) -> bool:
    """nanopb's static sizes (magmpc_link.options): more entries than a field holds is a decode error."""
    for field, value in message.ListFields():
        limit = MAX_COUNT.get(f"{message.DESCRIPTOR.name}.{field.name}")
        if field.label == field.LABEL_REPEATED:
            if limit is not None and len(value) > limit:
                return False
            if field.message_type is not None and not all(_within_limits(v) for v in value):
                return False
        elif field.message_type is not None:
            if not _within_limits(value):
                return False
        elif limit is not None and isinstance(value, str) and len(value.encode()) >= limit:
            return False  # max_size counts the terminating NUL
    return True


def decode_payload(wire_body: bytes):
    """One frame's bytes between delimiters → (Frame, None) or (None, rejection kind), as the C receiver."""
    try:
        payload = cobs_decode(wire_body, MAX_PAYLOAD)
    except ValueError:
        return None, "cobs"
    if len(payload) <= 4:
        return None, "short"
    body, crc = payload[:-4], int.from_bytes(payload[-4:], "little")
    if crc32(body) != crc:
        return None, "crc"
    f = pb.Frame()
    try:
        f.ParseFromString(body)
    except Exception:  # google.protobuf.message.DecodeError and missing required fields
        return None, "decode"
    if not f.IsInitialized() or not _within_limits(f):
        return None, "decode"
    if f.version != PROTOCOL_VERSION:
        return f, "version"
    if f.WhichOneof("payload") is None:
        return None, "type"
    return f, None


class Receiver:
    """Byte stream in, frames out; every rejected frame counted by kind (the C receiver's rules)."""

    def __init__(self):
        self._buf = bytearray()
        self._overflow = False
        self.rejected = {k: 0 for k in REJECT_KINDS}
        self.foreign_version = 0  # version field of the last well-formed frame of another protocol

    @property
    def rejected_total(self) -> int:
        return sum(self.rejected.values())

    def push(self, data: bytes):
        frames = []
        for b in data:
            if b == 0:
                if not self._overflow and self._buf:
                    f, why = decode_payload(bytes(self._buf))
                    if why is None:
                        frames.append(f)
                    else:
                        self.rejected[why] += 1
                        if why == "version":
                            self.foreign_version = f.version
                self._buf.clear()
                self._overflow = False
            elif self._overflow:
                continue
            elif len(self._buf) >= MAX_WIRE:  # counted when it happens; the rest up to the delimiter dropped
                self._overflow = True
                self._buf.clear()
                self.rejected["oversize"] += 1
            else:
                self._buf.append(b)
        return frames

