"""What the symbolic tests share: every derivation built once per session, the random source of the
spot checks and their independent exact helpers (plain Fractions and math.comb, no sympy and no
course_lib)."""

from __future__ import annotations

import math
import random
from fractions import Fraction as F

from course_lib import symbolic as S

RNG = random.Random(20110524)
NAMES = list(S.all_derivations())
_BUILT = {}  # name -> Derivation


def built(name):
    """Each derivation is built (and verified) once per test session."""
    if name not in _BUILT:
        _BUILT[name] = S.all_derivations()[name]()
    return _BUILT[name]


# ----------------------------------------------------------------------------------------------
# independent exact helpers (no sympy, no course_lib)
# ----------------------------------------------------------------------------------------------


def rand_frac(lo=-3, hi=3, den=7):
    return F(RNG.randint(lo * den, hi * den), RNG.randint(1, den))


def rand_unit():
    """A random Fraction in (0, 1)."""
    d = RNG.randint(2, 13)
    return F(RNG.randint(1, d - 1), d)


def B(i, n, x):
    if i < 0 or i > n:
        return F(0)
    return math.comb(n, i) * F(x) ** i * (1 - F(x)) ** (n - i)


def bezier(points, x):
    return sum(p * B(k, len(points) - 1, x) for k, p in enumerate(points))


def casteljau_levels(points, x):
    levels = [list(points)]
    while len(levels[-1]) > 1:
        prev = levels[-1]
        levels.append([(1 - x) * prev[k] + x * prev[k + 1] for k in range(len(prev) - 1)])
    return levels


def poly_mul(a, b):
    out = [F(0)] * (len(a) + len(b) - 1)
    for i, u in enumerate(a):
        for j, v in enumerate(b):
            out[i + j] += u * v
    return out


def bernstein_coeffs(i, n):
    """Power coefficients of B_i^n."""
    c = [F(math.comb(n, i))]
    for _ in range(i):
        c = poly_mul(c, [F(0), F(1)])
    for _ in range(n - i):
        c = poly_mul(c, [F(1), F(-1)])
    return c


def poly_eval(c, x):
    return sum(v * F(x) ** k for k, v in enumerate(c))


def poly_diff(c, r=1):
    for _ in range(r):
        c = [k * c[k] for k in range(1, len(c))] or [F(0)]
    return c


def bezier_coeffs(points):
    n = len(points) - 1
    out = [F(0)] * (n + 1)
    for k, p in enumerate(points):
        for j, v in enumerate(bernstein_coeffs(k, n)):
            out[j] += p * v
    return out


def cox_de_boor(i, d, U, x):
    """N_{i,d}(x) with half-open spans [t_k, t_{k+1}) and 0/0 = 0."""
    if d == 0:
        return F(1) if U[i] <= x < U[i + 1] else F(0)
    out = F(0)
    if U[i + d] != U[i]:
        out += (x - U[i]) / F(U[i + d] - U[i]) * cox_de_boor(i, d - 1, U, x)
    if U[i + d + 1] != U[i + 1]:
        out += (U[i + d + 1] - x) / F(U[i + d + 1] - U[i + 1]) * cox_de_boor(i + 1, d - 1, U, x)
    return out


def bspline_point(points, U, d, x):
    return sum(p * cox_de_boor(k, d, U, x) for k, p in enumerate(points))


def in_span(a, b):
    return F(a) + (F(b) - F(a)) * rand_unit()


def random_n_i(lo=2, hi=14):
    n = RNG.randint(lo, hi)
    return n, RNG.randint(1, n - 1)


def curvature_at_zero(xs, ys):
    """Squared curvature at t = 0 of the curve of power coefficients xs, ys (exact)."""
    x1, y1 = xs[1], ys[1]
    x2, y2 = 2 * xs[2], 2 * ys[2]
    return (x1 * y2 - y1 * x2) ** 2 / (x1**2 + y1**2) ** 3  # kappa^2


def rational_coeffs(points, weights):
    num = bezier_coeffs([w * p for w, p in zip(weights, points)])
    den = bezier_coeffs(list(weights))
    return num, den


def quotient_derivs(num, den, x):
    """Value, first and second derivative of num/den at x (exact)."""
    N = [poly_eval(poly_diff(num, r), x) for r in range(3)]
    D = [poly_eval(poly_diff(den, r), x) for r in range(3)]
    d1 = (D[0] * N[1] - D[1] * N[0]) / D[0] ** 2
    d2 = (N[2] - 2 * D[1] * d1 - D[2] * N[0] / D[0]) / D[0]
    return N[0] / D[0], d1, d2


def rational_point(P, w, x):
    n = len(P) - 1
    return sum(w[k] * P[k] * B(k, n, x) for k in range(n + 1)) / sum(
        w[k] * B(k, n, x) for k in range(n + 1)
    )
