"""The explorers' figure: a matplotlib figure on ipympl's canvas widget, outside pyplot, with a
cheaper
frame image (:func:`course_lib.widgets.png.encode_png`) and no pointer messages to a hidden footer.
"""

from __future__ import annotations

import warnings

import numpy as np

from .png import encode_png

_CANVAS_CLASS = None


def canvas_class():
    """The ipympl canvas, with frame images compressed quickly and no pointer coordinates sent to a
    hidden footer (made once, on first use)."""
    global _CANVAS_CLASS
    if _CANVAS_CLASS is not None:
        return _CANVAS_CLASS
    from ipympl.backend_nbagg import Canvas

    class ExplorerCanvas(Canvas):
        """ipympl's canvas widget with a cheaper PNG for each frame (see :func:`encode_png`).

        The protocol is ipympl's: after a redraw the front end receives either the full image or,
        when nothing is transparent, a "diff" image in which unchanged pixels are 0. Pillow's PNG
        encoder chooses a row filter by trying all five, which for a 560 x 380 frame costs more
        than drawing the figure (7 ms against 4.5, at zlib level 1); unfiltered rows compress as
        well on these flat images, in about 2 ms with zlib and 0.4 ms with ISA-L (see
        :func:`deflate_function`).
        Falls back to the inherited method if the canvas lacks the expected attributes. While the
        footer is hidden, the toolbar's messages (the pointer's coordinates after each mouse move)
        are not sent.
        """

        def send_json(self, content):
            # matplotlib's toolbar puts the pointer's coordinates in the canvas's footer after
            # every mouse move; the explorers hide the footer, so that message (one more widget
            # update for the browser per move, during a drag as often as the frames) would go
            # nowhere.
            if content.get("type") == "message" and not self.footer_visible:
                return
            super().send_json(content)

        def get_diff_image(self):
            try:
                stale, last, force = self._png_is_old, self._last_buff, self._force_full
            except AttributeError:  # pragma: no cover - other matplotlib versions
                return super().get_diff_image()
            if not stale:
                return None
            rgba = np.asarray(self.get_renderer().buffer_rgba())
            words = rgba.view(np.uint32)[..., 0]
            full = (
                bool(force) or words.shape != np.shape(last) or bool((rgba[..., 3] != 255).any())
            )
            self.set_image_mode("full" if full else "diff")
            frame = words if full else np.where(words != last, words, 0)
            self._last_buff = words.copy()
            self._force_full = False
            self._png_is_old = False
            return encode_png(frame.view(np.uint8).reshape(*frame.shape, 4))

    _CANVAS_CLASS = ExplorerCanvas
    return ExplorerCanvas


def new_canvas(figsize, num):
    """A matplotlib figure on an ipympl canvas widget, outside pyplot's registry."""
    from ipympl.backend_nbagg import FigureManager
    from matplotlib.figure import Figure

    fig = Figure(figsize=figsize, dpi=100)
    canvas = canvas_class()(fig)
    with warnings.catch_warnings():
        # ipympl's toolbar passes its canvas on to traitlets, which warns about it
        warnings.filterwarnings(
            "ignore", message="Passing unrecognized arguments", category=DeprecationWarning
        )
        FigureManager(canvas, num)
    canvas.header_visible = False
    canvas.footer_visible = False
    canvas.resizable = False
    canvas.toolbar_visible = "fade-in-fade-out"
    canvas.toolbar_position = "left"
    canvas.capture_scroll = False
    return fig, canvas


def geometry_axes(ax):
    # No axis, ticks or text on the canvas: they cost more to render than the curves themselves.
    # Equal scaling comes from limits proportional to the axes' box (see Explorer._set_view).
    ax.set_axis_off()
