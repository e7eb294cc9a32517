"""A board on a serial port (python3-serial): frames out, frames in."""

import os
import select
import time

import serial

from .framing import Receiver, encode


class DeviceGone(Exception):
    """The serial device went away (unplugged, hung up): the link is over."""


class Board:
    def __init__(self, port: str, baud: int = 115200):
        try:
            self._serial = serial.Serial(port, baudrate=baud, timeout=0, write_timeout=1.0)
        except (serial.SerialException, OSError) as e:
            raise OSError(f"serial: cannot open {port}: {e}") from e
        self.port = port
        self.receiver = Receiver()
        self._seq = 1
        self._pending = []

    def close(self):
        self._serial.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def fileno(self) -> int:
        return self._serial.fileno()

    def write(self, data: bytes):
        try:
            self._serial.write(data)
            self._serial.flush()
        except (serial.SerialException, OSError) as e:
            raise DeviceGone(f"serial: {self.port} disappeared ({e})") from e

    def send(self, frame, seq=None) -> bytes:
        """Encodes and sends a frame; returns its wire bytes."""
        if seq is None:
            seq = self._seq
            self._seq += 1
        wire = encode(frame, seq)
        self.write(wire)
        return wire

    def read(self, timeout: float) -> bytes:
        """Bytes that arrive within `timeout` seconds (as soon as some are there)."""
        try:
            ready, _, _ = select.select([self.fileno()], [], [], max(0.0, timeout))
            if not ready:
                return b""
            data = os.read(self.fileno(), 4096)
        except InterruptedError:
            return b""
        except (OSError, ValueError) as e:
            raise DeviceGone(f"serial: {self.port} disappeared ({e})") from e
        if not data:  # readable and empty: hung up
            raise DeviceGone(f"serial: {self.port} disappeared (hung up)")
        return data

    def next(self, timeout: float = 1.0):
        """The next frame from the board, or None after `timeout` seconds without one."""
        end = time.monotonic() + timeout
        while not self._pending:
            left = end - time.monotonic()
            if left <= 0:
                return None
            self._pending.extend(self.receiver.push(self.read(left)))
        return self._pending.pop(0)

    def next_of(self, kind: str, timeout: float = 5.0):
        """The next frame with this payload (telemetry, ready, …), skipping others; None on a timeout."""
        end = time.monotonic() + timeout
        while True:
            f = self.next(max(0.0, end - time.monotonic()))
            if f is None or f.WhichOneof("payload") == kind:
                return f
