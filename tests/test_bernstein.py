"""Tests of course_lib.bernstein: hand-computed values (Bensid chapitre 1 and §2.3, Benítez §3–§4),
invariants checked on random exact and float input, and one test per input-validation rule."""

from __future__ import annotations

import math
from fractions import Fraction as F

import numpy as np
import pytest
import sympy
from hypothesis import given, settings
from hypothesis import strategies as st
from property_support import examples

from course_lib import bernstein as bn
from course_lib import bezier as bz

SETTINGS = settings(max_examples=examples(40), deadline=None)
FEW = settings(max_examples=examples(15), deadline=None)
T = sympy.Symbol("t")

EX22 = [[1, -2], [2, 1], [3, 1], [4, -1]]  # Bensid exemple 2.2
OCTAVE = [[1, 0], [0, 2], [3, 3], [2, 0]]  # Benítez §3.2, P = [1 0 3 2; 0 2 3 0]


def ref_basis(i, n, t):
    """Bernstein polynomial written out independently (sympy)."""
    if i < 0 or i > n:
        return sympy.Integer(0)
    return (
        sympy.Integer(math.comb(n, i)) * sympy.sympify(t) ** i * (1 - sympy.sympify(t)) ** (n - i)
    )


def ref_point(points, t):
    P = [[sympy.sympify(x) for x in row] for row in points]
    n = len(P) - 1
    return [sum(ref_basis(i, n, t) * P[i][k] for i in range(n + 1)) for k in range(len(P[0]))]


exact_t = st.fractions(min_value=-2, max_value=3, max_denominator=50)
unit_t = st.fractions(min_value=0, max_value=1, max_denominator=50)
float_unit = st.floats(min_value=0.0, max_value=1.0, allow_nan=False)
degrees = st.integers(min_value=0, max_value=8)


def exact_points(min_size=1, max_size=7, dim=2):
    coord = st.fractions(min_value=-20, max_value=20, max_denominator=12)
    return st.lists(
        st.lists(coord, min_size=dim, max_size=dim), min_size=min_size, max_size=max_size
    )


def float_points(min_size=1, max_size=7, dim=2):
    coord = st.floats(min_value=-100, max_value=100, allow_nan=False)
    return st.lists(
        st.lists(coord, min_size=dim, max_size=dim), min_size=min_size, max_size=max_size
    )


# -------------------------------------------------------------------------------------------------
# (a) hand-computed values
# -------------------------------------------------------------------------------------------------


def test_cubic_bernstein_values_at_one_half():
    # (1/2)^3 times 1, 3, 3, 1
    assert [bn.bernstein(i, 3, F(1, 2)) for i in range(4)] == [
        sympy.Rational(k, 8) for k in (1, 3, 3, 1)
    ]
    assert bn.bernstein_basis(3, F(1, 2)).tolist() == [sympy.Rational(k, 8) for k in (1, 3, 3, 1)]


def test_cubic_bernstein_polynomials_of_exemple_1_1():
    expected = [(1 - T) ** 3, 3 * T * (1 - T) ** 2, 3 * T**2 * (1 - T), T**3]
    for i in range(4):
        assert sympy.expand(bn.bernstein(i, 3, T) - expected[i]) == 0


def test_index_outside_range_gives_zero():
    assert bn.bernstein(-1, 3, F(1, 3)) == 0
    assert bn.bernstein(4, 3, 0.25) == 0.0
    assert np.all(bn.bernstein(5, 3, [0.1, 0.7]) == 0)


def test_zero_to_the_zero_is_one_at_the_ends():
    assert bn.bernstein(0, 4, 0) == 1 and bn.bernstein(4, 4, 1) == 1
    assert bn.bernstein(0, 4, 0.0) == 1.0 and bn.bernstein(4, 4, 1.0) == 1.0


def test_exact_in_exact_out_and_float_in_float_out():
    assert isinstance(bn.bernstein(1, 2, F(1, 3)), sympy.Rational)
    assert bn.bernstein(1, 2, F(1, 3)) == sympy.Rational(4, 9)
    assert isinstance(bn.bernstein(1, 2, 1 / 3), float)
    assert bn.bernstein_basis(2, F(1, 3)).dtype == object
    assert bn.bernstein_basis(2, np.array([0.1, 0.2])).dtype == float


def test_vectorized_basis_shape_and_values():
    ts = np.array([0.0, 0.25, 0.5, 1.0, 1.5, -0.5])
    B = bn.bernstein_basis(4, ts)
    assert B.shape == (6, 5)
    ref = np.array(
        [[float(ref_basis(i, 4, sympy.Rational(repr(float(t))))) for i in range(5)] for t in ts]
    )
    assert np.allclose(B, ref, rtol=1e-14, atol=1e-14)


def test_derivative_formulas_1_2_and_1_3_of_theoreme_1_1():
    # (1.2): B' = (i - n t) / (t (1 - t)) B ; (1.3): B'' = (i(i-1) - 2 i (n-1) t + n(n-1) t^2) /
    # (t^2 (1-t)^2) B
    n = 5
    for i in range(n + 1):
        for t in (sympy.Rational(1, 3), sympy.Rational(3, 4)):
            b = ref_basis(i, n, t)
            assert bn.bernstein_derivative(i, n, t) == (i - n * t) / (t * (1 - t)) * b
            second = (
                (i * (i - 1) - 2 * i * (n - 1) * t + n * (n - 1) * t**2)
                / (t**2 * (1 - t) ** 2)
                * b
            )
            assert bn.bernstein_derivative(i, n, t, order=2) == second


def test_derivative_matches_symbolic_differentiation():
    for n in range(0, 6):
        for i in range(-1, n + 2):
            for k in range(0, n + 2):
                got = bn.bernstein_derivative(i, n, T, order=k)
                assert sympy.expand(got - sympy.diff(ref_basis(i, n, T), T, k)) == 0, (i, n, k)


def test_derivative_order_above_degree_is_zero():
    assert bn.bernstein_derivative(1, 2, F(1, 5), order=3) == 0
    assert np.all(bn.bernstein_derivative(1, 2, [0.2, 0.4], order=3) == 0)


def test_vectorized_derivative_matches_exact():
    ts = [0.0, 0.125, 0.5, 0.875, 1.0]
    got = bn.bernstein_derivative(2, 4, ts, order=2)
    ref = [
        float(bn.bernstein_derivative(2, 4, sympy.Rational(repr(float(t))), order=2)) for t in ts
    ]
    assert np.allclose(got, ref, rtol=1e-13, atol=1e-13)


def test_power_matrix_follows_the_definition_not_the_printed_entry():
    M = bn.bernstein_to_power_matrix(3)
    definition = [
        [(-1) ** (j - i) * math.comb(3, j) * math.comb(j, i) if j >= i else 0 for j in range(4)]
        for i in range(4)
    ]
    assert M.tolist() == definition
    assert M[0, 3] == -1  # (1 - t)^3 = 1 - 3t + 3t^2 - t^3
    printed = [[1, -3, 3, 1], [0, 3, -6, 3], [0, 0, 3, -3], [0, 0, 0, 1]]  # Bensid §2.3 as printed
    differs = [(i, j) for i in range(4) for j in range(4) if printed[i][j] != M[i, j]]
    assert differs == [(0, 3)]
    # with the definition, P M T reproduces exemple 2.2; with the printed entry it does not
    P = np.array(EX22, dtype=object).T
    T3 = bn.power_basis_vector(3, F(1, 2))
    assert (P @ M @ T3).tolist() == [sympy.Rational(5, 2), sympy.Rational(3, 8)]
    wrong = P @ np.array(printed, dtype=object) @ T3
    assert wrong.tolist() != [sympy.Rational(5, 2), sympy.Rational(3, 8)]


def test_power_matrix_rows_are_the_expanded_bernstein_polynomials():
    for n in range(6):
        M = bn.bernstein_to_power_matrix(n)
        for i in range(n + 1):
            poly = sympy.Poly(sympy.expand(ref_basis(i, n, T)), T)
            assert [poly.coeff_monomial(T**j) for j in range(n + 1)] == M[i].tolist()


def test_power_basis_vector():
    assert bn.power_basis_vector(3, F(1, 2)).tolist() == [
        1,
        sympy.Rational(1, 2),
        sympy.Rational(1, 4),
        sympy.Rational(1, 8),
    ]
    assert np.array_equal(bn.power_basis_vector(2, [2.0, 3.0]), [[1, 2, 4], [1, 3, 9]])
    assert bn.power_basis_vector(0, F(7, 3)).tolist() == [1]


def test_power_coefficients_round_trip():
    a = bn.power_coefficients(EX22)
    # b(t) = (1 + 3t, -2 + 9t - 9t^2 + t^3)
    assert a.tolist() == [[1, -2], [3, 9], [0, -9], [0, 1]]
    assert bn.power_to_bernstein(a).tolist() == EX22


def test_shift_and_casteljau_matrices():
    L = bn.shift_matrix(3)
    assert L.tolist() == [[0, 0, 0, 0], [1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]
    t = sympy.Rational(1, 3)
    C = bn.casteljau_matrix(3, t)
    assert C.tolist() == (L * t + np.eye(4, dtype=int).astype(object) * (1 - t)).tolist()
    assert C[0, 0] == sympy.Rational(2, 3) and C[1, 0] == sympy.Rational(1, 3) and C[0, 1] == 0


def test_first_column_of_PL_k_is_p_k():
    # Benítez §4: the first column of P L^k is p_k (the text says "primera fila")
    P = np.array(EX22, dtype=object).T
    L = bn.shift_matrix(3)
    Lk = np.eye(4, dtype=int).astype(object)
    for k in range(4):
        assert (P @ Lk)[:, 0].tolist() == EX22[k]
        Lk = Lk @ L


def test_one_matrix_step_is_one_de_casteljau_level():
    t = sympy.Rational(1, 2)
    P = np.array(EX22, dtype=object).T
    PC = P @ bn.casteljau_matrix(3, t)
    level1 = bz.de_casteljau_levels(EX22, t)[1]
    assert PC[:, :3].T.tolist() == level1.tolist()
    assert PC[:, 3].tolist() == [2, sympy.Rational(-1, 2)]  # (1 - t) p_3


def test_matrix_form_and_castel_product_on_exemple_2_2():
    for f in (bn.matrix_form_point, bn.castel_product):
        assert f(EX22, F(1, 2)).tolist() == [sympy.Rational(5, 2), sympy.Rational(3, 8)]


def test_castel_stage_matrices_of_the_text():
    # C_3 = (1-t)[I;0] + t[0;I] for four points (Benítez §3.2)
    t = sympy.Rational(1, 4)
    C3 = bn._castel_stage(3, t, True)
    assert C3.tolist() == [[1 - t, 0, 0], [t, 1 - t, 0], [0, t, 1 - t], [0, 0, t]]
    Cf = bn._castel_stage(2, 0.25, False)
    assert np.array_equal(Cf, [[0.75, 0], [0.25, 0.75], [0, 0.25]])


def test_castel_samples_21_points_like_the_octave_loop():
    X = bn.castel(OCTAVE)
    assert X.shape == (21, 2) and X.dtype == object
    for k in (0, 1, 7, 10, 20):
        assert X[k].tolist() == ref_point(OCTAVE, sympy.Rational(k, 20))
    Xf = bn.castel(np.array(OCTAVE, dtype=float), step=0.05)
    assert Xf.shape == (21, 2) and Xf.dtype == float
    assert np.allclose(Xf, X.astype(float), atol=1e-14)
    assert bn.castel([0, 1], F(1, 4)).tolist() == [
        0,
        sympy.Rational(1, 4),
        sympy.Rational(1, 2),
        sympy.Rational(3, 4),
        1,
    ]


def test_castel_problem_5_circle_error():
    # Benítez Problema 5: max |x^2 + y^2 - 1| over t = 0, 0.05, ..., 1 is 0.00054259
    X = bn.castel(bz.quarter_circle_cubic())
    err = max(abs(float(x**2 + y**2 - 1)) for x, y in X)
    assert round(err, 8) == 0.00054259


def test_castel_with_a_step_that_does_not_divide_one():
    X = bn.castel([[0, 0], [1, 1]], F(1, 3) + F(1, 100))
    assert X.shape[0] == 3  # t = 0, 103/300, 206/300


def test_one_point_curve():
    assert bn.castel_product([[2, 3]], F(1, 3)).tolist() == [2, 3]
    assert bn.matrix_form_point([[2, 3]], 0.5).tolist() == [2.0, 3.0]


# -------------------------------------------------------------------------------------------------
# (b) invariants
# -------------------------------------------------------------------------------------------------


@SETTINGS
@given(degrees, exact_t)
def test_partition_of_unity_exact(n, t):
    assert sum(bn.bernstein_basis(n, t)) == 1


@SETTINGS
@given(degrees, st.floats(min_value=-3, max_value=3, allow_nan=False))
def test_partition_of_unity_float(n, t):
    assert math.isclose(
        float(sum(bn.bernstein_basis(n, t))), 1.0, rel_tol=0, abs_tol=1e-12 * (1 + 2 * abs(t)) ** n
    )
    assert np.allclose(
        bn.bernstein_basis(n, np.array([t, t / 2])).sum(axis=1),
        1.0,
        atol=1e-12 * (1 + 2 * abs(t)) ** n,
    )


@SETTINGS
@given(degrees, unit_t)
def test_non_negative_on_unit_interval_exact(n, t):
    assert all(b >= 0 for b in bn.bernstein_basis(n, t))


@SETTINGS
@given(degrees, st.lists(float_unit, min_size=1, max_size=20))
def test_non_negative_on_unit_interval_float(n, ts):
    assert np.all(bn.bernstein_basis(n, np.array(ts)) >= 0)


@SETTINGS
@given(degrees, exact_t, st.data())
def test_symmetry_exact(n, t, data):
    i = data.draw(st.integers(0, n))
    assert bn.bernstein(i, n, 1 - t) == bn.bernstein(n - i, n, t)


@SETTINGS
@given(degrees, float_unit, st.data())
def test_symmetry_float(n, t, data):
    i = data.draw(st.integers(0, n))
    assert math.isclose(
        bn.bernstein(i, n, 1 - t), bn.bernstein(n - i, n, t), rel_tol=1e-12, abs_tol=1e-15
    )


@SETTINGS
@given(st.integers(1, 8), exact_t, st.data())
def test_recurrence_of_bensid_1_2_1(n, t, data):
    i = data.draw(st.integers(-1, n + 1))
    assert bn.bernstein(i, n, t) == (1 - t) * bn.bernstein(i, n - 1, t) + t * bn.bernstein(
        i - 1, n - 1, t
    )


@SETTINGS
@given(degrees, exact_t, st.data())
def test_exact_and_float_agree(n, t, data):
    i = data.draw(st.integers(0, n))
    k = data.draw(st.integers(0, 3))
    exact = bn.bernstein_derivative(i, n, t, order=k)
    approx = bn.bernstein_derivative(i, n, float(t), order=k)
    assert math.isclose(float(exact), approx, rel_tol=1e-9, abs_tol=1e-9 * 4**n)
    vec = bn.bernstein(i, n, np.array([float(t)]))
    assert math.isclose(float(bn.bernstein(i, n, t)), vec[0], rel_tol=1e-12, abs_tol=1e-12)


@SETTINGS
@given(exact_points(), exact_t)
def test_matrix_forms_agree_with_de_casteljau_exact(P, t):
    expected = bz.de_casteljau(P, t).tolist()
    assert bn.matrix_form_point(P, t).tolist() == expected
    assert bn.castel_product(P, t).tolist() == expected
    assert bz.bernstein_sum(P, t).tolist() == expected
    assert [sympy.sympify(v) for v in expected] == ref_point(P, t)
    n = len(P) - 1
    M = bn.bernstein_to_power_matrix(n)
    assert (
        np.array(bz.de_casteljau_levels(P, 0)[0], dtype=object).T @ M @ bn.power_basis_vector(n, t)
    ).tolist() == expected


@SETTINGS
@given(float_points(), float_unit)
def test_matrix_forms_agree_with_de_casteljau_float(P, t):
    expected = bz.de_casteljau(P, t)
    scale = 1 + max(abs(v) for row in P for v in row)
    for got in (bn.matrix_form_point(P, t), bn.castel_product(P, t), bz.bernstein_sum(P, t)):
        assert got.dtype == float
        assert np.allclose(got, expected, rtol=0, atol=1e-12 * scale)


@FEW
@given(exact_points(max_size=6))
def test_power_conversion_round_trip(P):
    assert bn.power_to_bernstein(bn.power_coefficients(P)).tolist() == [
        [sympy.sympify(v) for v in row] for row in P
    ]


# -------------------------------------------------------------------------------------------------
# (c) bad input
# -------------------------------------------------------------------------------------------------


def test_negative_degree():
    with pytest.raises(ValueError, match=r"n must be an integer >= 0; got -1"):
        bn.bernstein(0, -1, F(1, 2))


def test_non_integer_degree():
    with pytest.raises(TypeError, match=r"n must be an integer; got the float 3.0 \(write 3\)"):
        bn.bernstein_basis(3.0, F(1, 2))
    with pytest.raises(TypeError, match=r"n must be an integer; got '3'"):
        bn.shift_matrix("3")


def test_non_integer_index():
    with pytest.raises(TypeError, match=r"i must be an integer; got 1.5"):
        bn.bernstein(1.5, 3, F(1, 2))


def test_negative_or_non_integer_order():
    with pytest.raises(ValueError, match=r"order must be an integer >= 0; got -1"):
        bn.bernstein_derivative(1, 3, F(1, 2), order=-1)
    with pytest.raises(TypeError, match=r"order must be an integer; got the float 2.0"):
        bn.bernstein_derivative(1, 3, F(1, 2), order=2.0)


def test_parameter_not_a_number():
    with pytest.raises(TypeError, match=r"t must be a real number; got 'half' \(str\)"):
        bn.bernstein(1, 3, "half")
    with pytest.raises(TypeError, match=r"t must be a real number; got None"):
        bn.casteljau_matrix(2, None)


def test_parameter_not_finite():
    with pytest.raises(ValueError, match=r"t must be finite numbers; got nan"):
        bn.bernstein(1, 3, float("nan"))
    with pytest.raises(ValueError, match=r"t must be finite; got inf at index 1"):
        bn.bernstein_basis(3, [0.5, float("inf")])


def test_castel_step_outside_range():
    with pytest.raises(ValueError, match=r"step must be a number in \(0, 1\]; got 0"):
        bn.castel(OCTAVE, 0)
    with pytest.raises(ValueError, match=r"step must be a number in \(0, 1\]; got 3/2"):
        bn.castel(OCTAVE, F(3, 2))
    with pytest.raises(TypeError, match=r"step must be a real number"):
        bn.castel(OCTAVE, "0.05")


def test_matrix_form_bad_points():
    with pytest.raises(
        ValueError, match=r"points must contain at least 1 point\(s\); got an empty sequence"
    ):
        bn.matrix_form_point([], F(1, 2))
    with pytest.raises(ValueError, match=r"points must all have the same dimension"):
        bn.castel_product([[0, 0], [1, 2, 3]], F(1, 2))
    with pytest.raises(TypeError, match=r"points must contain numbers; got 'a'"):
        bn.power_coefficients([[0, "a"], [1, 2]])
