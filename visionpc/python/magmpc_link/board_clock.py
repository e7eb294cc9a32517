"""The board's clock as the vision PC sees it, as magmpc::link::BoardClock (visionpc/cpp/board_clock.h): from the
telemetry's board time and the host time each frame arrived, the board's time now, never ahead of the board.

A frame sent at board time b arrives at host time h after a delay d >= 0, so b is a lower bound of the board's
time at h. The rate is the least-squares slope of b over h in a window of frames; the board's time at host time
t is the largest recent lower bound carried to t at that rate, less three spreads of the rate over the carry
(the frame of least delay wins: a minimum-delay filter)."""

import math


class BoardClock:
    def __init__(self, window=64, recent=8):
        self.window, self.recent = window, recent
        self.samples = []
        # until a second of frames gives a fit, the rate is taken anywhere in 1 +- 0.5
        self.rate, self.rate_spread = 1.0, 0.5 / 3.0

    def observe(self, host_ms, board_ms):
        self.samples.append((host_ms, board_ms))
        del self.samples[:-self.window]
        self._fit()

    def _fit(self):
        n = len(self.samples)
        if n < 2 or self.samples[-1][0] - self.samples[0][0] < 1000.0:
            return
        mh = sum(h for h, _ in self.samples) / n
        mb = sum(b for _, b in self.samples) / n
        shh = sum((h - mh) ** 2 for h, _ in self.samples)
        if shh <= 0:
            return
        self.rate = sum((h - mh) * (b - mb) for h, b in self.samples) / shh
        sse = sum((b - (mb + self.rate * (h - mh))) ** 2 for h, b in self.samples)
        self.rate_spread = math.sqrt(sse / (n - 2) / shh) if n > 2 else 0.0

    def board_now(self, host_ms) -> int:
        if not self.samples:
            return 0
        best = max(b + self.rate * (host_ms - h) - 3.0 * self.rate_spread * abs(host_ms - h)
                   for h, b in self.samples[-self.recent:])
        return max(0, int(math.floor(best)))
