"""course_lib.widgets.canvas: full and diff frames, and no pointer messages to a hidden footer."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import numpy as np
import pytest
from widget_support import close_all, mouse

from course_lib import Q
from course_lib import widgets as W


@pytest.fixture(autouse=True)
def _close_explorers():
    yield
    close_all()


def test_canvas_frames_are_the_full_figure_or_its_changed_pixels(monkeypatch):
    import io

    from PIL import Image

    e = W.casteljau_explorer()
    sent = []
    monkeypatch.setattr(
        e.canvas, "send_binary", lambda data: sent.append((e.canvas._image_mode, data))
    )
    e.canvas._force_full = True
    e.canvas.draw()
    before = np.asarray(e.canvas.get_renderer().buffer_rgba()).copy()
    mode, data = sent[-1]
    full = Image.open(io.BytesIO(data))
    assert mode == "full" and np.array_equal(np.asarray(full), before)
    e.update(t=Q("0.9"))
    e.canvas.draw()
    after = np.asarray(e.canvas.get_renderer().buffer_rgba())
    mode, data = sent[-1]
    diff = np.asarray(Image.open(io.BytesIO(data)))
    assert mode == "diff" and diff.shape == after.shape
    changed = np.any(after != before, axis=2)
    assert changed.any() and np.array_equal(diff[changed], after[changed])
    assert not diff[~changed].any(), "unchanged pixels are 0 in a diff image"


def test_pointer_messages_are_not_sent_to_a_hidden_footer():
    e = W.casteljau_explorer()
    e.canvas.draw()
    ((ax, pts, _),) = [(a, p, h) for n, a, p, h in e._handles() if n == "points"]
    x, y = ax.transData.transform(np.asarray(pts, dtype=float)[1])
    assert not e.canvas.footer_visible
    mouse(e, "motion_notify_event", x + 3, y + 3)
    assert e.canvas._message == "", "a hidden footer gets no pointer coordinates"
    e.canvas.footer_visible = True
    mouse(e, "motion_notify_event", x + 4, y + 4)
    assert "(x, y) =" in e.canvas._message, "a visible footer shows them, as in ipympl"
