#!/usr/bin/env python3
"""Fits the shade kernel's sRGB curve (shadows/src/shade/tone_map.h): 255 (1.055 x^(1/2.4) -
0.055) above the linear toe x <= 0.0031308 as a degree-5 polynomial in t = sqrt(x), by least
squares reweighted towards the largest errors (a few dozen rounds approach the minimax fit).
Prints the coefficients (constant term first) and the largest error in levels. Needs numpy
(Debian: python3-numpy)."""
import numpy as np

TOE = 0.0031308
x = np.linspace(TOE, 1.0, 200001)
levels = 255.0 * (1.055 * x ** (1.0 / 2.4) - 0.055)
t = np.sqrt(x)
basis = np.vstack([t ** k for k in range(6)]).T
weight = np.ones_like(t)
for _ in range(30):
    coeff, *_ = np.linalg.lstsq(basis * weight[:, None], levels * weight, rcond=None)
    error = basis @ coeff - levels
    weight *= 1.0 + np.abs(error) / np.abs(error).max()
    weight /= weight.mean()
print("coefficients:", ", ".join(repr(float(c)) for c in coeff))
print("largest error (levels):", float(np.abs(error).max()))
