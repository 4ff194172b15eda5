"""The de Boor explorer (course_lib.widgets.deboor)."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import pytest
import sympy
from widget_support import close_all

from course_lib import Q, bspline, fmt
from course_lib import widgets as W


@pytest.fixture(autouse=True)
def _close_explorers():
    yield
    close_all()


def test_deboor_table_matches_bensid_5_3_exactly():
    e = W.deboor_explorer(degree=2)
    tab = bspline.de_boor_levels(*W.BENSID_5_1[:3], sympy.Rational(17, 4))
    assert e.state()["span"] == 2
    for alpha in ("α=3/4", "α=1/12", "α=1/4"):
        assert alpha in e.readout.value
    assert fmt(tab.point) in e.readout.value
    e.controls["level"].value = 1
    assert len(e.artists["point"].get_xdata()) == 0 and e.readout.value.count("α=") == 2
    e.controls["t"].value = 5.5
    assert e.state()["span"] == 3


def test_deboor_default_cubic_and_given_points():
    e = W.deboor_explorer()
    assert (
        e.degree == 3 and e.t == Q("2.7") and e.state()["span"] == 4
    )  # Bensid exemple 6.2: r = 4
    f = W.deboor_explorer([[0, 0], [1, 2], [2, 2], [3, 0], [4, 1]], degree=2)
    assert list(f.knots) == list(bspline.clamped_knots(5, 2))
    with pytest.raises(ValueError, match="knots"):
        W.deboor_explorer([[0, 0], [1, 2], [2, 2]], knots=[0, 1, 2], degree=2)
