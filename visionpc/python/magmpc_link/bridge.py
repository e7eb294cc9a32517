"""The bridge, as `magmpc-link run` (visionpc/cpp/bridge.cpp): poses in (CSV `stamp_ms x y theta` on stdin or
UDP datagrams), the reference and obstacles uploaded, arm/disarm, telemetry out as CSV or JSON lines, every
line and frame recorded (JSON lines: t_ms, dir tx|rx|in, hex|line — the C++ bridge's format)."""

import json
import math
import os
import select
import signal
import socket
import statistics
import sys
import time

from . import frames
from .board import Board, DeviceGone
from .board_clock import BoardClock
from .framing import PROTOCOL_VERSION, REJECT_KINDS, Receiver
from ._limits import MAX_COUNT

OK, USAGE, BOARD, DEVICE_GONE = 0, 2, 3, 4

CSV_COLUMNS = ("time_ms,armed,faults,mpc_status,iterations,solve_instructions,v,omega,replans,rejected_frames,"
               "missed_ticks,reference_available,frequency,amplitude,slip_scale,field_x,field_y,field_z," +
               ",".join(f"i{e}" for e in range(8)))


class InputError(ValueError):
    pass


def _fields(line: str):
    for sep in ",;\t\r":
        line = line.replace(sep, " ")
    return line.split()


def _finite(text: str, name: str) -> float:
    try:
        v = float(text)
    except ValueError:
        raise InputError(f"field '{name}' is not a finite number: '{text}'") from None
    if not math.isfinite(v) or abs(v) > 3.4028234663852886e38:
        raise InputError(f"field '{name}' is not a finite number: '{text}'")
    return v


def parse_pose_line(line: str):
    """`stamp_ms x y theta` → (stamp_ms, x, y, theta); InputError saying which field is wrong."""
    f = _fields(line)
    if len(f) != 4:
        raise InputError(f"expected 4 fields 'stamp_ms x y theta', got {len(f)}")
    if not f[0].isdigit() or int(f[0]) > 0xFFFFFFFF:
        raise InputError(f"field 'stamp_ms' is not a whole number of ms in [0, 2^32): '{f[0]}'")
    return (int(f[0]),) + tuple(_finite(v, n) for v, n in zip(f[1:], ("x", "y", "theta")))


def read_triples(path: str, what: str, names):
    """Rows of three finite numbers; InputError naming FILE:LINE and the field."""
    rows = []
    try:
        text = open(path, encoding="utf-8").read().splitlines()
    except OSError as e:
        raise InputError(f"{path}: cannot read the {what} file ({e.strerror})") from None
    for n, line in enumerate(text, 1):
        f = _fields(line.split("#", 1)[0])
        if not f or f[0] == names[0]:
            continue
        if len(f) != 3:
            raise InputError(f"{path}:{n}: a {what} row has 3 fields '{' '.join(names)}', this one {len(f)}")
        try:
            rows.append(tuple(_finite(v, name) for v, name in zip(f, names)))
        except InputError as e:
            raise InputError(f"{path}:{n}: {e}") from None
    return rows


def telemetry_csv(frame) -> str:
    t = frame.telemetry
    g = lambda v: f"{v:.9g}"  # noqa: E731  (the C++ side prints floats with 9 significant digits)
    field = list(t.field) + [0.0] * (3 - len(t.field))
    currents = list(t.currents) + [0.0] * (8 - len(t.currents))
    cols = [str(t.time_ms), "1" if t.armed else "0", str(t.faults), str(t.mpc_status), str(t.iterations),
            str(t.solve_instructions), g(t.v), g(t.omega), str(t.replans), str(t.rejected_frames), str(t.missed_ticks),
            str(t.reference_available), g(t.frequency), g(t.amplitude), g(t.slip_scale)]
    return ",".join(cols + [g(v) for v in field] + [g(v) for v in currents])


def telemetry_json(frame) -> str:
    t = frame.telemetry
    return json.dumps({"version": frame.version, "seq": frame.seq, "telemetry": {
        "time_ms": t.time_ms, "armed": t.armed, "faults": t.faults, "currents": list(t.currents),
        "mpc_status": t.mpc_status, "iterations": t.iterations, "solve_instructions": t.solve_instructions,
        "rejected_frames": t.rejected_frames, "reference_available": t.reference_available, "v": t.v,
        "omega": t.omega, "replans": t.replans, "missed_ticks": t.missed_ticks, "last_seq": t.last_seq,
        "field": list(t.field), "primal_residual": t.primal_residual, "frequency": t.frequency,
        "amplitude": t.amplitude, "slip_scale": t.slip_scale, "replan_state": list(t.replan_state),
        "replan_reference_ms": t.replan_reference_ms, "reference_start_ms": t.reference_start_ms}})


def read_record(path: str):
    out = []
    with open(path, encoding="utf-8") as f:
        for n, line in enumerate(f, 1):
            if not line.strip():
                continue
            try:
                e = json.loads(line)
            except json.JSONDecodeError as err:
                raise InputError(f"{path}:{n}: not a JSON line ({err.msg})") from None
            if not isinstance(e, dict) or not isinstance(e.get("t_ms"), (int, float)):
                raise InputError(f"{path}:{n}: field 't_ms' missing or not a number")
            if e.get("dir") in ("tx", "rx"):
                try:
                    e["wire"] = bytes.fromhex(e["hex"])
                except (KeyError, ValueError, TypeError):
                    raise InputError(f"{path}:{n}: field 'hex' missing or not hexadecimal") from None
            elif e.get("dir") == "in":
                if not isinstance(e.get("line"), str):
                    raise InputError(f"{path}:{n}: field 'line' missing")
            else:
                raise InputError(f"{path}:{n}: field 'dir' is {e.get('dir')!r}, expected tx, rx or in")
            out.append(e)
    return out


class _Recorder:
    def __init__(self, path):
        self._f = open(path, "w", encoding="utf-8") if path else None

    def frame(self, t, direction, wire):
        if self._f:
            self._f.write(json.dumps({"t_ms": t, "dir": direction, "hex": wire.hex()}) + "\n")

    def line(self, t, text):
        if self._f:
            self._f.write(json.dumps({"t_ms": t, "dir": "in", "line": text}) + "\n")

    def close(self):
        if self._f:
            self._f.close()


def udp_face(opts):
    """The UDP input's address and the senders it accepts (an empty tuple: any sender, loopback only), checked
    before anything is opened, as the C++ bridge: beyond loopback an allow-list is required."""
    bind = getattr(opts, "udp_bind", None) or "127.0.0.1"
    allow = tuple(getattr(opts, "udp_allow", None) or ())
    for option, address in [("--udp-bind", bind)] + [("--udp-allow", a) for a in allow]:
        try:
            socket.inet_pton(socket.AF_INET, address)
        except OSError:
            raise InputError(f"{option} {address}: not an IPv4 address") from None
    if not bind.startswith("127.") and not allow:
        raise InputError(f"--udp-bind {bind} listens beyond this machine: anyone who can reach it could steer the "
                         "coils; name the senders with --udp-allow")
    return bind, allow


def _stats_line(stats, rx: Receiver) -> str:
    s = (f"magmpc-link: poses sent {stats['poses_sent']}, frames sent {stats['frames_sent']}, frames received "
         f"{stats['frames_received']} (telemetry {stats['telemetry']}), rejected from the board {rx.rejected_total}")
    if rx.rejected_total:
        s += " (" + ", ".join(f"{k} {rx.rejected[k]}" for k in REJECT_KINDS if rx.rejected[k]) + ")"
    s += f", bad input lines {stats['bad_input_lines']}, board's rejected count {stats['board_rejected']}"
    if stats.get("udp_dropped"):
        s += f", udp datagrams dropped {stats['udp_dropped']}"
    lat = stats["latency_us"]
    if lat:
        s += f", pose latency median {statistics.median(lat):.1f} us max {max(lat):.1f} us"
    return s


def run(opts, out=sys.stdout, err=sys.stderr, input_fd=None) -> int:
    """The bridge; `opts` has the attributes of the CLI's options (see __main__). Returns an exit status."""
    stats = dict(poses_sent=0, frames_sent=0, frames_received=0, telemetry=0, bad_input_lines=0, board_rejected=0,
                 latency_us=[])
    rx = Receiver()

    def emit(f):
        if f.WhichOneof("payload") != "telemetry":
            return
        stats["telemetry"] += 1
        stats["board_rejected"] = f.telemetry.rejected_frames
        out.write((telemetry_json(f) if opts.format == "json" else telemetry_csv(f)) + "\n")
        out.flush()

    if opts.format == "csv":
        out.write(CSV_COLUMNS + "\n")
    try:
        face = udp_face(opts) if opts.udp is not None else None
        replay = read_record(opts.replay) if opts.replay else []
        reference = read_triples(opts.reference, "reference", ("x", "y", "theta")) if opts.reference else []
        obstacles = read_triples(opts.obstacles, "obstacles", ("x", "y", "radius")) if opts.obstacles else []
        if len(obstacles) > MAX_COUNT["Obstacles.obstacles"]:
            raise InputError(f"{opts.obstacles}: more obstacles than a frame carries ({MAX_COUNT['Obstacles.obstacles']})")
    except InputError as e:
        err.write(f"magmpc-link: {e}\n")
        return USAGE

    if not opts.port:
        if not opts.replay:
            err.write("magmpc-link: --port is required (or --replay FILE to print a record)\n")
            return USAGE
        for e in replay:
            if e["dir"] == "rx":
                for f in rx.push(e["wire"]):
                    stats["frames_received"] += 1
                    emit(f)
        err.write(_stats_line(stats, rx) + "\n")
        return OK

    stop = {"flag": False}
    old = {s: signal.signal(s, lambda *_: stop.update(flag=True)) for s in (signal.SIGINT, signal.SIGTERM)}
    status = OK
    udp = None
    rec = _Recorder(opts.record)
    t0 = time.monotonic()
    now_ms = lambda: 1e3 * (time.monotonic() - t0)  # noqa: E731
    clock = BoardClock()  # the board's time from the telemetry's: never ahead of the board
    try:
        board = Board(opts.port, opts.baud)
    except OSError as e:
        err.write(f"magmpc-link: {e}\n")
        return BOARD
    try:
        def send(frame):
            wire = board.send(frame)
            rec.frame(now_ms(), "tx", wire)
            stats["frames_sent"] += 1

        reported = {"foreign": False}
        arm_state = {"wanted": False, "first_pose_seq": 0, "tries": 0, "sent_at": -1e9, "faults_seen": 0}

        def on_telemetry(t):
            # a fault or condition the board reports anew, at once and by its name (enum Fault)
            fresh = t.faults & ~arm_state["faults_seen"]
            if fresh:
                err.write(f"magmpc-link: the board reports {frames.fault_names(fresh)} at board time {t.time_ms} ms\n")
            arm_state["faults_seen"] = t.faults
            if not arm_state["wanted"]:
                return
            if t.armed:
                arm_state["wanted"] = False
                err.write("magmpc-link: the board is armed\n")
                return
            if (arm_state["first_pose_seq"] == 0 or t.last_seq < arm_state["first_pose_seq"]
                    or now_ms() - arm_state["sent_at"] < 300):
                return
            if arm_state["tries"] == 10:
                err.write(f"magmpc-link: the board did not arm after 10 tries (faults {frames.fault_names(t.faults)}): "
                          "are the poses stamped in board time?\n")
                arm_state["wanted"] = False
                return
            arm_state["tries"] += 1
            send(frames.arm(True))
            arm_state["sent_at"] = now_ms()

        def receive(timeout):
            nonlocal status
            data = board.read(timeout)
            if not data:
                return
            t = now_ms()
            rec.frame(t, "rx", data)
            for f in rx.push(data):
                stats["frames_received"] += 1
                k = f.WhichOneof("payload")
                if k == "ready":
                    err.write(f"magmpc-link: board ready: firmware '{f.ready.firmware}', protocol {f.ready.protocol}\n")
                    if f.ready.protocol != PROTOCOL_VERSION:
                        err.write(f"magmpc-link: the board speaks protocol {f.ready.protocol}, this bridge {PROTOCOL_VERSION}\n")
                        status = BOARD
                elif k == "telemetry":
                    clock.observe(t, f.telemetry.time_ms)
                    on_telemetry(f.telemetry)
                emit(f)
            if rx.foreign_version and not reported["foreign"]:
                reported["foreign"] = True
                err.write(f"magmpc-link: the board on {opts.port} speaks protocol version {rx.foreign_version}, "
                          f"this bridge version {PROTOCOL_VERSION}: not driving it\n")
                status = BOARD

        wait_until = time.monotonic() + opts.wait_board_ms / 1e3
        while stats["frames_received"] == 0 and status == OK and not stop["flag"] and time.monotonic() < wait_until:
            receive(0.02)
        if status != OK:
            raise RuntimeError(None)
        if stats["frames_received"] == 0 and not stop["flag"]:
            err.write(f"magmpc-link: no frame from the board on {opts.port} within {opts.wait_board_ms} ms "
                      "(powered? the right device and baud rate?)\n")
            status = BOARD
            raise RuntimeError(None)

        if any(v is not None for v in (opts.pose_timeout_ms, opts.replan_period_ms, opts.telemetry_period_ms)):
            send(frames.params(opts.pose_timeout_ms, opts.replan_period_ms, opts.telemetry_period_ms))
        if opts.obstacles:
            send(frames.obstacles(obstacles))
        for segment in frames.reference_segments(reference):
            send(segment)
            receive(0)
        # arming needs a pose the board finds younger than its timeout: the arm frame goes once telemetry says
        # the board has taken one of our poses, and again while it reports itself disarmed (as the C++ bridge)
        arm_state["wanted"] = bool(opts.arm)

        in_fd = None
        if not replay:
            if opts.udp is not None:
                udp = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
                udp.bind((face[0], opts.udp))
                in_fd = udp.fileno()
            else:
                in_fd = sys.stdin.fileno() if input_fd is None else input_fd
        pending = b""
        line_no = 0
        input_end = None
        next_replay = 0
        replay_t0 = time.monotonic()

        def handle_line(raw: bytes, t_line: float):
            nonlocal line_no
            line_no += 1
            text = raw.decode("utf-8", errors="replace").rstrip("\r")
            rec.line(t_line, text)
            f = _fields(text)
            if not f or text.lstrip().startswith("#") or f[0] == "stamp_ms":
                return
            try:
                stamp, x, y, th = parse_pose_line(text)
            except InputError as e:
                stats["bad_input_lines"] += 1
                err.write(f"magmpc-link: {'udp' if udp else 'stdin'}:{line_no}: {e} (line skipped)\n")
                return
            if opts.stamp == "host":
                stamp = clock.board_now(stamp - 1e3 * t0)
            elif opts.stamp == "now":
                stamp = clock.board_now(t_line)
            send(frames.pose(stamp, x, y, th))
            stats["poses_sent"] += 1
            stats["latency_us"].append(1e3 * (now_ms() - t_line))
            if arm_state["first_pose_seq"] == 0:
                arm_state["first_pose_seq"] = board._seq - 1

        while not stop["flag"] and status == OK:
            t = now_ms()
            if opts.duration and t >= 1e3 * opts.duration:
                break
            if input_end is not None and not opts.duration and t - input_end >= opts.linger_ms:
                break
            if replay:
                while next_replay < len(replay) and replay[next_replay]["t_ms"] <= 1e3 * (time.monotonic() - replay_t0):
                    e = replay[next_replay]
                    next_replay += 1
                    if e["dir"] == "tx":
                        board.write(e["wire"])
                        rec.frame(now_ms(), "tx", e["wire"])
                        stats["frames_sent"] += 1
                if next_replay >= len(replay) and input_end is None:
                    input_end = now_ms()
            fds = [board.fileno()] + ([in_fd] if in_fd is not None and input_end is None else [])
            try:
                ready, _, _ = select.select(fds, [], [], 0.02)
            except InterruptedError:
                continue
            if board.fileno() in ready:
                receive(0)
            if in_fd is not None and in_fd in ready:
                if udp:
                    data, (sender, _) = udp.recvfrom(4096)
                    if face[1] and sender not in face[1]:
                        stats["udp_dropped"] = stats.get("udp_dropped", 0) + 1
                        if stats["udp_dropped"] == 1:
                            err.write(f"magmpc-link: udp: a datagram from {sender} dropped (not a sender of --udp-allow)\n")
                    else:
                        for l in data.split(b"\n"):
                            handle_line(l, now_ms())
                else:
                    data = os.read(in_fd, 4096)
                    if not data:
                        if pending:
                            handle_line(pending, now_ms())
                        pending = b""
                        input_end = now_ms()
                        continue
                    t_in = now_ms()
                    pending += data
                    while b"\n" in pending:
                        l, pending = pending.split(b"\n", 1)
                        handle_line(l, t_in)
                    if len(pending) > 4096:
                        stats["bad_input_lines"] += 1
                        err.write("magmpc-link: stdin: a line longer than 4096 bytes (dropped)\n")
                        pending = b""
        if opts.arm:
            try:
                send(frames.arm(False))
            except DeviceGone:
                pass
    except DeviceGone as e:
        err.write(f"magmpc-link: {e}; the board's pose timeout takes over\n")
        status = DEVICE_GONE
    except RuntimeError:
        pass
    finally:
        for s, h in old.items():
            signal.signal(s, h)
        rec.close()
        board.close()
        if udp:
            udp.close()
    err.write(_stats_line(stats, rx) + "\n")
    return status
