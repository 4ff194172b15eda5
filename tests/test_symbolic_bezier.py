"""Spot checks of course_lib.symbolic.bezier: each identity at random exact values computed
independently."""

from __future__ import annotations

import math
from fractions import Fraction as F

from symbolic_support import (
    RNG,
    B,
    bezier,
    bezier_coeffs,
    casteljau_levels,
    curvature_at_zero,
    poly_diff,
    poly_eval,
    rand_frac,
)


def test_spot_de_casteljau_lemma():
    for _ in range(10):
        n = RNG.randint(1, 8)
        pts, x = [rand_frac() for _ in range(n + 1)], rand_frac()
        levels = casteljau_levels(pts, x)
        for r, level in enumerate(levels):
            for i, v in enumerate(level):
                assert v == sum(pts[j] * B(j - i, r, x) for j in range(i, i + r + 1))
        assert levels[-1][0] == bezier(pts, x)


def test_spot_subdivision():
    for _ in range(10):
        n = RNG.randint(1, 8)
        pts, a, s = [rand_frac() for _ in range(n + 1)], rand_frac(), rand_frac()
        levels = casteljau_levels(pts, a)
        left = [levels[r][0] for r in range(n + 1)]
        right = [levels[n - j][j] for j in range(n + 1)]
        assert bezier(left, s) == bezier(pts, a * s)
        assert bezier(right, s) == bezier(pts, a + (1 - a) * s)


def test_spot_degree_elevation():
    for _ in range(10):
        n = RNG.randint(1, 8)
        pts, x = [rand_frac() for _ in range(n + 1)], rand_frac()
        up = (
            [pts[0]]
            + [F(i, n + 1) * pts[i - 1] + (1 - F(i, n + 1)) * pts[i] for i in range(1, n + 1)]
            + [pts[n]]
        )
        assert bezier(up, x) == bezier(pts, x)


def test_spot_bezier_derivatives():
    for _ in range(10):
        n = RNG.randint(1, 8)
        r = RNG.randint(0, n)
        pts, x = [rand_frac() for _ in range(n + 1)], rand_frac()
        delta = [
            sum(math.comb(r, j) * (-1) ** (r - j) * pts[i + j] for j in range(r + 1))
            for i in range(n - r + 1)
        ]
        direct = poly_eval(poly_diff(bezier_coeffs(pts), r), x)
        assert direct == math.perm(n, r) * bezier(delta, x)
        level = casteljau_levels(pts, x)[n - r]
        assert direct == math.perm(n, r) * sum(
            math.comb(r, j) * (-1) ** (r - j) * level[j] for j in range(r + 1)
        )
    pts = [rand_frac() for _ in range(5)]
    d1 = poly_diff(bezier_coeffs(pts))
    assert poly_eval(d1, 0) == 4 * (pts[1] - pts[0]) and poly_eval(d1, 1) == 4 * (pts[4] - pts[3])


def test_spot_integral_coefficients():
    for _ in range(10):
        n = RNG.randint(1, 8)
        p, x = [rand_frac() for _ in range(n + 1)], rand_frac()
        q = [F(0)] + [sum(p[:i]) / (n + 1) for i in range(1, n + 2)]
        c = bezier_coeffs(p)
        integral = sum(v * x ** (j + 1) / (j + 1) for j, v in enumerate(c))
        assert bezier(q, x) == integral
        assert q[-1] == sum(v / (j + 1) for j, v in enumerate(c)) == sum(p) / (n + 1)


def test_spot_explicit_curve():
    for _ in range(20):
        n, x = RNG.randint(1, 20), rand_frac()
        assert sum(F(i, n) * B(i, n, x) for i in range(n + 1)) == x


def test_spot_bezier_endpoint_curvature():
    for _ in range(10):
        n = RNG.randint(2, 9)
        a, h, p = (
            F(RNG.randint(1, 9), RNG.randint(1, 5)),
            F(RNG.randint(1, 9), RNG.randint(1, 5)),
            rand_frac(),
        )
        X = [F(0), a, p] + [rand_frac() for _ in range(n - 2)]
        Y = [F(0), F(0), h] + [rand_frac() for _ in range(n - 2)]
        k2 = curvature_at_zero(bezier_coeffs(X), bezier_coeffs(Y))
        assert k2 == (F(n - 1, n) * h / a**2) ** 2


def test_spot_joint_continuity():
    for _ in range(10):
        n = RNG.randint(2, 7)
        hL, hR = F(RNG.randint(1, 9), RNG.randint(1, 4)), F(RNG.randint(1, 9), RNG.randint(1, 4))
        p = [rand_frac() for _ in range(n + 1)]
        q0 = p[n]
        q1 = q0 + hR / hL * (p[n] - p[n - 1])
        q2 = 2 * q1 - q0 + (hR / hL) ** 2 * (p[n] - 2 * p[n - 1] + p[n - 2])
        q = [q0, q1, q2] + [rand_frac() for _ in range(n - 2)]
        cp, cq = bezier_coeffs(p), bezier_coeffs(q)
        for r in (1, 2):
            left = poly_eval(poly_diff(cp, r), 1) / hL**r
            right = poly_eval(poly_diff(cq, r), 0) / hR**r
            assert left == right


def test_spot_cubic_circle_error():
    lam = 4 * (math.sqrt(2) - 1) / 3
    pts = [(1, 0), (1, lam), (lam, 1), (0, 1)]

    def f(x):
        b = [(1 - x) ** 3, 3 * x * (1 - x) ** 2, 3 * x * x * (1 - x), x**3]
        px = sum(pts[k][0] * b[k] for k in range(4))
        py = sum(pts[k][1] * b[k] for k in range(4))
        return px**2 + py**2 - 1

    grid = max(abs(f(k / 20)) for k in range(21))
    assert round(grid, 8) == 0.00054259  # Benítez Problema 5
    exact = 17 / 54 - 2 * math.sqrt(2) / 9
    fine = max(abs(f(k / 4000)) for k in range(4001))
    assert grid < fine <= exact + 1e-15 and exact - fine < 1e-9
    assert abs(f(0.5 - math.sqrt(3) / 6) - exact) < 1e-12
