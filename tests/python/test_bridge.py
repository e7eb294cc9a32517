"""The Python bridge against a fake board on a pseudo-terminal: uploads, poses, bad input, garbage and another
protocol version from the board, the device vanishing; and its record read by the C++ bridge (one format)."""

import io
import math
import os
import socket
import subprocess
import termios
import threading
import time
import tty
from types import SimpleNamespace

import pytest

import magmpc_link as ml
from magmpc_link import bridge, frames


class FakeBoard:
    """The board's end of a pty: telemetry every 20 ms, what it receives kept."""

    def __init__(self, version=ml.PROTOCOL_VERSION, garbage=False, silent=False):
        self.master, slave = os.openpty()
        tty.setraw(self.master)
        self.device = os.ttyname(slave)
        os.close(slave)  # the bridge opens it by name
        os.set_blocking(self.master, False)
        self.version, self.garbage, self.silent = version, garbage, silent
        self.received = []
        self.armed, self.last_seq = False, 0  # as the board: the last accepted frame, armed by an arm frame
        self.faults = 0  # the fault bits its telemetry reports
        self._rx = ml.Receiver()
        self._stop = False
        self._thread = threading.Thread(target=self._loop, daemon=True)
        self._thread.start()

    def _telemetry(self, t, seq):
        f = frames.Frame(version=0, seq=0)
        tel = f.telemetry
        tel.time_ms, tel.armed, tel.faults, tel.mpc_status, tel.iterations = t, self.armed, self.faults, 0, 3
        tel.primal_residual, tel.solve_instructions, tel.rejected_frames, tel.reference_available = 0, 1000, 0, 5
        tel.v, tel.omega, tel.replans, tel.missed_ticks, tel.last_seq = 0.5, 0.1, 1, 0, self.last_seq
        tel.replan_reference_ms = tel.reference_start_ms = 0
        tel.frequency, tel.amplitude, tel.slip_scale = 1.0, 0.02, 1.0
        tel.currents.extend([0.0, 0.0, 0.0, 0.5, 0, 0, 0, 0])
        tel.field.extend([0.02, 0.0, 0.0])
        if self.version == ml.PROTOCOL_VERSION:
            return ml.encode(f, seq)
        f.version, f.seq = self.version, seq
        p = f.SerializeToString()
        return b"\x00" + ml.cobs_encode(p + ml.crc32(p).to_bytes(4, "little")) + b"\x00"

    def _loop(self):
        t, seq = 1000, 1
        while not self._stop:
            try:
                data = os.read(self.master, 4096)
                for f in self._rx.push(data):
                    self.received.append(f)
                    self.last_seq = f.seq
                    if f.HasField("arm"):
                        self.armed = f.arm.armed
            except (BlockingIOError, OSError):
                pass
            if not self.silent and self.master is not None:
                w = self._telemetry(t, seq)
                if self.garbage:
                    bad = bytearray(w)
                    bad[5] ^= 0x40
                    w = bytes(bad) + b"\x00\x02\x41\x00" + w
                try:
                    os.write(self.master, w)
                except OSError:
                    pass
            t, seq = t + 20, seq + 1
            time.sleep(0.02)

    def stop(self):
        self._stop = True
        self._thread.join()

    def unplug(self):
        self.stop()
        os.close(self.master)
        self.master = None


def options(**kw):
    base = dict(port=None, baud=115200, udp=None, reference=None, obstacles=None, arm=False, stamp="board",
                format="csv", record=None, replay=None, duration=0.0, linger_ms=200, wait_board_ms=5000,
                pose_timeout_ms=None, replan_period_ms=None, telemetry_period_ms=None)
    base.update(kw)
    return SimpleNamespace(**base)


def run_with_input(opts, lines, delay=0.01):
    r, w = os.pipe()

    def feed():
        time.sleep(0.1)
        for l in lines:
            os.write(w, (l + "\n").encode())
            time.sleep(delay)
        os.close(w)

    th = threading.Thread(target=feed)
    th.start()
    out, err = io.StringIO(), io.StringIO()
    rc = bridge.run(opts, out=out, err=err, input_fd=r)
    th.join()
    os.close(r)
    return rc, out.getvalue(), err.getvalue()


def upload_run(tmp_path):
    board = FakeBoard()
    ref = tmp_path / "ref.csv"
    ref.write_text("x y theta\n" + "".join(f"{0.1 * k} {-0.2 * k} {0.01 * k}\n" for k in range(40)))
    obs = tmp_path / "obs.csv"
    obs.write_text("1 1 0.3\n-1 0.5 0.2\n")
    rec = tmp_path / "run.jsonl"
    lines = [f"{2000 + 33 * i},{0.5 * i},1.0,0.1" for i in range(10)]
    lines.insert(3, "2100 1.0 oops 0.1")
    lines.insert(7, "1 2 3")
    rc, out, err = run_with_input(options(port=board.device, reference=str(ref), obstacles=str(obs), arm=True,
                                          record=str(rec), pose_timeout_ms=300), lines)
    time.sleep(0.05)
    board.stop()
    assert rc == 0, err
    assert "stdin:4: field 'y' is not a finite number: 'oops' (line skipped)" in err
    assert "stdin:8: expected 4 fields 'stamp_ms x y theta', got 3" in err
    kinds = [f.WhichOneof("payload") for f in board.received]
    assert kinds[:6] == ["params", "obstacles", "reference", "reference", "reference", "pose"]
    assert kinds.count("arm") == 2  # armed once the board had taken a pose (telemetry's last_seq), disarmed at the end
    assert board.received[kinds.index("arm")].arm.armed
    assert kinds[-1] == "arm" and not board.received[-1].arm.armed
    assert board.received[0].params.pose_timeout_ms == 300 and not board.received[0].params.HasField("replan_period_ms")
    assert [len(f.reference.samples) for f in board.received if f.HasField("reference")] == [16, 16, 8]
    assert [f.pose.stamp_ms for f in board.received if f.HasField("pose")] == [2000 + 33 * i for i in range(10)]
    assert "the board is armed" in err
    rows = out.splitlines()
    assert rows[0] == bridge.CSV_COLUMNS
    assert len(rows) > 5 and int(rows[1].split(",")[0]) >= 1000
    assert "poses sent 10" in err and "bad input lines 2" in err and "pose latency median" in err
    return rec, out


def test_uploads_poses_and_bad_lines(tmp_path):
    upload_run(tmp_path)


def test_the_record_is_one_format_for_both_bridges(tmp_path, cli):
    rec, out = upload_run(tmp_path)
    cxx = subprocess.run([cli, "run", "--replay", str(rec)], capture_output=True, text=True)
    assert cxx.returncode == 0, cxx.stderr
    assert cxx.stdout == out  # the C++ bridge prints the recorded telemetry exactly as the Python one did
    png = tmp_path / "run.png"
    plot = subprocess.run([cli, "plot", str(rec), "--out", str(png)], capture_output=True, text=True)
    assert plot.returncode == 0, plot.stderr
    assert png.read_bytes()[:4] == b"\x89PNG"
    out2, err2 = io.StringIO(), io.StringIO()
    assert bridge.run(options(replay=str(rec)), out=out2, err=err2) == 0
    assert out2.getvalue() == out


def test_garbage_from_the_board_is_counted(tmp_path):
    board = FakeBoard(garbage=True)
    out, err = io.StringIO(), io.StringIO()
    r, w = os.pipe()
    rc = bridge.run(options(port=board.device, duration=0.5), out=out, err=err, input_fd=r)
    board.stop()
    os.close(w)
    os.close(r)
    assert rc == 0, err.getvalue()
    n = len(out.getvalue().splitlines()) - 1
    assert n > 10
    import re
    m = re.search(r"\(short (\d+), crc (\d+)\)", err.getvalue())
    assert m, err.getvalue()
    assert abs(int(m[1]) - n) <= 1 and abs(int(m[2]) - n) <= 1, err.getvalue()  # one of each per telemetry frame


def test_a_board_of_another_version_is_not_driven():
    board = FakeBoard(version=2)
    rc, out, err = run_with_input(options(port=board.device, arm=True), [])
    time.sleep(0.05)
    board.stop()
    assert rc == bridge.BOARD
    assert "speaks protocol version 2, this bridge version 1: not driving it" in err
    assert board.received == []


def test_a_silent_board_is_reported():
    board = FakeBoard(silent=True)
    rc, out, err = run_with_input(options(port=board.device, wait_board_ms=200), [])
    board.stop()
    assert rc == bridge.BOARD
    assert f"no frame from the board on {board.device} within 200 ms" in err


def test_a_vanishing_device_ends_the_bridge_cleanly():
    board = FakeBoard()
    threading.Timer(0.3, board.unplug).start()
    r, w = os.pipe()
    out, err = io.StringIO(), io.StringIO()
    rc = bridge.run(options(port=board.device, duration=5), out=out, err=err, input_fd=r)
    os.close(w)
    os.close(r)
    assert rc == bridge.DEVICE_GONE, err.getvalue()
    assert "disappeared" in err.getvalue() and "the board's pose timeout takes over" in err.getvalue()


def test_input_files_have_located_errors(tmp_path):
    ref = tmp_path / "ref.csv"
    ref.write_text("0 0 0\n1 1\n")
    rc, out, err = run_with_input(options(port="/dev/null", reference=str(ref)), [])
    assert rc == bridge.USAGE
    assert f"{ref}:2: a reference row has 3 fields 'x y theta', this one 2" in err
    ref.write_text("0 0 inf\n")
    rc, out, err = run_with_input(options(port="/dev/null", reference=str(ref)), [])
    assert f"{ref}:1: field 'theta' is not a finite number: 'inf'" in err
    bad = tmp_path / "bad.jsonl"
    bad.write_text('{"t_ms": 1, "dir": "tx", "hex": "zz"}\n')
    rc, out, err = run_with_input(options(replay=str(bad)), [])
    assert rc == bridge.USAGE and f"{bad}:1: field 'hex' missing or not hexadecimal" in err


def _send_from(source, port, lines):
    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    s.bind((source, 0))
    for line in lines:
        s.sendto(line.encode(), ("127.0.0.1", port))
        time.sleep(0.02)
    s.close()


def test_udp_takes_poses_only_from_its_allowed_senders():
    # as the C++ bridge (tests/firmware/test_serial_bridge.cpp, Bridge.UdpTakesPosesOnlyFromItsAllowedSenders):
    # loopback by default, and with an allow-list every datagram from anyone else dropped and counted
    board = FakeBoard()

    def send():
        time.sleep(0.3)
        _send_from("127.0.0.2", 47235, ["0 9 9 0\n"] * 3)
        _send_from("127.0.0.1", 47235, ["0 1 2 0.5\n", "0 2 2 0.5\n"])

    th = threading.Thread(target=send)
    th.start()
    out, err = io.StringIO(), io.StringIO()
    rc = bridge.run(options(port=board.device, udp=47235, udp_allow=["127.0.0.1"], stamp="now", duration=0.8),
                    out=out, err=err)
    th.join()
    time.sleep(0.05)
    board.stop()
    assert rc == 0, err.getvalue()
    assert "udp: a datagram from 127.0.0.2 dropped" in err.getvalue()
    assert "udp datagrams dropped 3" in err.getvalue()
    xs = [f.pose.x for f in board.received if f.WhichOneof("payload") == "pose"]
    assert xs == [1.0, 2.0]


def test_udp_beyond_loopback_needs_an_allow_list():
    err = io.StringIO()
    assert bridge.run(options(port="/nonexistent/device", udp=47236, udp_bind="0.0.0.0"), out=io.StringIO(),
                      err=err) == bridge.USAGE
    assert "--udp-bind 0.0.0.0 listens beyond this machine" in err.getvalue()
    err = io.StringIO()
    assert bridge.run(options(port="/nonexistent/device", udp=47236, udp_allow=["10.0.0"]), out=io.StringIO(),
                      err=err) == bridge.USAGE
    assert "--udp-allow 10.0.0: not an IPv4 address" in err.getvalue()


def _clock_lag(rate, lag_ms):
    # as tests/firmware/test_link.cpp's clock_lag: telemetry every 100 ms of host time, the board's
    # crystal at `rate`, delays of 1 ms + up to 20 ms (every 13th up to 80 ms), the same pseudo-random sequence
    from magmpc_link.board_clock import BoardClock
    clock, lcg, worst = BoardClock(), 12345, 0.0

    def uniform():
        nonlocal lcg
        lcg = (lcg * 1664525 + 1013904223) % 2 ** 32
        return (lcg >> 8) / 16777216.0

    board = lambda host: 1000.0 + rate * host  # noqa: E731
    for i in range(300):
        sent = 100.0 * i
        delay = 1.0 + (80.0 if i % 13 == 0 else 20.0) * uniform()
        clock.observe(sent + delay, math.floor(board(sent)))
        for _ in range(4):
            t = sent + delay + 100.0 * uniform()
            est, truth = clock.board_now(t), board(t)
            assert est <= truth, f"rate {rate}, frame {i}: a stamp in the board's future"
            if sent >= 2000.0:
                worst = max(worst, truth - est)
                assert truth - est <= lag_ms, f"rate {rate}, frame {i}"
    return worst


@pytest.mark.parametrize("rate", [0.85, 1.0, 1.15])
def test_the_board_clock_is_never_ahead_at_any_drift(rate):
    assert _clock_lag(rate, 18.0) > 0.0  # the C++ estimator's bound, on the same sequence


def test_the_boards_faults_are_named_at_once():
    # as the C++ bridge (Bridge.ReportsTheBoardsFaultsByNameAtOnce): each fresh bit once, by the protocol's name
    board = FakeBoard()
    r, w = os.pipe()  # an input that stays open and silent

    def faults():
        time.sleep(0.3)
        board.faults = 1
        time.sleep(0.2)
        board.faults = 1 | 2

    th = threading.Thread(target=faults)
    th.start()
    out, err = io.StringIO(), io.StringIO()
    rc = bridge.run(options(port=board.device, duration=0.8), out=out, err=err, input_fd=r)
    th.join()
    board.stop()
    os.close(r)
    os.close(w)
    assert rc == 0, err.getvalue()
    assert "the board reports FAULT_POSE_TIMEOUT at board time" in err.getvalue()
    assert "the board reports FAULT_COILS at board time" in err.getvalue()
    assert "FAULT_POSE_TIMEOUT|FAULT_COILS" not in err.getvalue()
