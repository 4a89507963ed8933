#!/usr/bin/env python3
"""The coefficients of on_angle (glsl/brdf/oren_nayar.glsl): atan(t) for the half-angle tangent
t in [0, tan(pi/8)] as t * P(t^2), P of degree 4 (the GLSL doubles it), fitted near minimax by
iteratively reweighted least squares over Chebyshev nodes. Prints P's coefficients from t^0 up
and the largest error of 2 t P(t^2) in exact arithmetic (the GLSL's own, in float, is the test
"the GLSL's on_angle is atan2 ..."). Usage: /usr/bin/python3 scripts/angle_fit.py (numpy:
Debian's python3-numpy)."""

import numpy as np

DEGREE = 4
END = np.tan(np.pi / 8)


def fit():
    """P's coefficients, t^0 up."""
    nodes = END * (np.cos(np.pi * (np.arange(6000) + 0.5) / 6000) + 1) / 2
    basis = np.stack([nodes * (nodes * nodes) ** j for j in range(DEGREE + 1)], 1)
    target = np.arctan(nodes)
    weight = np.ones_like(nodes)
    for _ in range(200):  # weight up where the error is largest: towards the equal-ripple fit
        coef = np.linalg.lstsq(basis * weight[:, None], target * weight, rcond=None)[0]
        error = np.abs(basis @ coef - target)
        weight = weight * (error / error.max() + 1e-4) ** 0.3
        weight /= weight.max()
    return coef


def main():
    coef = fit()
    t = np.linspace(0, END, 400001)
    approx = sum(c * t * (t * t) ** j for j, c in enumerate(coef))
    print("P:", ", ".join("%.9g" % c for c in coef))
    print("max |2 t P(t^2) - 2 atan t| = %.2g rad" % (2 * np.abs(approx - np.arctan(t)).max()))


if __name__ == "__main__":
    main()
