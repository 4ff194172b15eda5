"""course_lib.plotting: the pure data functions against the algorithms, and the drawing helpers."""

from __future__ import annotations

import math
from fractions import Fraction

import matplotlib

matplotlib.use("Agg")

import numpy as np
import pytest
import sympy
from hypothesis import given, settings
from hypothesis import strategies as st
from matplotlib.figure import Figure
from property_support import examples

from course_lib import Q, bezier, bspline, nurbs, plotting, rational

CUBIC = [[1, -2], [2, 1], [3, 1], [4, -1]]  # Bensid exemple 2.2
EX51 = ([[-4, -1], [-2, 1], [1, 3], [3, 1]], [1, 2, 4, 5, 7, 9, 11], 2)
EX54 = ([[0, 0], [6, 12], [12, 12], [16, 4]], [0, 0, 0, 1, 3, 3, 3], 2)


def _ax():
    return Figure().add_subplot()


# ----------------------------------------------------------------------------------------------
# style
# ----------------------------------------------------------------------------------------------


def test_palette_colours_are_distinct_and_styles_copy():
    colours = list(plotting.PALETTE.values())
    assert len(set(colours)) == len(colours)
    s = plotting.style("curve")
    s["color"] = "red"
    assert plotting.style("curve")["color"] == plotting.PALETTE["blue"]


def test_style_rejects_unknown_name():
    with pytest.raises(ValueError, match="style name must be one of"):
        plotting.style("nope")


def test_level_colours_cycle():
    assert plotting.level_color(0) != plotting.level_color(1)
    assert plotting.level_color(7) == plotting.level_color(0)
    with pytest.raises(ValueError):
        plotting.level_color(-1)


# ----------------------------------------------------------------------------------------------
# samples
# ----------------------------------------------------------------------------------------------


def test_bezier_samples_agree_with_de_casteljau():
    ts, xy = plotting.bezier_samples(CUBIC, num=9)
    assert xy.shape == (9, 2) and ts[0] == 0 and ts[-1] == 1
    for t, p in zip(ts, xy):
        exact = bezier.de_casteljau(CUBIC, Q(float(t)))
        np.testing.assert_allclose(p, [float(v) for v in exact], atol=1e-12)


def test_bezier_samples_outside_unit_interval():
    ts, xy = plotting.bezier_samples(CUBIC, num=3, interval=(-1, 2))
    assert ts.tolist() == [-1.0, 0.5, 2.0]
    np.testing.assert_allclose(xy[0], [float(v) for v in bezier.de_casteljau(CUBIC, -1)])


@pytest.mark.parametrize("bad, err", [((1, 0), ValueError), ((0,), TypeError), ("01", TypeError)])
def test_samples_reject_bad_interval(bad, err):
    with pytest.raises(err):
        plotting.bezier_samples(CUBIC, interval=bad)


def test_samples_reject_too_few_samples():
    with pytest.raises(ValueError, match="num"):
        plotting.bezier_samples(CUBIC, num=1)
    with pytest.raises(TypeError):
        plotting.bezier_samples(CUBIC, num=2.0)


def test_rational_samples_agree_with_rational_de_casteljau():
    P, w = [[1, 0], [1, 1], [0, 1]], [1, 1, 2]
    ts, xy = plotting.rational_samples(P, w, num=5)
    for t, p in zip(ts, xy):
        np.testing.assert_allclose(
            p, [float(v) for v in rational.rational_de_casteljau(P, w, Q(float(t)))], atol=1e-12
        )
    np.testing.assert_allclose(
        np.hypot(xy[:, 0], xy[:, 1]), 1.0, atol=1e-12
    )  # Bensid exemple 3.2: a quarter circle


def test_bspline_samples_cover_domain_and_knots():
    P, U, d = EX51
    ts, xy = plotting.bspline_samples(P, U, d, num=4)
    assert ts[0] == 4 and ts[-1] == 7 and 5.0 in ts.tolist()
    for t, p in zip(ts, xy):
        np.testing.assert_allclose(
            p, [float(v) for v in bspline.de_boor(P, U, d, Q(float(t)))], atol=1e-12
        )


def test_nurbs_samples_of_the_circle_lie_on_it():
    for kind in ("seven", "nine"):
        P, w, U, d = nurbs.circle(kind=kind)
        _, xy = plotting.nurbs_samples(P, w, U, d, num=50)
        np.testing.assert_allclose(np.hypot(xy[:, 0], xy[:, 1]), 1.0, atol=1e-12)


def test_basis_samples_partition_of_unity_on_the_domain_only():
    ts, N = plotting.basis_samples(2, EX51[1], num=61)
    assert N.shape == (len(ts), 4)
    total = N.sum(axis=1)
    inside = (ts >= 4) & (ts <= 7)
    np.testing.assert_allclose(total[inside], 1.0, atol=1e-12)
    assert np.all(total[(ts > 1) & (ts < 2)] < 1)  # only N_{0,2} on [1, 2): (t-1)^2/3 < 1
    for k in (3, 17, 40):
        for i in range(4):
            assert N[k, i] == pytest.approx(
                float(bspline.basis(i, 2, EX51[1], float(ts[k]))), abs=1e-12
            )


@settings(max_examples=examples(30), deadline=None)
@given(st.integers(0, 4), st.lists(st.integers(0, 6), min_size=2, max_size=10))
def test_basis_samples_equal_basis_all_everywhere(degree, knots):
    knots = sorted(knots)
    if len(knots) < degree + 2:
        with pytest.raises(ValueError, match="at least degree"):
            plotting.basis_samples(degree, knots, num=5)
        return
    ts, N = plotting.basis_samples(degree, knots, num=17)
    want = np.array(
        [[float(v) for v in bspline.basis_all(degree, knots, Q(float(t)))] for t in ts]
    )
    np.testing.assert_allclose(N, want, atol=1e-12)


def test_basis_samples_reject_bad_knots():
    with pytest.raises(ValueError, match="non-decreasing"):
        plotting.basis_samples(1, [0, 2, 1])


# ----------------------------------------------------------------------------------------------
# hull, levels, comb, knots
# ----------------------------------------------------------------------------------------------


def test_hull_polygon_is_closed_convex_hull():
    H = plotting.hull_polygon(CUBIC)
    assert H[0].tolist() == H[-1].tolist()
    np.testing.assert_array_equal(H[:-1], np.array(bezier.convex_hull(CUBIC), dtype=float))


def test_level_polylines_shapes_and_errors():
    levels = bezier.de_casteljau_levels(CUBIC, Fraction(1, 2))
    polys = plotting.level_polylines(levels)
    assert [p.shape for p in polys] == [(3, 2), (2, 2), (1, 2)]
    assert polys[-1].tolist() == [[2.5, 0.375]]
    assert len(plotting.level_polylines(levels, 1)) == 1
    with pytest.raises(ValueError, match="upto"):
        plotting.level_polylines(levels, 4)
    with pytest.raises(TypeError):
        plotting.level_polylines("levels")


def test_de_boor_polylines_end_at_the_curve_point():
    P, U, d = EX51
    tab = bspline.de_boor_levels(P, U, d, Fraction(17, 4))
    polys = plotting.de_boor_polylines(tab)
    assert [len(p) for p in polys] == [3, 2, 1]
    assert polys[-1][0].tolist() == [float(v) for v in tab.point]
    with pytest.raises(TypeError, match="de Boor table"):
        plotting.de_boor_polylines(object())
    with pytest.raises(ValueError):
        plotting.de_boor_polylines(tab, 3)


def test_curvature_comb_lengths_and_directions():
    ts = np.linspace(0, 1, 7)
    feet, tips, kappa = plotting.curvature_comb(CUBIC, ts, 0.25)
    for t, f, tip, k in zip(ts, feet, tips, kappa):
        exact_k = float(bezier.signed_curvature(CUBIC, Q(float(t))))
        assert k == pytest.approx(exact_k, rel=1e-10)
        assert np.linalg.norm(tip - f) == pytest.approx(0.25 * abs(exact_k), rel=1e-10)
        tangent = np.array([float(v) for v in bezier.derivative(CUBIC, Q(float(t)), 1)])
        assert abs(np.dot(tip - f, tangent)) < 1e-9 * np.linalg.norm(tangent)


def test_curvature_comb_of_a_circle_points_outwards():
    P, w = [[1, 0], [1, 1], [0, 1]], [1, 1, 2]
    _, tips, kappa = plotting.curvature_comb(P, np.linspace(0, 1, 5), 0.5, weights=w)
    np.testing.assert_allclose(kappa, 1.0, atol=1e-12)  # counter-clockwise unit circle
    np.testing.assert_allclose(np.hypot(tips[:, 0], tips[:, 1]), 1.5, atol=1e-12)


def test_curvature_comb_is_nan_where_the_speed_vanishes():
    _, tips, kappa = plotting.curvature_comb([[0, 0], [0, 0], [1, 1]], [0.0, 0.5], 1.0)
    assert math.isnan(kappa[0]) and np.all(np.isnan(tips[0]))
    assert np.all(np.isfinite(tips[1]))


def test_curvature_comb_rejects_space_curves():
    with pytest.raises(ValueError, match="planar"):
        plotting.curvature_comb([[0, 0, 0], [1, 1, 1]], [0.5], 1)


@settings(max_examples=examples(25), deadline=None)
@given(
    st.lists(st.tuples(st.integers(-20, 20), st.integers(-20, 20)), min_size=3, max_size=6),
    st.fractions(min_value=Fraction(1, 10), max_value=Fraction(9, 10), max_denominator=20),
)
def test_curvature_comb_matches_signed_curvature(points, t):
    try:
        exact = bezier.signed_curvature(points, t)
    except ValueError:  # zero speed at t
        return
    _, _, kappa = plotting.curvature_comb(points, [float(t)], 1.0)
    # a straight piece has curvature 0 exactly and a rounding error in floats, on the scale of
    # the machine epsilon times the square of the points' size over the cube of the speed
    assert kappa[0] == pytest.approx(float(exact), rel=1e-8, abs=1e-9)


def test_knot_marker_positions_stack_repeated_knots():
    marks = plotting.knot_marker_positions([0, 0, 1, 2, 2, 2])
    assert marks[:, 1].tolist() == [0, 1, 0, 0, 1, 2]
    assert marks[:, 0].tolist() == [0, 0, 1, 2, 2, 2]
    with pytest.raises(ValueError):
        plotting.knot_marker_positions([1, 0])


@pytest.mark.parametrize(
    "degree, value",
    [(2, Fraction(2)), (2, Fraction(1, 2)), (3, Fraction(27, 10)), (3, Fraction(2))],
)
def test_point_on_curve_index_after_inserting_degree_times(degree, value):
    if degree == 2:
        P, U = EX54[0], EX54[1]
    else:
        P = [[2, 1], [4, 8], [5, -1], [3, -2], [2, -4]]
        U = Q(["1.2", "1.4", "1.5", "2.0", "2.4", "3.1", "5.0", "6.4", "7.3"])
    p = bspline.multiplicity(U, value)
    newP, newU = bspline.insert_knot(P, U, degree, value, degree - p)
    k = plotting.point_on_curve_index(newU, degree, value)
    assert k is not None
    assert list(newP[k]) == list(bspline.de_boor(P, U, degree, value))


def test_point_on_curve_index_none_below_degree_and_domain_ends():
    assert plotting.point_on_curve_index([0, 0, 0, 1, 3, 3, 3], 2, 2) is None
    P, U, d = EX54
    assert list(P[plotting.point_on_curve_index(U, d, 0)]) == list(bspline.de_boor(P, U, d, 0))
    assert list(P[plotting.point_on_curve_index(U, d, 3)]) == list(bspline.de_boor(P, U, d, 3))
    with pytest.raises(ValueError, match="outside"):
        plotting.point_on_curve_index(U, d, 4)


def test_view_limits_and_grid():
    (x0, x1), (y0, y1) = plotting.view_limits([[0, 0], [4, 1]], margin=0.25)
    assert (x0, x1) == (-1.0, 5.0) and (y1 - y0) == pytest.approx(6.0)
    (x0, x1), _ = plotting.view_limits([[1, 1]], margin=0, min_span=2)
    assert (x0, x1) == (0.0, 2.0)
    with pytest.raises(ValueError, match="finite"):
        plotting.view_limits([[np.nan, 0]])
    assert plotting.nice_step(1) == 0.2 and plotting.nice_step(100, lines=10) == 10
    segs = plotting.grid_segments((0, 2), (0, 1), 0.5)
    assert segs.shape == (5 + 3, 2, 2)
    with pytest.raises(ValueError):
        plotting.grid_segments((0, 1), (0, 1), 0)


# ----------------------------------------------------------------------------------------------
# drawing
# ----------------------------------------------------------------------------------------------


def test_plot_helpers_return_the_axes_they_draw_on():
    P, U, d = EX51
    cases = [
        lambda ax: plotting.plot_control_polygon(CUBIC, ax),
        lambda ax: plotting.plot_bezier(CUBIC, ax, hull=True),
        lambda ax: plotting.plot_casteljau_construction(
            bezier.de_casteljau_levels(CUBIC, Fraction(1, 3)), ax
        ),
        lambda ax: plotting.plot_rational([[1, 0], [1, 1], [0, 1]], [1, 1, 2], ax),
        lambda ax: plotting.plot_bspline(P, U, d, ax),
        lambda ax: plotting.plot_de_boor_construction(bspline.de_boor_levels(P, U, d, 5), ax),
        lambda ax: plotting.plot_basis(d, U, ax, highlight=2),
        lambda ax: plotting.plot_nurbs(*nurbs.circle(), ax, unit_circle=True),
        lambda ax: plotting.plot_hodograph(CUBIC, ax, t=Fraction(3, 10)),
        lambda ax: plotting.plot_curvature_comb(CUBIC, ax),
        lambda ax: plotting.plot_difference_curve(CUBIC, [[1, -1], [2, 2], [3, 0], [4, -1]], ax),
        lambda ax: plotting.plot_knot_insertion(*EX54[:3], 2, 2, ax),
    ]
    for draw in cases:
        ax = _ax()
        assert draw(ax) is ax
        assert ax.lines, "nothing drawn"


def test_plot_bezier_without_axes_makes_a_figure():
    import matplotlib.pyplot as plt

    ax = plotting.plot_bezier(CUBIC)
    try:
        assert ax.figure is not None and len(ax.lines) == 2
    finally:
        plt.close(ax.figure)


def test_plot_helpers_reject_bad_axes_and_points():
    with pytest.raises(TypeError, match="Axes"):
        plotting.plot_bezier(CUBIC, ax="axes")
    with pytest.raises(ValueError, match="planar"):
        plotting.plot_control_polygon([[0, 0, 0], [1, 1, 1]], _ax())
    with pytest.raises(ValueError, match="highlight"):
        plotting.plot_basis(2, EX51[1], _ax(), highlight=4)


def test_plot_casteljau_construction_draws_every_level():
    ax = plotting.plot_casteljau_construction(
        bezier.de_casteljau_levels(CUBIC, Fraction(1, 2)), _ax(), curve=False
    )
    data = [line.get_xydata().tolist() for line in ax.lines]
    assert [[1.5, -0.5], [2.5, 1.0], [3.5, 0.0]] in data and [[2.0, 0.25], [3.0, 0.5]] in data
    assert data[-1] == [[2.5, 0.375]]


def test_plot_basis_support_and_sum():
    ax = plotting.plot_basis(2, EX51[1], _ax(), highlight=1)
    from matplotlib.patches import Rectangle

    patch = ax.patches[0]
    if isinstance(patch, Rectangle):
        x0, x1 = patch.get_x(), patch.get_x() + patch.get_width()
    else:
        xs = np.asarray(patch.get_xy())[:, 0]
        x0, x1 = xs.min(), xs.max()
    assert (x0, x1) == (pytest.approx(2), pytest.approx(7))  # [t_1, t_4)
    sum_line = [line for line in ax.lines if line.get_label() == "sum"][0]
    x, y = sum_line.get_data()
    np.testing.assert_allclose(y[(x >= 4) & (x <= 7)], 1.0, atol=1e-12)


def test_plot_difference_curve_bound_circle():
    q = [[1, -1], [2, 2], [3, 0], [4, -1]]
    ax = plotting.plot_difference_curve(CUBIC, q, _ax())
    assert ax.patches[0].get_radius() == pytest.approx(float(bezier.difference_bound(CUBIC, q)))
    with pytest.raises(ValueError):
        plotting.plot_difference_curve(CUBIC, [[0, 0], [1, 1]], _ax())


def test_plot_knot_insertion_stars_the_point_on_the_curve():
    ax = plotting.plot_knot_insertion(*EX54[:3], 2, 2, _ax())
    star = ax.lines[-1].get_xydata().tolist()
    assert star == [[12.0, 10.0]] == [[float(v) for v in bspline.de_boor(*EX54[:3], 2)]]
    ax = plotting.plot_knot_insertion(*EX54[:3], 2, 1, _ax())
    assert ax.lines[-1].get_label() != "control point on the curve"
    assert sympy.Integer(2) in list(bspline.insert_knot(*EX54[:3], 2, 1)[1])


def test_basis_color_is_the_colour_of_the_static_figures():
    from matplotlib.figure import Figure

    ax = plotting.plot_basis(2, [0, 0, 0, 1, 2, 2, 2], Figure().add_subplot())
    lines = [ln for ln in ax.lines if ln.get_label().startswith("N")] or ax.lines[:4]
    assert plotting.basis_color(0) == "#0072B2" and plotting.basis_color(
        9
    ) == plotting.basis_color(1)
    assert matplotlib.colors.same_color(lines[1].get_color(), plotting.basis_color(1))
    with pytest.raises(TypeError, match="must be an integer"):
        plotting.basis_color(1.5)
    with pytest.raises(ValueError):
        plotting.basis_color(-1)
