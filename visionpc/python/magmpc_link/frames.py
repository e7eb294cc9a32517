"""Builders of the host-to-board frames, the same fields set as magmpc::link's (visionpc/cpp/link.cpp), so
that both encoders give the same bytes."""

from . import magmpc_link_pb2 as pb
from ._limits import MAX_COUNT

Frame = pb.Frame


def pose(stamp_ms: int, x: float, y: float, theta: float) -> "pb.Frame":
    f = pb.Frame(version=0, seq=0)
    f.pose.stamp_ms = stamp_ms
    f.pose.x, f.pose.y, f.pose.theta = x, y, theta
    return f


def reference(first_index: int, samples, restart: bool = False) -> "pb.Frame":
    """A segment of reference samples (x, y, theta) from index first_index; restart starts a new reference."""
    samples = list(samples)
    if len(samples) > MAX_COUNT["ReferenceSegment.samples"]:
        raise ValueError(f"too many samples in one segment ({len(samples)} > {MAX_COUNT['ReferenceSegment.samples']})")
    f = pb.Frame(version=0, seq=0)
    f.reference.first_index = first_index
    for x, y, th in samples:
        f.reference.samples.add(x=x, y=y, theta=th)
    if restart:
        f.reference.restart = True
    return f


def reference_segments(samples, restart: bool = True):
    """The whole reference as segments of the largest size a frame takes."""
    n = MAX_COUNT["ReferenceSegment.samples"]
    samples = list(samples)
    return [reference(i, samples[i:i + n], restart and i == 0) for i in range(0, len(samples), n)]


def obstacles(discs, stamp_ms=None) -> "pb.Frame":
    """Discs (x, y, radius), or moving ones (x, y, radius, vx, vy, growth) where they are at the board time
    stamp_ms (None: on arrival)."""
    discs = list(discs)
    if len(discs) > MAX_COUNT["Obstacles.obstacles"]:
        raise ValueError(f"too many obstacles ({len(discs)} > {MAX_COUNT['Obstacles.obstacles']})")
    f = pb.Frame(version=0, seq=0)
    f.obstacles.SetInParent()
    for d in discs:
        if len(d) == 3:
            f.obstacles.obstacles.add(x=d[0], y=d[1], radius=d[2])
        elif len(d) == 6:
            f.obstacles.obstacles.add(x=d[0], y=d[1], radius=d[2], vx=d[3], vy=d[4], growth=d[5])
        else:
            raise ValueError(f"an obstacle is (x, y, radius) or (x, y, radius, vx, vy, growth), not {len(d)} values")
    if stamp_ms is not None:
        f.obstacles.stamp_ms = stamp_ms
    return f


def arm(armed: bool) -> "pb.Frame":
    f = pb.Frame(version=0, seq=0)
    f.arm.armed = bool(armed)
    return f


def params(pose_timeout_ms=None, replan_period_ms=None, telemetry_period_ms=None) -> "pb.Frame":
    f = pb.Frame(version=0, seq=0)
    f.params.SetInParent()
    if pose_timeout_ms is not None:
        f.params.pose_timeout_ms = pose_timeout_ms
    if replan_period_ms is not None:
        f.params.replan_period_ms = replan_period_ms
    if telemetry_period_ms is not None:
        f.params.telemetry_period_ms = telemetry_period_ms
    return f


def kind(frame) -> str:
    """The payload's name: pose, reference, obstacles, arm, params, telemetry, ready (or None)."""
    return frame.WhichOneof("payload")


def fault_names(faults: int) -> str:
    """The fault and condition bits of Telemetry.faults by name, as the .proto's enum Fault spells them
    ("FAULT_POSE_TIMEOUT|FAULT_COILS"; "none" for 0; an unknown bit as "bit N"), as magmpc::link::fault_names."""
    if faults == 0:
        return "none"
    names = []
    for bit in range(32):
        b = 1 << bit
        if faults & b:
            names.append(pb.Fault.Name(b) if b in pb.Fault.values() else f"bit {bit}")
    return "|".join(names)
