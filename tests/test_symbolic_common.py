"""course_lib.symbolic.common: the symbolic Bernstein polynomial and the arguments' checks."""

from __future__ import annotations

import numpy as np
import pytest
import sympy

from course_lib import nurbs
from course_lib import symbolic as S


def test_input_validation():
    with pytest.raises(TypeError, match="degrees must be an iterable of integers"):
        S.bezier_subdivision(degrees=3)
    with pytest.raises(ValueError, match="degrees must be an integer >= 1; got 0"):
        S.bezier_subdivision(degrees=[0, 1])
    with pytest.raises(ValueError, match="at least one degree"):
        S.de_casteljau_lemma(degrees=[])
    with pytest.raises(TypeError, match="levels must be a function"):
        S.de_casteljau_lemma(levels=5, degrees=[1])
    with pytest.raises(TypeError, match="claimed must be a sympy expression"):
        S.bernstein_recurrence(claimed=object())
    with pytest.raises(TypeError, match="i must be an integer or a sympy expression"):
        S.bernstein_expr(1.5, 3)
    with pytest.raises(TypeError, match="claimed must be a 2 x 1 matrix"):
        S.rational_endpoint_tangent(sympy.Matrix([1, 2, 3]))
    with pytest.raises(ValueError, match="degrees must be at most 4"):
        S.rational_derivatives_leibniz(degrees=[5])
    with pytest.raises(ValueError, match="Expected 10 knots for 7 control points"):
        P, w, U, _ = nurbs.circle()
        S.nurbs_circle((P, w, list(U) + [1]))


def test_bernstein_expr():
    assert S.bernstein_expr(1, 3) == 3 * S.t * (1 - S.t) ** 2
    assert S.bernstein_expr(-1, 3) == 0 and S.bernstein_expr(4, 3) == 0
    assert S.bernstein_expr(np.int64(2), 2) == S.t**2
