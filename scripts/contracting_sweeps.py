#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""The contracting operator of eq. (10) on random zig-zags, without obstacles (docs/algorithms.md,
"Contracting operator"): how much of a zig-zag is left after 1, 2, 3 and 10 sequential sweeps at
the paper's k = 0.9553, read as printed (pair_sum) and as the fraction of the way to the
neighbours' midpoint (midpoint_fraction). 30 route points between fixed ends, offsets uniform in
[-1, 1] across the line, 2,000 zig-zags; printed: mean RMS offset after the sweeps over the RMS
offset before."""
import math
import random

K = 0.9553


def sweep(y, k):
    n = len(y)
    for i in range(n):
        a = y[i - 1] if i > 0 else 0.0
        b = y[i + 1] if i + 1 < n else 0.0
        y[i] += k * (a + b - 2.0 * y[i])


def rms(y):
    return math.sqrt(sum(v * v for v in y) / len(y))


random.seed(1)
for name, k in (("pair_sum", K), ("midpoint_fraction", K / 2.0)):
    after = {1: [], 2: [], 3: [], 10: []}
    for _ in range(2000):
        y = [random.uniform(-1.0, 1.0) for _ in range(30)]
        before = rms(y)
        for s in range(1, 11):
            sweep(y, k)
            if s in after:
                after[s].append(rms(y) / before)
    print(name, " ".join(f"{s}: {sum(v) / len(v):.3f}" for s, v in after.items()))
