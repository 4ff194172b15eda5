"""Spot checks of course_lib.symbolic.bernstein: each identity at random exact values computed
independently."""

from __future__ import annotations

import math
from fractions import Fraction as F

from symbolic_support import (
    RNG,
    B,
    bernstein_coeffs,
    bezier,
    poly_diff,
    poly_eval,
    rand_frac,
    rand_unit,
    random_n_i,
)


def test_spot_bernstein_recurrence():
    for _ in range(20):
        n, i = random_n_i()
        x = rand_frac()
        assert B(i, n, x) == (1 - x) * B(i, n - 1, x) + x * B(i - 1, n - 1, x)


def test_spot_partition_of_unity():
    for _ in range(20):
        n, x = RNG.randint(1, 20), rand_frac()
        assert sum(B(i, n, x) for i in range(n + 1)) == 1


def test_spot_nonnegativity():
    for _ in range(50):
        n, i = random_n_i(2, 15) if RNG.random() < 0.9 else (1, 0)
        assert B(i, n, rand_unit()) >= 0
    assert B(1, 2, F(2)) < 0  # outside [0, 1] the sign is not guaranteed


def test_spot_symmetry():
    for _ in range(20):
        n, i = random_n_i()
        x = rand_frac()
        assert B(i, n, 1 - x) == B(n - i, n, x)


def test_spot_derivative_forms():
    for _ in range(10):
        n, i = random_n_i()
        x = rand_unit()
        c = bernstein_coeffs(i, n)
        d1, d2 = poly_eval(poly_diff(c), x), poly_eval(poly_diff(c, 2), x)
        assert d1 == (i - n * x) / (x * (1 - x)) * B(i, n, x)
        assert d2 == (i * (i - 1) - 2 * i * (n - 1) * x + n * (n - 1) * x**2) / (
            x**2 * (1 - x) ** 2
        ) * B(i, n, x)
        assert d1 == n * (B(i - 1, n - 1, x) - B(i, n - 1, x))


def test_spot_maximum():
    for _ in range(10):
        n, k = random_n_i()
        top = B(k, n, F(k, n))
        assert poly_eval(poly_diff(bernstein_coeffs(k, n)), F(k, n)) == 0
        assert all(B(k, n, F(j, 97)) <= top for j in range(98))


def test_spot_integral():
    for _ in range(10):
        n, i = random_n_i()
        c = bernstein_coeffs(i, n)
        assert sum(v / (j + 1) for j, v in enumerate(c)) == F(1, n + 1)


def test_spot_casteljau_matrix_power():
    for _ in range(3):
        n = RNG.randint(1, 6)
        x = rand_frac()
        C = [
            [(1 - x) if r == c else (x if r == c + 1 else F(0)) for c in range(n + 1)]
            for r in range(n + 1)
        ]
        M = [[F(int(r == c)) for c in range(n + 1)] for r in range(n + 1)]
        for _ in range(n):
            M = [
                [sum(M[r][k] * C[k][c] for k in range(n + 1)) for c in range(n + 1)]
                for r in range(n + 1)
            ]
        for r in range(n + 1):
            for c in range(n + 1):
                assert M[r][c] == B(r - c, n, x)
        pts = [rand_frac() for _ in range(n + 1)]
        assert sum(pts[k] * M[k][0] for k in range(n + 1)) == bezier(pts, x)


def test_spot_power_basis_matrix():
    for n in range(1, 9):
        x = rand_frac()
        for i in range(n + 1):
            row = [
                (-1) ** (j - i) * math.comb(n, j) * math.comb(j, i) if j >= i else 0
                for j in range(n + 1)
            ]
            assert sum(row[j] * x**j for j in range(n + 1)) == B(i, n, x)
    assert [1, -3, 3, 1] != [
        (-1) ** j * math.comb(3, j) for j in range(4)
    ]  # the printed first row
