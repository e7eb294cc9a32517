"""python3 -m magmpc_link run|encode|decode — the same commands as the C++ magmpc-link."""

import argparse
import sys

from . import frames
from .bridge import run
from .framing import Receiver, encode


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="python3 -m magmpc_link", description="the vision PC's side of the magmpc board link")
    sub = p.add_subparsers(dest="command", required=True)
    r = sub.add_parser("run", help="bridge: poses to the board, telemetry from it")
    r.add_argument("--port")
    r.add_argument("--baud", type=int, default=115200)
    r.add_argument("--udp", type=int)
    r.add_argument("--udp-bind", default="127.0.0.1", help="the IPv4 address the UDP input listens on")
    r.add_argument("--udp-allow", action="append", help="a sender the UDP input accepts (repeat for more)")
    r.add_argument("--reference")
    r.add_argument("--obstacles")
    r.add_argument("--arm", action="store_true")
    r.add_argument("--stamp", choices=("board", "host", "now"), default="board")
    r.add_argument("--format", choices=("csv", "json"), default="csv")
    r.add_argument("--record")
    r.add_argument("--replay")
    r.add_argument("--duration", type=float, default=0.0)
    r.add_argument("--linger-ms", type=int, default=500)
    r.add_argument("--wait-board-ms", type=int, default=5000)
    r.add_argument("--pose-timeout-ms", type=int)
    r.add_argument("--replan-period-ms", type=int)
    r.add_argument("--telemetry-period-ms", type=int)
    e = sub.add_parser("encode", help="wire bytes of one frame on stdout")
    e.add_argument("message", nargs="+")
    e.add_argument("--seq", type=int, default=0)
    sub.add_parser("decode", help="frames of a byte stream on stdin as JSON lines")
    a = p.parse_args(argv)
    if a.command == "run":
        return run(a)
    if a.command == "decode":
        rx = Receiver()
        from google.protobuf.json_format import MessageToJson
        for f in rx.push(sys.stdin.buffer.read()):
            print(MessageToJson(f, indent=None))
        kinds = "".join(f" {k}={n}" for k, n in rx.rejected.items() if n)
        print(f"rejected frames: {rx.rejected_total}{kinds}", file=sys.stderr)
        return 0 if rx.rejected_total == 0 else 3
    w = a.message
    try:
        if w[0] == "pose" and len(w) == 5:
            f = frames.pose(int(w[1]), float(w[2]), float(w[3]), float(w[4]))
        elif w[0] == "arm" and len(w) == 2:
            f = frames.arm(w[1] == "1")
        elif w[0] == "reference" and len(w) >= 3 and (len(w) - 3) % 3 == 0:
            v = [float(x) for x in w[3:]]
            f = frames.reference(int(w[1]), [v[i:i + 3] for i in range(0, len(v), 3)], w[2] == "1")
        elif w[0] == "obstacles" and (len(w) - 1) % 3 == 0:
            v = [float(x) for x in w[1:]]
            f = frames.obstacles([v[i:i + 3] for i in range(0, len(v), 3)])
        elif w[0] == "moving-obstacles" and len(w) >= 2 and (len(w) - 2) % 6 == 0:
            v = [float(x) for x in w[2:]]
            f = frames.obstacles([v[i:i + 6] for i in range(0, len(v), 6)], stamp_ms=int(w[1]))
        elif w[0] == "params" and len(w) == 4:
            f = frames.params(int(w[1]), int(w[2]), int(w[3]))
        else:
            raise ValueError("unknown message")
    except ValueError as err:
        print(f"magmpc-link: {err}", file=sys.stderr)
        return 2
    sys.stdout.buffer.write(encode(f, a.seq))
    return 0


if __name__ == "__main__":
    sys.exit(main())
