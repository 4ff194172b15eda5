"""Default data of the explorers, all from the source texts."""

from __future__ import annotations

import sympy

# Default data, all from the source texts.
BENSID_2_2 = [[1, -2], [2, 1], [3, 1], [4, -1]]  # Bensid exemple 2.2 (de Casteljau at t = 1/2)
BENSID_2_3 = [[1, 1], [3, 5], [7, 9], [11, 1]]  # Bensid exemple 2.3 (derivatives)
BENITEZ_CUBIC = [[1, 0], [0, 2], [3, 3], [2, 0]]  # Benítez §4, the Octave example
BENSID_3_2 = ([[1, 0], [1, 1], [0, 1]], [1, 1, 2])  # Bensid exemple 3.2 (quarter circle)
BENSID_4_1_KNOTS = [1, 2, 4, 5, 7, 9, 11]  # Bensid exemple 4.1 / 5.1
BENSID_5_1 = (
    [[-4, -1], [-2, 1], [1, 3], [3, 1]],
    BENSID_4_1_KNOTS,
    2,
    sympy.Rational(17, 4),
)  # + ex. 5.3
BENSID_5_4 = (
    [[0, 0], [6, 12], [12, 12], [16, 4]],
    [0, 0, 0, 1, 3, 3, 3],
    2,
    2,
)  # Bensid exemple 5.4
BENSID_6_2 = (  # Bensid exemple 6.2 without its weights: a cubic B-spline, t = 2.7
    [[2, 1], [4, 8], [5, -1], [3, -2], [2, -4]],
    ["1.2", "1.4", "1.5", "2.0", "2.4", "3.1", "5.0", "6.4", "7.3"],
    3,
    sympy.Rational(27, 10),
)
