"""Tests of course_lib.differencing: the difference table of Notes §2.14, its continuation, forward
evaluation in power and Bernstein form against direct evaluation, and input validation."""

from __future__ import annotations

from fractions import Fraction as F

import numpy as np
import pytest
import sympy
from hypothesis import given, settings
from hypothesis import strategies as st
from property_support import examples

from course_lib import bezier as bz
from course_lib import differencing as fd

SETTINGS = settings(max_examples=examples(30), deadline=None)
R = sympy.Rational

NOTES_VALUES = [1, 3, 2, 5, 4]  # f(t_i), ..., f(t_{i+4}) of the Notes example


def rows(table):
    return [np.asarray(r, dtype=object).tolist() for r in table]


def horner(coeffs, t):
    """Direct evaluation of sum a_j t^j, written independently of the module."""
    acc = 0
    for a in reversed(coeffs):
        acc = acc * t + a
    return acc


# -------------------------------------------------------------------------------------------------
# (a) the Notes example
# -------------------------------------------------------------------------------------------------


def test_difference_table_of_the_notes():
    assert rows(fd.difference_table(NOTES_VALUES)) == [
        [1, 3, 2, 5, 4],
        [2, -1, 3, -1],
        [-3, 4, -4],
        [7, -8],
        [-15],
        [0, 0, 0, 0, 0],
    ]


def test_next_values_of_the_notes():
    assert fd.extend(NOTES_VALUES, 3).tolist() == [-24, -117, -328]


def test_next_values_agree_with_direct_interpolation():
    # the degree-4 polynomial through (0, 1), (1, 3), (2, 2), (3, 5), (4, 4), evaluated at 5, 6, 7
    x = sympy.Symbol("x")
    f = sympy.interpolate(list(zip(range(5), NOTES_VALUES)), x)
    assert sympy.degree(f, x) == 4
    assert [f.subs(x, k) for k in (5, 6, 7)] == fd.extend(NOTES_VALUES, 3).tolist()


def test_extended_table_of_the_notes():
    got = rows(fd.extended_table(NOTES_VALUES, 3))
    assert got[0] == [1, 3, 2, 5, 4, -24, -117, -328]
    assert got[1] == [2, -1, 3, -1, -28, -93, -211]
    assert got[2] == [-3, 4, -4, -27, -65, -118]
    assert got[3] == [7, -8, -23, -38, -53]
    # the Notes print five -15 in this row; three new values need only four entries
    assert got[4] == [-15, -15, -15, -15]
    assert got[5] == [0] * 8


def test_every_entry_obeys_r_right_equals_r_plus_r_down():
    table = rows(fd.extended_table(NOTES_VALUES, 6))
    for j in range(len(table) - 2):
        for c in range(len(table[j]) - 1):
            assert table[j][c + 1] == table[j][c] + table[j + 1][c]


def test_initial_differences_of_the_cubic_scheme():
    # Notes: Delta_1 = a1 d + a2 d^2 + a3 d^3, Delta_2 = 2 a2 d^2 + 6 a3 d^3, Delta_3 = 6 a3 d^3 at
    # t = 0
    a0, a1, a2, a3, d = sympy.symbols("a0 a1 a2 a3 delta")
    values = [horner([a0, a1, a2, a3], k * d) for k in range(4)]
    table = fd.difference_table(values)
    assert sympy.expand(table[1][0] - (a1 * d + a2 * d**2 + a3 * d**3)) == 0
    assert sympy.expand(table[2][0] - (2 * a2 * d**2 + 6 * a3 * d**3)) == 0
    assert sympy.expand(table[3][0] - 6 * a3 * d**3) == 0
    assert all(v == 0 for v in table[4])


def test_forward_evaluate_power_basis():
    coeffs = [2, -1, 0, 3]  # 2 - t + 3 t^3
    got = fd.forward_evaluate(coeffs, F(-1, 2), F(1, 4), 12)
    assert got.tolist() == [horner(coeffs, R(-1, 2) + k * R(1, 4)) for k in range(13)]
    assert fd.forward_evaluate(coeffs, 0, 1, 1).tolist() == [2, 4]
    assert fd.forward_evaluate([5], 0, 1, 3).tolist() == [5, 5, 5, 5]


def test_forward_evaluate_bezier_is_basis_independent():
    P = [[1, -2], [2, 1], [3, 1], [4, -1]]
    got = fd.forward_evaluate_bezier(P, 0, F(1, 8), 8)
    assert [list(row) for row in got] == [list(bz.de_casteljau(P, R(k, 8))) for k in range(9)]
    assert list(got[4]) == [R(5, 2), R(3, 8)]  # Bensid exemple 2.2 again
    scalar = fd.forward_evaluate_bezier([0, 0, 1], 1, 1, 3)  # t^2 at 1, 2, 3, 4
    assert scalar.tolist() == [1, 4, 9, 16]


def test_float_forward_evaluation_is_close_to_direct():
    coeffs = [0.5, -1.25, 0.75, 2.0]
    got = fd.forward_evaluate(coeffs, 0.0, 0.01, 100)
    ts = 0.01 * np.arange(101)
    assert got.dtype == float
    assert np.allclose(got, np.polyval(coeffs[::-1], ts), atol=1e-10)
    P = np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 2.0], [4.0, 0.0]])
    got = fd.forward_evaluate_bezier(P, 0.0, 1 / 64, 64)
    assert np.allclose(got, bz.evaluate(P, np.arange(65) / 64), atol=1e-10)


# -------------------------------------------------------------------------------------------------
# (b) invariants
# -------------------------------------------------------------------------------------------------

ints = st.integers(-20, 20)
fracs = st.fractions(min_value=-3, max_value=3, max_denominator=9)


@SETTINGS
@given(st.lists(ints, min_size=1, max_size=7), fracs, fracs, st.integers(0, 15))
def test_forward_evaluation_equals_direct_evaluation(coeffs, t0, delta, k):
    got = fd.forward_evaluate(coeffs, t0, delta, k)
    assert len(got) == k + 1
    assert got.tolist() == [horner(coeffs, R(t0) + i * R(delta)) for i in range(k + 1)]


@SETTINGS
@given(
    st.lists(st.lists(ints, min_size=2, max_size=2), min_size=1, max_size=6),
    fracs,
    fracs,
    st.integers(0, 12),
)
def test_forward_bezier_equals_de_casteljau(P, t0, delta, k):
    got = fd.forward_evaluate_bezier(P, t0, delta, k)
    assert [list(row) for row in got] == [
        list(bz.de_casteljau(P, R(t0) + i * R(delta))) for i in range(k + 1)
    ]


@SETTINGS
@given(st.lists(ints, min_size=1, max_size=7), st.integers(0, 8))
def test_extension_continues_the_interpolating_polynomial(values, k):
    x = sympy.Symbol("x")
    f = (
        sympy.interpolate(list(zip(range(len(values)), values)), x)
        if len(values) > 1
        else sympy.Integer(values[0])
    )
    assert fd.extend(values, k).tolist() == [
        sympy.sympify(f).subs(x, len(values) + i) for i in range(k)
    ]
    table = fd.extended_table(values, k)
    assert (
        np.asarray(table[0], dtype=object).tolist() == list(values) + fd.extend(values, k).tolist()
    )


# -------------------------------------------------------------------------------------------------
# (c) bad input
# -------------------------------------------------------------------------------------------------


def test_empty_values():
    with pytest.raises(
        ValueError, match=r"values must contain at least 1 point\(s\); got an empty sequence"
    ):
        fd.difference_table([])


def test_non_numeric_values():
    with pytest.raises(
        TypeError, match=r"values must contain numbers; got 'x' \(str\) at index 1"
    ):
        fd.extend([1, "x", 3], 2)
    with pytest.raises(ValueError, match=r"values must be finite numbers; got nan"):
        fd.extended_table([1.0, float("nan")], 1)


def test_negative_or_non_integer_count():
    with pytest.raises(ValueError, match=r"k must be an integer >= 0; got -1"):
        fd.extend(NOTES_VALUES, -1)
    with pytest.raises(TypeError, match=r"k must be an integer; got the float 2.0 \(write 2\)"):
        fd.forward_evaluate([1, 2], 0, 1, 2.0)


def test_bad_start_or_step():
    with pytest.raises(TypeError, match=r"t0 must be a real number; got 'zero' \(str\)"):
        fd.forward_evaluate([1, 2], "zero", 1, 3)
    with pytest.raises(ValueError, match=r"delta must be finite numbers; got inf"):
        fd.forward_evaluate_bezier([[0, 0], [1, 1]], 0, float("inf"), 3)
