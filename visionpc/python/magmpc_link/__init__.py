"""magmpc_link: the vision PC's side of the magmpc coil driver protocol.

Frames are the messages of protocol/magmpc_link.proto (``magmpc_link_pb2``, generated at build time
by Debian's protobuf compiler); on the wire a frame is ``0x00 COBS(protobuf ‖ CRC-32 little endian) 0x00``,
exactly as the board's C framing (protocol/link_frame.c) and the C++ library magmpc::link.

    from magmpc_link import Board, frames
    with Board("/dev/ttyUSB0") as board:
        board.send(frames.reference(0, samples, restart=True))
        board.send(frames.pose(stamp_ms, x, y, theta))
        board.send(frames.arm(True))
        for frame in board.frames(timeout=1.0): ...
"""

try:  # the package's two dependencies, both Debian's: say which package to install when one is missing
    import google.protobuf  # noqa: F401
except ImportError as e:
    raise ImportError("magmpc_link needs protobuf for Python: on Debian, apt-get install python3-protobuf "
                      "(and run it with that interpreter, /usr/bin/python3)") from e
try:
    import serial  # noqa: F401
except ImportError as e:
    raise ImportError("magmpc_link needs pyserial: on Debian, apt-get install python3-serial "
                      "(and run it with that interpreter, /usr/bin/python3)") from e

from .framing import (MAX_WIRE, PROTOCOL_VERSION, REJECT_KINDS, Receiver, cobs_decode, cobs_encode, crc32,
                      decode_payload, encode)
from . import frames
from .board import Board, DeviceGone

__all__ = ["MAX_WIRE", "PROTOCOL_VERSION", "REJECT_KINDS", "Receiver", "cobs_decode", "cobs_encode", "crc32",
           "decode_payload", "encode", "frames", "Board", "DeviceGone"]
