"""Spot checks of course_lib.symbolic.bspline (B-splines and NURBS): each identity at random exact
values computed independently."""

from __future__ import annotations

from fractions import Fraction as F

import sympy
from symbolic_support import bspline_point, cox_de_boor, in_span, rand_frac, rand_unit

from course_lib import bspline
from course_lib import symbolic as S


def test_spot_bspline_basis_example():
    U = [1, 2, 4, 5, 7, 9, 11]
    printed = S.bspline.example_4_1_as_printed()
    for (i, d), pieces in printed.items():
        for (a, b), expr in pieces:
            x = in_span(a, b)
            assert cox_de_boor(i, d, U, x) == F(
                str(expr.subs(S.t, sympy.Rational(x.numerator, x.denominator)))
            )


def test_spot_bspline_derivative_recurrence():
    U = [1, 2, 4, 5, 7, 9, 11]
    for d in (1, 2, 3):
        for i in range(len(U) - d - 1):
            for _ in range(3):
                x = in_span(U[i], U[i + d + 1])
                if x in U:
                    continue
                rhs = F(d, U[i + d] - U[i]) * cox_de_boor(i, d - 1, U, x) - F(
                    d, U[i + d + 1] - U[i + 1]
                ) * cox_de_boor(i + 1, d - 1, U, x)
                assert (
                    bspline.basis_derivative(i, d, U, sympy.Rational(x.numerator, x.denominator))
                    == rhs
                )


def test_spot_bspline_partition_of_unity():
    U = [1, 2, 4, 5, 7, 9, 11]
    for d in range(3):
        m = len(U) - 1
        x = in_span(U[d], U[m - d])
        assert sum(cox_de_boor(k, d, U, x) for k in range(m - d)) == 1
    assert sum(cox_de_boor(k, 2, U, F(3, 2)) for k in range(4)) == F(1, 12) != 1


def test_spot_boehm_knot_insertion():
    U, d = [0, 0, 0, 1, 3, 3, 3], 2
    for th in (F(2), F(1), F(1, 2), F(5, 2)):
        s = max(k for k in range(len(U) - 1) if U[k] <= th < U[k + 1])
        pts = [rand_frac() for _ in range(4)]
        alpha = {i: (th - U[i]) / F(U[i + d] - U[i]) for i in range(s - d + 1, s + 1)}
        new = (
            pts[: s - d + 1]
            + [(1 - alpha[i]) * pts[i - 1] + alpha[i] * pts[i] for i in range(s - d + 1, s + 1)]
            + pts[s:]
        )
        newU = U[: s + 1] + [th] + U[s + 1 :]
        for _ in range(5):
            x = in_span(0, 3)
            assert bspline_point(new, newU, d, x) == bspline_point(pts, U, d, x)


def test_spot_de_boor_cox_de_boor():
    U, d = [1, 2, 4, 5, 7, 9, 11], 2
    for _ in range(10):
        pts = [rand_frac() for _ in range(4)]
        x = in_span(4, 7)
        r = 2 if x < 5 else 3
        level = {i: pts[i] for i in range(r - d, r + 1)}
        for j in range(1, d + 1):
            level = {
                i: (1 - (x - U[i]) / F(U[i + d - j + 1] - U[i])) * level[i - 1]
                + (x - U[i]) / F(U[i + d - j + 1] - U[i]) * level[i]
                for i in range(r - d + j, r + 1)
            }
        assert level[r] == bspline_point(pts, U, d, x)
    ex = [F(-4), F(-2), F(1), F(3)], [F(-1), F(1), F(3), F(1)]
    assert (bspline_point(ex[0], U, d, F(17, 4)), bspline_point(ex[1], U, d, F(17, 4))) == (
        F(-37, 16),
        F(2, 3),
    )


def test_spot_nurbs_circle():
    U = [0, 0, 0, F(1, 4), F(1, 2), F(1, 2), F(3, 4), 1, 1, 1]
    P = [(1, 0), (1, 1), (-1, 1), (-1, 0), (-1, -1), (1, -1), (1, 0)]
    w = [1, F(1, 2), F(1, 2), 1, F(1, 2), F(1, 2), 1]
    for _ in range(30):
        x = rand_unit()
        W = sum(w[k] * cox_de_boor(k, 2, U, x) for k in range(7))
        px = sum(w[k] * P[k][0] * cox_de_boor(k, 2, U, x) for k in range(7)) / W
        py = sum(w[k] * P[k][1] * cox_de_boor(k, 2, U, x) for k in range(7)) / W
        assert px**2 + py**2 == 1
