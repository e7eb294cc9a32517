"""Framing and frames against the C side: byte for byte with the C++ encoder, decoded by it, and the same
rejection of bad frames by kind."""

import json
import random
import subprocess
import zlib

import pytest

import magmpc_link as ml
from magmpc_link import frames


def cxx_encode(cli, *words, seq=0):
    return subprocess.run([cli, "encode", *map(str, words), "--seq", str(seq)], check=True, capture_output=True).stdout


def cxx_decode(cli, data: bytes):
    r = subprocess.run([cli, "decode"], input=data, capture_output=True)
    return [json.loads(l) for l in r.stdout.decode().splitlines()], r.stderr.decode().strip()


def test_crc32_is_ieee_802_3():
    assert ml.crc32(b"123456789") == 0xCBF43926
    assert ml.crc32(b"") == 0


@pytest.mark.parametrize("n", [0, 1, 2, 253, 254, 255, 256, 507, 508, 600])
def test_cobs_round_trip_and_no_zero_inside(n):
    rng = random.Random(n)
    for zeros in (0.0, 0.1, 1.0):
        data = bytes(0 if rng.random() < zeros else rng.randrange(1, 256) for _ in range(n))
        enc = ml.cobs_encode(data)
        assert 0 not in enc
        assert len(enc) <= n + n // 254 + 1
        assert ml.cobs_decode(enc) == data


def test_cobs_rejects_what_the_c_decoder_rejects():
    for bad in (b"\x03\x41", b"\x02\x00", b"\x00"):
        with pytest.raises(ValueError):
            ml.cobs_decode(bad)


CASES = [
    (("pose", 0, 0, 0, 0), frames.pose(0, 0, 0, 0)),
    (("pose", 123, 1.5, -2.0, 0.25), frames.pose(123, 1.5, -2.0, 0.25)),
    (("pose", 4294967295, -1e-7, 3.4e38, -3.14159274), frames.pose(4294967295, -1e-7, 3.4e38, -3.14159274)),
    (("arm", 1), frames.arm(True)),
    (("arm", 0), frames.arm(False)),
    (("reference", 0, 1, 0, 0, 0, 1, 2, 3), frames.reference(0, [(0, 0, 0), (1, 2, 3)], restart=True)),
    (("reference", 32, 0) + tuple(v for k in range(16) for v in (0.1 * k, -0.2 * k, 0.01 * k)),
     frames.reference(32, [(0.1 * k, -0.2 * k, 0.01 * k) for k in range(16)])),
    (("obstacles",), frames.obstacles([])),
    (("obstacles", 1, 2, 0.5, -1, -2, 0.25), frames.obstacles([(1, 2, 0.5), (-1, -2, 0.25)])),
    (("params", 200, 1000, 100), frames.params(200, 1000, 100)),
    (("params", 0, 0, 0), frames.params(0, 0, 0)),
    (("moving-obstacles", 500, 1, 2, 0.5, 0.125, -0.25, 0.01), frames.obstacles([(1, 2, 0.5, 0.125, -0.25, 0.01)], stamp_ms=500)),
]


@pytest.mark.parametrize("words,frame", CASES, ids=[" ".join(map(str, w[:3])) for w, _ in CASES])
@pytest.mark.parametrize("seq", [0, 1, 300, 4294967295])
def test_byte_for_byte_with_the_cxx_encoder(cli, words, frame, seq):
    assert ml.encode(frame, seq) == cxx_encode(cli, *words, seq=seq)


def test_the_cxx_decoder_reads_python_frames(cli):
    stream = b"".join(ml.encode(f, i) for i, (_, f) in enumerate(CASES))
    got, err = cxx_decode(cli, stream)
    assert err == "rejected frames: 0"
    assert [g["seq"] for g in got] == list(range(len(CASES)))
    assert got[1]["pose"] == {"stamp_ms": 123, "x": 1.5, "y": -2.0, "theta": 0.25}
    assert got[6]["reference"]["first_index"] == 32 and len(got[6]["reference"]["samples"]) == 16
    assert got[8]["obstacles"] == [[1, 2, 0.5], [-1, -2, 0.25]]
    assert got[9]["params"] == {"pose_timeout_ms": 200, "replan_period_ms": 1000, "telemetry_period_ms": 100}
    assert got[11]["obstacles"] == [[1, 2, 0.5, 0.125, -0.25, pytest.approx(0.01, rel=1e-6)]]
    assert got[11]["obstacles_stamp_ms"] == 500


def test_python_reads_cxx_frames(cli):
    rx = ml.Receiver()
    got = []
    for i, (words, _) in enumerate(CASES):
        got += rx.push(cxx_encode(cli, *words, seq=i))
    assert rx.rejected_total == 0
    assert [f.seq for f in got] == list(range(len(CASES)))
    assert got[2].pose.stamp_ms == 4294967295 and got[2].pose.theta == pytest.approx(-3.14159274, rel=1e-7)
    assert len(got[6].reference.samples) == 16 and not got[6].reference.HasField("restart")


def _raw_frame(payload: bytes) -> bytes:
    return b"\x00" + ml.cobs_encode(payload + zlib.crc32(payload).to_bytes(4, "little")) + b"\x00"


def bad_stream():
    """One frame of every rejection kind, each followed by a good frame, the same bytes for both receivers."""
    good = ml.encode(frames.pose(1, 2, 3, 4), 1)
    crc = bytearray(ml.encode(frames.pose(1, 2, 3, 4), 2))
    crc[5] ^= 0x01
    other = frames.pose(1, 2, 3, 4)
    other.version, other.seq = 7, 3
    version = _raw_frame(other.SerializeToString())
    empty = ml.frames.Frame(version=1, seq=4)
    no_payload = _raw_frame(empty.SerializeToString())
    too_many = frames.obstacles([(0, 0, 1)] * 4)
    too_many.version, too_many.seq = 1, 5
    too_many.obstacles.obstacles.add(x=0, y=0, radius=1)  # 5 > the board's 4
    over_count = _raw_frame(too_many.SerializeToString())
    truncated = _raw_frame(frames.pose(1, 2, 3, 4).SerializeToString()[:5])
    parts = [bytes(crc), b"\x00\x02\x41\x00", b"\x00\x05\x41\x00", version, no_payload, over_count, truncated,
             b"\x00" + bytes([0x41] * 400) + b"\x00"]
    return b"".join(p + good for p in parts), len(parts)


def test_bad_frames_rejected_by_kind_as_the_c_receiver(cli):
    stream, n = bad_stream()
    rx = ml.Receiver()
    got = rx.push(stream)
    assert len(got) == n
    assert rx.rejected == {"oversize": 1, "cobs": 1, "short": 1, "crc": 1, "decode": 2, "version": 1, "type": 1}
    assert rx.foreign_version == 7
    cxx, err = cxx_decode(cli, stream)
    assert len(cxx) == n
    assert err == "rejected frames: 8 oversize=1 cobs=1 short=1 crc=1 decode=2 version=1 type=1"


def test_random_bytes_never_crash_and_match_the_c_receiver(cli):
    rng = random.Random(17)
    good = [ml.encode(f, i) for i, (_, f) in enumerate(CASES)]
    chunks = []
    for _ in range(400):
        g = bytearray(rng.choice(good))
        if rng.random() < 0.5:
            for _ in range(rng.randrange(1, 4)):
                g[rng.randrange(len(g))] = rng.randrange(256)
        chunks.append(bytes(g))
    stream = b"".join(chunks)
    rx = ml.Receiver()
    ours = rx.push(stream)
    cxx, err = cxx_decode(cli, stream)
    assert len(ours) == len(cxx)
    assert [f.seq for f in ours] == [c["seq"] for c in cxx]
    kinds = "".join(f" {k}={v}" for k, v in rx.rejected.items() if v)
    assert err == f"rejected frames: {rx.rejected_total}{kinds}"


def test_oversized_frames_refused_on_the_way_out():
    with pytest.raises(ValueError):
        frames.reference(0, [(0, 0, 0)] * 17)
    with pytest.raises(ValueError):
        frames.obstacles([(0, 0, 1)] * 5)


def test_fault_bits_by_the_protocols_names():
    # The names and bits of the .proto's enum Fault, which the board's bits are (firmware/app/app.h); the C++
    # side names them the same (tests/firmware/test_link.cpp, Link.FaultBitsByTheProtocolsNames).
    assert frames.fault_names(0) == "none"
    assert frames.fault_names(1) == "FAULT_POSE_TIMEOUT"
    assert frames.fault_names(1 | 2 | 4) == "FAULT_POSE_TIMEOUT|FAULT_COILS|FAULT_SOLVER"
    assert frames.fault_names(16) == "FLAG_REFERENCE_END"
    assert frames.fault_names(8 | 2) == "FAULT_COILS|FAULT_DRIVER"
    assert frames.fault_names(32 | 2) == "FAULT_COILS|bit 5"
