"""The firmware in QEMU with its USART on a pseudo-terminal, driven as a user's tracker drives a real board:
the Python package over pyserial, and both bridges (C++ and Python) as processes, killed mid-run to show the
board's own pose timeout taking the coils to zero. QEMU runs in real time here (see firmware/README.md)."""

import math
import os
import re
import signal
import subprocess
import sys
import time

import pytest

import magmpc_link as ml
from magmpc_link import frames

pytestmark = pytest.mark.qemu

POSE_TIMEOUT_FAULT = 0x01  # MAGMPC_APP_FAULT_POSE_TIMEOUT


def circle(k):  # the benchmark circle (shared/BENCHMARK.md): radius 2 mm, samples at 1 s
    w = 0.25 * k
    return (2.0 * math.sin(w), -2.0 * math.cos(w), w)


@pytest.fixture
def board_device(firmware_elf, cli, tmp_path):
    q = subprocess.Popen([cli, "qemu", firmware_elf, "--log", str(tmp_path / "qemu.log")], stdout=subprocess.PIPE,
                         text=True)
    device = q.stdout.readline().strip()
    assert re.fullmatch(r"/dev/pts/\d+", device), device
    yield device
    q.send_signal(signal.SIGTERM)
    q.wait(timeout=10)


def telemetry_until(board, pred, timeout=5.0):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        f = board.next_of("telemetry", timeout=end - time.monotonic())
        if f is not None and pred(f.telemetry):
            return f.telemetry
    return None


def test_the_python_package_closes_the_loop_over_the_pty(board_device):
    with ml.Board(board_device) as board:
        first = board.next_of("telemetry", timeout=10)
        assert first is not None, "no telemetry from the board"
        board.send(frames.params(pose_timeout_ms=2000))
        for seg in frames.reference_segments([circle(k) for k in range(60)]):
            board.send(seg)
        x, y, th = 0.1, -2.1, 0.05  # a simulated robot driven by the board's commands
        v = om = 0.0
        while (f := board.next(timeout=0)) is not None:  # the freshest board time: older frames waited
            if f.HasField("telemetry"):
                first = f
        last = first.telemetry.time_ms
        board.send(frames.pose(last, x, y, th))
        board.send(frames.arm(True))
        replans, max_current, worst_v, faults = 0, 0.0, 0.0, 0
        end = time.monotonic() + 8
        while time.monotonic() < end:
            f = board.next_of("telemetry", timeout=2)
            assert f is not None
            t = f.telemetry
            dt = 1e-3 * (t.time_ms - last)
            last = t.time_ms
            x += v * dt * math.cos(th + 0.5 * om * dt)
            y += v * dt * math.sin(th + 0.5 * om * dt)
            th += om * dt
            v, om = t.v, t.omega
            board.send(frames.pose(t.time_ms, x, y, th))
            replans = t.replans
            faults |= t.faults
            worst_v = max(worst_v, abs(t.v))
            if t.armed:
                max_current = max([max_current] + [abs(c) for c in t.currents])
        assert faults & 0x07 == 0, f"faults {faults:#x}"
        assert replans >= 5
        assert 0 < worst_v <= 1.0 + 1e-6  # commands move the robot, within the bound
        assert max_current > 0.01  # the coils carry current


def test_bad_frames_are_rejected_and_counted_by_the_board(board_device):
    with ml.Board(board_device) as board:
        t0 = board.next_of("telemetry", timeout=10)
        assert t0 is not None
        before = t0.telemetry.rejected_frames
        good = ml.encode(frames.pose(0, 1, 1, 0), 50)
        crc = bytearray(good)
        crc[4] ^= 0x01
        other = frames.arm(True)
        other.version, other.seq = 9, 51
        p = other.SerializeToString()
        foreign = b"\x00" + ml.cobs_encode(p + ml.crc32(p).to_bytes(4, "little")) + b"\x00"
        nan_pose = ml.encode(frames.pose(0, float("nan"), 0, 0), 52)
        bad = [bytes(crc), good[:6] + b"\x00", ml.encode(frames.Frame(version=1, seq=53), 53), nan_pose, foreign,
               ml.encode(frames.obstacles([(0, 0, -1)]), 54)]
        for b in bad:
            board.write(b)
        t = telemetry_until(board, lambda t: t.rejected_frames >= before + len(bad), timeout=5)
        assert t is not None, "the board did not count every bad frame"
        time.sleep(0.3)
        t = board.next_of("telemetry", timeout=2).telemetry
        assert t.rejected_frames == before + len(bad)  # each exactly once
        assert not t.armed  # the foreign arm frame was not obeyed


def start_bridge(kind, cli, device, ref, record):
    args = ["run", "--port", device, "--reference", str(ref), "--arm", "--stamp", "now", "--record", str(record)]
    cmd = [cli] + args if kind == "cxx" else [sys.executable, "-m", "magmpc_link"] + args
    return subprocess.Popen(cmd, stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            bufsize=1)


@pytest.mark.parametrize("kind", ["cxx", "python"])
def test_a_killed_bridge_leaves_the_board_to_its_pose_timeout(kind, board_device, cli, tmp_path):
    ref = tmp_path / "ref.csv"
    ref.write_text("".join("%.6f %.6f %.6f\n" % circle(k) for k in range(60)))
    bridge = start_bridge(kind, cli, board_device, ref, tmp_path / "run.jsonl")
    header = bridge.stdout.readline().strip()
    assert header.startswith("time_ms,armed,faults")
    cols = header.split(",")
    armed_with_current = False
    end = time.monotonic() + 20
    while time.monotonic() < end and not armed_with_current:
        bridge.stdin.write("0 0.1 -2.1 0.05\n")  # a pose every telemetry frame (stamped 'now' by the bridge)
        bridge.stdin.flush()
        row = dict(zip(cols, bridge.stdout.readline().strip().split(",")))
        currents = [abs(float(row[f"i{e}"])) for e in range(8)]
        armed_with_current = row["armed"] == "1" and int(row["faults"]) == 0 and max(currents) > 0.01
    assert armed_with_current, "the board never ran armed with current through the bridge"
    bridge.send_signal(signal.SIGKILL)  # the bridge dies: no disarm, no more poses
    bridge.wait(timeout=5)
    with ml.Board(board_device) as board:  # QEMU reconnects the pty within its 1 s poll
        seen = []
        end = time.monotonic() + 5
        while time.monotonic() < end:
            f = board.next_of("telemetry", timeout=end - time.monotonic())
            if f is not None:
                seen.append(f.telemetry)
        assert seen, "no telemetry after the bridge died"
        faulted = [t for t in seen if t.faults & POSE_TIMEOUT_FAULT]
        assert faulted, "the pose timeout never latched"
        t_fault = faulted[0].time_ms
        # the fault ramp brings the field to zero within 100 ms; every later frame carries exactly zero current
        late = [t for t in seen if t.time_ms >= t_fault + 100]
        assert late
        assert all(c == 0.0 for t in late for c in t.currents)
        assert all(t.armed for t in faulted)  # latched, not silently disarmed: re-arming is the host's decision
