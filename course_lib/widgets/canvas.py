"""The explorers' canvas: the figure sent to the browser as vectors, drawn there by the page.

The explorers keep building their pictures as matplotlib artists (their styles, colours and
z-order come from :mod:`course_lib.plotting`), but a frame is no longer a raster image. A
:class:`SceneRenderer` walks the figure as any matplotlib renderer does and records what it is
asked to draw (paths, markers, text) in the canvas's pixels; the front end
(``static/explorer.js``) draws these records on an HTML canvas. The geometry itself (curve samples,
construction levels, polygons, basis functions, ...) is what the kernel computed with course_lib;
the page only draws it, and moves the dragged handle at once while the kernel's answer follows.

A frame is three traits sent in one message: ``scene`` (JSON: size, handles and one record per
drawing call, with its style), ``verts`` (the vertices of all records, float32 pairs in CSS pixels
from the top-left corner) and ``codes`` (one byte per vertex: 1 move, 2 line, 79 close).
Consecutive records of the same style are merged into one path, so a grid of 40 lines is one
record.

The page sends the pointer (``down``, ``move``, ``up``, in CSS pixels) and the keyboard (``key``: a
handle and a direction) as custom messages; :class:`SceneCanvas` turns the pointer messages into
matplotlib mouse events (so the explorers' handlers see what they saw with ipympl). A scene says
which request it answers (``a`` in its head: ``move``, ``key`` or null), and a request that drew
nothing is answered with ``{"type": "ack", "of": kind}``. The page sends the latest mouse move
once the previous one is answered (the moves in between are dropped, never queued in the kernel),
and in the kernel a move is handled after its message, once the kernel is idle again
(:func:`defer_move`: a newer move arriving meanwhile replaces it).

While one handle moves most of the figure stays as it was: each canvas keeps a
:class:`LayerCache`, the records of every artist, and a scene records again only the artists that
changed (or whose axes' view did) and replays the others.
"""

from __future__ import annotations

import json
import pathlib

import numpy as np

STATIC = pathlib.Path(__file__).resolve().parent / "static"

# the page's messages that it counts as unanswered until a scene or an ``ack`` comes back
ANSWERED = ("move", "key")


def _running_loop():
    """The event loop running this thread (the kernel's), or None (a plain script or a test)."""
    import asyncio

    try:
        return asyncio.get_running_loop()
    except RuntimeError:
        return None


def defer_move(canvas, content):
    """Keep ``content``, a mouse move from the page, as the one the canvas handles next; True when
    no move was waiting (the caller then schedules the handling), False when it replaced one (the
    older position is dropped: only the newest is drawn).

    The kernel tells the page it is busy while it handles a message and idle after; JupyterLab
    shows that in the notebook's toolbar, and in a long notebook each change of the indicator
    makes the browser repaint and layerize the whole page (tens of milliseconds on a small
    machine). A move handled *after* the message, once the kernel is idle again, keeps the busy
    spell short enough that the indicator hardly changes during a drag.
    """
    if not isinstance(content, dict) or content.get("type") != "move":
        raise ValueError(f"defer_move takes a move message from the page; got {content!r}.")
    first = canvas._deferred is None
    canvas._deferred = content
    return first


_CAPS = {"butt": "butt", "round": "round", "projecting": "square"}
_JOINS = {"miter": "miter", "round": "round", "bevel": "bevel"}


def _colour(rgba, alpha=None):
    """CSS colour text of an RGB(A) tuple, or None when it is invisible."""
    if rgba is None:
        return None
    r, g, b = (float(v) for v in rgba[:3])
    a = float(rgba[3]) if len(rgba) > 3 else 1.0
    if alpha is not None:
        a = float(alpha)
    if a <= 0:
        return None
    text = f"#{round(r * 255):02x}{round(g * 255):02x}{round(b * 255):02x}"
    return text if a >= 1 else text + f"{round(a * 255):02x}"


def _renderer_class():
    from matplotlib.backend_bases import GraphicsContextBase, RendererBase

    class SceneRenderer(RendererBase):
        """A matplotlib renderer that records drawing calls instead of painting pixels."""

        def __init__(self, width, height, dpi):
            super().__init__()
            self.width, self.height, self.dpi = width, height, dpi
            self.items = []
            self._verts = []
            self._codes = []
            self._count = 0
            self._last_key = None
            self._clips = {}
            self.layer_cache = None  # the LayerCache of the scene being recorded, if any

        # -- what matplotlib asks of a renderer ------------------------------------------------
        def flipy(self):
            return False

        def get_canvas_width_height(self):
            return self.width, self.height

        def points_to_pixels(self, points):
            return points * self.dpi / 72.0

        def new_gc(self):
            return GraphicsContextBase()

        def option_image_nocomposite(self):
            return True

        def draw_image(self, gc, x, y, im, transform=None):  # pragma: no cover - no images
            pass

        # -- records ---------------------------------------------------------------------------
        def _style(self, gc, rgbFace):
            alpha = gc.get_alpha() if gc.get_forced_alpha() else None
            fill = None if rgbFace is None else _colour(rgbFace, alpha)
            lw = float(self.points_to_pixels(gc.get_linewidth()))
            stroke = _colour(gc.get_rgb()) if lw > 0 else None
            style = {}
            if fill:
                style["f"] = fill
            if stroke:
                style["s"] = stroke
                style["w"] = round(float(lw), 2)
                offset, dashes = gc.get_dashes()
                if dashes is not None and len(dashes):
                    style["d"] = [round(float(self.points_to_pixels(v)), 2) for v in dashes]
                    if offset:
                        style["do"] = round(float(self.points_to_pixels(offset)), 2)
                cap, join = gc.get_capstyle(), gc.get_joinstyle()
                if cap != "butt":
                    style["cap"] = _CAPS.get(cap, "butt")
                if join != "miter":
                    style["join"] = _JOINS.get(join, "miter")
            clip = gc.get_clip_rectangle()
            if clip is not None:
                style["c"] = self._clip_css(clip)
            return style

        def _clip_css(self, clip):
            """``[x, y, width, height]`` of a clip box in CSS pixels from the top (cached: every
            artist of an axes has the same one)."""
            key = tuple(float(v) for v in clip.bounds)
            css = self._clips.get(key)
            if css is None:
                x0, y0, w, h = key
                css = [round(x0, 1), round(self.height - y0 - h, 1), round(w, 1), round(h, 1)]
                self._clips[key] = css
            return css

        def _clip_box(self, gc):
            """The clip rectangle, a few pixels larger (a line's width), for Path.cleaned: the
            parts of a line outside the axes are not sent."""
            clip = gc.get_clip_rectangle()
            if clip is None:
                return None
            x0, y0, x1, y1 = clip.extents
            m = 4.0
            return (x0 - m, y0 - m, x1 + m, y1 + m)

        def _add(self, verts, codes):
            start = self._count
            self._verts.append(np.asarray(verts, dtype=np.float32).reshape(-1, 2))
            self._codes.append(np.asarray(codes, dtype=np.uint8))
            self._count += len(codes)
            return start, len(codes)

        def draw_path(self, gc, path, transform, rgbFace=None):
            style = self._style(gc, rgbFace)
            if "f" not in style and "s" not in style:
                return
            p = path.cleaned(
                transform=transform,
                remove_nans=True,
                curves=False,
                clip=None if "f" in style else self._clip_box(gc),
            )
            codes = np.asarray(p.codes, dtype=np.uint8)
            keep = codes != 0  # STOP
            verts, codes = p.vertices[keep], codes[keep]
            if not len(codes):
                return
            verts = np.column_stack([verts[:, 0], self.height - verts[:, 1]])
            self._append_path(style, verts, codes)

        def _append_path(self, style, verts, codes):
            key = repr(style)
            start, n = self._add(verts, codes)
            if key == self._last_key and self.items and self.items[-1]["t"] == "p":
                self.items[-1]["n"] += n  # the same style again: one more subpath
            else:
                self.items.append({"t": "p", "o": start, "n": n, **style})
                self._last_key = key

        def draw_path_collection(
            self,
            gc,
            master_transform,
            paths,
            all_transforms,
            offsets,
            offset_trans,
            facecolors,
            edgecolors,
            linewidths,
            linestyles,
            antialiaseds,
            urls,
            offset_position,
            **kwargs,
        ):
            """Lines, bands and combs: every path in the figure's pixels, one record per run of
            one style (the base class would ask for one path at a time, with a graphics context
            each)."""
            if len(all_transforms) or (len(offsets) and np.any(np.asarray(offsets) != 0)):
                return super().draw_path_collection(
                    gc,
                    master_transform,
                    paths,
                    all_transforms,
                    offsets,
                    offset_trans,
                    facecolors,
                    edgecolors,
                    linewidths,
                    linestyles,
                    antialiaseds,
                    urls,
                    offset_position,
                    **kwargs,
                )
            alpha = gc.get_alpha() if gc.get_forced_alpha() else None
            rect = gc.get_clip_rectangle()
            clip = None if rect is None else self._clip_css(rect)
            box = self._clip_box(gc)
            styles = {}
            batch = []
            nf, ne, nw, ns = len(facecolors), len(edgecolors), len(linewidths), len(linestyles)
            for i, path in enumerate(paths):
                face = tuple(facecolors[i % nf]) if nf else None
                edge = tuple(edgecolors[i % ne]) if ne else None
                lw = float(linewidths[i % nw]) if nw else 0.0
                ls = linestyles[i % ns] if ns else (0, None)
                key = (face, edge, lw, repr(ls))
                style = styles.get(key)
                if style is None:
                    style = {}
                    f = _colour(face, alpha) if face is not None else None
                    if f:
                        style["f"] = f
                    e = _colour(edge, alpha) if edge is not None and lw > 0 else None
                    if e:
                        style["s"] = e
                        style["w"] = round(float(self.points_to_pixels(lw)), 2)
                        offset, dashes = ls
                        if dashes is not None and len(dashes):
                            style["d"] = [
                                round(float(self.points_to_pixels(v)), 2) for v in dashes
                            ]
                            if offset:
                                style["do"] = round(float(self.points_to_pixels(offset)), 2)
                    if clip is not None:
                        style["c"] = clip
                    styles[key] = style
                if "f" not in style and "s" not in style:
                    continue
                v = path.vertices
                if path.codes is None and len(v) >= 2 and np.isfinite(v).all():
                    # a plain polyline (a grid line, a comb tooth, a level): batched below
                    if batch and batch[0] is not style:
                        self._flush(batch, master_transform)
                    if not batch:
                        batch[:] = [style]
                    batch.append(v)
                    continue
                self._flush(batch, master_transform)
                p = path.cleaned(
                    transform=master_transform,
                    remove_nans=True,
                    curves=False,
                    clip=None if "f" in style else box,
                )
                codes = np.asarray(p.codes, dtype=np.uint8)
                keep = codes != 0
                if not keep.any():
                    continue
                verts = p.vertices[keep]
                verts = np.column_stack([verts[:, 0], self.height - verts[:, 1]])
                self._append_path(style, verts, codes[keep])
            self._flush(batch, master_transform)

        def _flush(self, batch, transform):
            """Record the polylines gathered in ``batch`` (``[style, vertices, ...]``) as one
            path, transformed at once."""
            if not batch:
                return
            style, lines = batch[0], batch[1:]
            batch.clear()
            verts = transform.transform(np.vstack(lines))
            codes = np.full(len(verts), 2, dtype=np.uint8)
            codes[np.cumsum([0] + [len(v) for v in lines[:-1]])] = 1
            if "f" in style:
                ends = np.cumsum([len(v) for v in lines]) - 1
                codes[ends] = 79
            verts = np.column_stack([verts[:, 0], self.height - verts[:, 1]])
            self._append_path(style, verts, codes)

        def draw_markers(self, gc, marker_path, marker_trans, path, trans, rgbFace=None):
            style = self._style(gc, rgbFace)
            if "f" not in style and "s" not in style:
                return
            m = marker_path.cleaned(transform=marker_trans, remove_nans=True, curves=False)
            codes = np.asarray(m.codes, dtype=np.uint8)
            keep = codes != 0
            mverts, mcodes = m.vertices[keep], codes[keep]
            pos = trans.transform(np.asarray(path.vertices, dtype=float).reshape(-1, 2))
            pos = pos[np.all(np.isfinite(pos), axis=1)]
            if not len(pos) or not len(mcodes):
                return
            mo, mn = self._add(np.column_stack([mverts[:, 0], -mverts[:, 1]]), mcodes)
            po, pn = self._add(
                np.column_stack([pos[:, 0], self.height - pos[:, 1]]), np.zeros(len(pos))
            )
            self.items.append({"t": "m", "mo": mo, "mn": mn, "o": po, "n": pn, **style})
            self._last_key = None

        def draw_text(self, gc, x, y, s, prop, angle, ismath=False, mtext=None):
            colour = _colour(gc.get_rgb())
            if not s or colour is None:
                return
            size = float(self.points_to_pixels(prop.get_size_in_points()))
            self.items.append(
                {
                    "t": "x",
                    "x": round(float(x), 1),
                    "y": round(self.height - float(y), 1),
                    "s": str(s),
                    "z": round(size, 1),
                    "f": colour,
                    "a": round(float(angle), 1),
                }
            )
            self._last_key = None

        # -- layers: one artist's records, kept while the artist does not change ---------------
        def begin_layer(self):
            """Start recording one artist (its records are not merged with the previous ones)."""
            self._last_key = None
            return len(self.items), len(self._verts), self._count

        def end_layer(self, mark):
            """The records since ``mark`` (from :meth:`begin_layer`), offsets relative to the
            layer's first vertex: ``(items, vertex arrays, code arrays, vertex count)``."""
            i0, a0, c0 = mark
            self._last_key = None
            items = [_rebase(item, -c0) for item in self.items[i0:]]
            return items, self._verts[a0:], self._codes[a0:], self._count - c0

        def replay_layer(self, layer):
            """Record a layer kept from an earlier scene again."""
            items, verts, codes, count = layer
            self._last_key = None
            self.items.extend(_rebase(item, self._count) for item in items)
            self._verts.extend(verts)
            self._codes.extend(codes)
            self._count += count

        def arrays(self):
            if not self._verts:
                return np.zeros((0, 2), np.float32), np.zeros(0, np.uint8)
            return np.vstack(self._verts), np.concatenate(self._codes)

    return SceneRenderer


def _rebase(item, shift):
    """A copy of a record with its vertex offsets moved by ``shift``."""
    out = dict(item)
    if "o" in out:
        out["o"] += shift
    if "mo" in out:
        out["mo"] += shift
    return out


_RENDERER = None


class LayerCache:
    """The records of each artist of a figure, kept from one scene to the next while the artist
    does not change, so that a frame in which one handle moves records only what moved.

    An artist's layer is recorded again when the artist has been changed since (any property
    change of a matplotlib artist marks it *stale*; the cache hooks the artist's stale callback)
    or when what places it on the canvas has changed: the figure's size and resolution, and for
    an artist of axes their box, view limits and scales. ``hits`` and ``misses`` count the layers
    replayed and recorded.
    """

    def __init__(self):
        self.layers = {}  # id(artist) -> (placement key, layer)
        self.dirty = set()  # ids of the artists changed since their layer was recorded
        self.hooked = {}  # id(artist) -> artist (kept alive: the ids stay unique)
        self.hits = 0
        self.misses = 0

    def clear(self):
        """Forget every layer (the next scene records the whole figure)."""
        self.layers.clear()

    def hook(self, artist):
        """Route the drawing of ``artist`` through the cache (once per artist)."""
        key = id(artist)
        if key in self.hooked:
            return
        self.hooked[key] = artist
        cache = self
        draw = type(artist).draw

        def cached_draw(renderer, *args, **kwargs):
            if getattr(renderer, "layer_cache", None) is not cache or args or kwargs:
                return draw(artist, renderer, *args, **kwargs)
            cache.draw(artist, draw, renderer)

        artist.draw = cached_draw
        previous = artist.stale_callback

        def stale_callback(a, value, _previous=previous):
            cache.dirty.add(key)
            if _previous is not None:
                _previous(a, value)

        artist.stale_callback = stale_callback
        self.dirty.add(key)

    @staticmethod
    def placement(artist):
        """What places ``artist`` on the canvas besides its own properties."""
        fig = artist.get_figure(root=True) if hasattr(artist, "get_figure") else artist.figure
        parts = [] if fig is None else [tuple(fig.bbox.bounds), fig.dpi]
        ax = artist.axes
        if ax is not None:
            parts += [
                tuple(ax.bbox.bounds),
                tuple(ax.viewLim.bounds),
                ax.get_xscale(),
                ax.get_yscale(),
            ]
        parts.append(bool(artist.get_visible()))
        return tuple(parts)

    def draw(self, artist, draw, renderer):
        key = id(artist)
        place = self.placement(artist)
        kept = self.layers.get(key)
        if kept is not None and key not in self.dirty and kept[0] == place:
            self.hits += 1
            renderer.replay_layer(kept[1])
            return
        self.misses += 1
        mark = renderer.begin_layer()
        draw(artist, renderer)
        # after the draw: what an artist sets while drawing (a scatter its marker sizes for the
        # resolution) is part of what was recorded
        self.dirty.discard(key)
        self.layers[key] = (place, renderer.end_layer(mark))


def _hook_figure(figure, cache):
    """Hook every artist drawn directly by the figure or by one of its axes."""
    for child in figure.get_children():
        if child in figure.axes:
            for a in child.get_children():
                cache.hook(a)
        else:
            cache.hook(child)


def record_scene(figure, cache=None):
    """The figure's drawing calls: ``(items, verts, codes)`` (see the module's docstring).

    ``cache``: a :class:`LayerCache` kept with the figure; the artists that have not changed since
    the previous scene are then replayed from it rather than drawn again.
    """
    from matplotlib.figure import Figure

    if not isinstance(figure, Figure):
        raise TypeError(f"record_scene needs a matplotlib Figure; got {type(figure).__name__}.")
    if cache is not None and not isinstance(cache, LayerCache):
        raise TypeError(f"cache must be a LayerCache or None; got {type(cache).__name__}.")
    global _RENDERER
    if _RENDERER is None:
        _RENDERER = _renderer_class()
    width, height = figure.bbox.width, figure.bbox.height
    renderer = _RENDERER(width, height, figure.dpi)
    renderer.layer_cache = cache
    if cache is not None:
        _hook_figure(figure, cache)
    figure.draw(renderer)
    verts, codes = renderer.arrays()
    return renderer.items, verts, codes


_CANVAS_CLASS = None


def scene_canvas_class():
    """The explorers' canvas widget class (made once, on first use: it imports anywidget)."""
    global _CANVAS_CLASS
    if _CANVAS_CLASS is not None:
        return _CANVAS_CLASS
    import anywidget
    import traitlets
    from matplotlib.backend_bases import FigureCanvasBase, MouseEvent
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.backends.backend_webagg_core import TimerTornado

    class SceneCanvas(anywidget.AnyWidget, FigureCanvasAgg):
        """A figure canvas that is also a widget: its frames are vector scenes drawn by the page.

        ``draw()`` records the figure and sends the scene; ``draw_idle()`` does the same (a scene
        costs the kernel about a millisecond). ``rasterize()`` paints the figure with Agg, for
        tests that look at pixels. ``frames_sent`` and ``last_frame_bytes`` count what went to the
        page. Pointer and keyboard messages from the page become matplotlib mouse events and calls
        of ``on_key`` (set by the explorer).
        """

        _esm = STATIC / "explorer.js"
        _css = STATIC / "explorer.css"
        scene = traitlets.Unicode("").tag(sync=True)
        verts = traitlets.Bytes(b"").tag(sync=True)
        codes = traitlets.Bytes(b"").tag(sync=True)

        _timer_cls = TimerTornado

        def __init__(self, figure, **kwargs):
            anywidget.AnyWidget.__init__(self, **kwargs)
            FigureCanvasAgg.__init__(self, figure)
            self.on_key = None
            self._request = None  # the kind of page message being answered
            self._deferred = None  # the newest move not handled yet
            self.handles = None  # a function returning the handles (see Explorer.describe)
            self.frames_sent = 0
            self.last_frame_bytes = 0
            self._force_full = False
            self._answered = False
            self.layers = LayerCache()  # the artists' records, kept while they do not change
            self.on_msg(self._on_page_message)

        # -- frames ----------------------------------------------------------------------------
        def draw(self, *args, **kwargs):
            items, verts, codes = record_scene(self.figure, self.layers)
            width, height = self.figure.bbox.width, self.figure.bbox.height
            handles = self.handles() if self.handles is not None else []
            head = json.dumps(
                {
                    "w": round(width),
                    "h": round(height),
                    "items": items,
                    "handles": [
                        [
                            h["name"],
                            h["index"],
                            round(h["x"], 2),
                            round(h["y"], 2),
                            h["horizontal"],
                        ]
                        for h in handles
                    ],
                    "n": self.frames_sent + 1,
                    "a": self._request,
                },
                separators=(",", ":"),
            )
            vb, cb = verts.astype(np.float32).tobytes(), codes.tobytes()
            with self.hold_sync():
                self.scene = head
                self.verts = vb
                self.codes = cb
            self.frames_sent += 1
            self.last_frame_bytes = len(head.encode()) + len(vb) + len(cb)
            self._answered = True
            self._force_full = False

        def draw_idle(self, *args, **kwargs):
            self.draw()

        def rasterize(self):
            """The figure painted by Agg: an RGBA array (height, width, 4)."""
            FigureCanvasAgg.draw(self)
            return np.asarray(self.get_renderer().buffer_rgba())

        # -- messages from the page ------------------------------------------------------------
        def _mouse(self, name, content, button):
            height = self.figure.bbox.height
            ratio = float(self.device_pixel_ratio or 1.0)
            x = float(content.get("x", 0.0)) * ratio
            y = height - float(content.get("y", 0.0)) * ratio
            event = MouseEvent(name, self, x, y, button=button)
            self.callbacks.process(name, event)

        def _on_page_message(self, _widget, content, _buffers):
            if not isinstance(content, dict):
                return
            kind = content.get("type")
            if kind == "move":
                loop = _running_loop()
                if loop is not None:
                    # handled once the kernel has answered this message (see defer_move)
                    if defer_move(self, content):
                        loop.call_soon(self._deferred_move)
                    return
            elif self._deferred is not None:
                self._deferred_move()  # a move still waiting comes first
            self._handle(kind, content)

        def _deferred_move(self):
            content, self._deferred = self._deferred, None
            if content is not None:
                self._handle("move", content)

        def _handle(self, kind, content):
            self._answered = False
            self._request = kind if kind in ANSWERED else None
            try:
                self._handle_page_message(kind, content)
            except (TypeError, ValueError):  # a malformed message: answered, otherwise ignored
                pass
            finally:
                self._request = None
            if kind in ANSWERED and not self._answered:
                self.send({"type": "ack", "of": kind})

        def _handle_page_message(self, kind, content):
            if kind == "down":
                self._mouse("button_press_event", content, 1)
            elif kind == "move":
                self._mouse("motion_notify_event", content, None)
            elif kind == "up":
                self._mouse("button_release_event", content, 1)
            elif kind == "key" and self.on_key is not None:
                self.on_key(
                    str(content.get("name", "")),
                    int(content.get("index", -1)),
                    int(content.get("dx", 0)),
                    int(content.get("dy", 0)),
                    bool(content.get("big", False)),
                )

        def close(self):
            anywidget.AnyWidget.close(self)

    # FigureCanvasBase defines these too; the widget's own must win
    SceneCanvas._repr_mimebundle_ = anywidget.AnyWidget._repr_mimebundle_
    assert issubclass(SceneCanvas, FigureCanvasBase)
    _CANVAS_CLASS = SceneCanvas
    return SceneCanvas


def geometry_axes(ax):
    """Axes of a construction: no axis, ticks or text (equal scaling comes from limits
    proportional to the axes' box, see Explorer._set_view)."""
    ax.set_axis_off()


def new_scene_canvas(figsize):
    """A matplotlib figure on a :class:`SceneCanvas`, outside pyplot's registry."""
    from matplotlib.figure import Figure

    try:
        w, h = (float(v) for v in figsize)
    except (TypeError, ValueError):
        raise TypeError(
            f"figsize must be two numbers (width, height in inches); got {figsize!r}."
        ) from None
    if not (0 < w <= 50 and 0 < h <= 50):
        raise ValueError(f"figsize must be two numbers in (0, 50] inches; got {figsize!r}.")
    fig = Figure(figsize=(w, h), dpi=100)
    canvas = scene_canvas_class()(fig)
    return fig, canvas
