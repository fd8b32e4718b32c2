#!/usr/bin/env python3
"""Fits the shade kernel's sRGB curve (shadows/src/shade/tone_map.h): 255 (1.055 x^(1/2.4) -
0.055) above the linear toe x <= 0.0031308 as a cubic in u = x^(1/4), by interpolation at the
Chebyshev nodes of u's range (near the minimax fit). In u the curve is 1.055 u^(5/3) - 0.055
over a range of 4:1 (18:1 in sqrt(x)), so a cubic does better than the degree-5 polynomial in
sqrt(x) it replaced (0.074 against 0.09 levels). Prints the coefficients (constant term first),
the largest error in levels evaluated in float as the kernel does, and whether it is monotone.
Plain Python: no packages needed."""
import math
import struct

TOE = 0.0031308
DEGREE = 3


def level(x):
    return 255.0 * (1.055 * x ** (1.0 / 2.4) - 0.055)


def f32(v):
    return struct.unpack("f", struct.pack("f", v))[0]


def solve(rows):
    """Gauss-Jordan elimination with partial pivoting of an augmented matrix."""
    n = len(rows)
    for i in range(n):
        p = max(range(i, n), key=lambda r: abs(rows[r][i]))
        rows[i], rows[p] = rows[p], rows[i]
        for r in range(n):
            if r != i:
                f = rows[r][i] / rows[i][i]
                rows[r] = [a - f * b for a, b in zip(rows[r], rows[i])]
    return [rows[i][n] / rows[i][i] for i in range(n)]


lo, hi = TOE ** 0.25, 1.0
nodes = [(lo + hi) / 2 + (hi - lo) / 2 * math.cos(math.pi * (k + 0.5) / (DEGREE + 1))
         for k in range(DEGREE + 1)]
coeff = solve([[u ** j for j in range(DEGREE + 1)] + [level(u ** 4)] for u in nodes])

c = [f32(v) for v in coeff]
largest, previous, monotone = 0.0, -math.inf, True
samples = 200000
for i in range(samples + 1):
    x = f32(TOE + (1.0 - TOE) * i / samples)
    u = f32(math.sqrt(f32(math.sqrt(x))))
    h = c[DEGREE]
    for k in range(DEGREE - 1, -1, -1):  # Horner, each step rounded to float as in the kernel
        h = f32(f32(h * u) + c[k])
    largest = max(largest, abs(h - level(x)))
    monotone = monotone and h >= previous
    previous = h
print("coefficients:", ", ".join(repr(v) for v in coeff))
print("largest error (levels):", largest)
print("monotone:", monotone)
