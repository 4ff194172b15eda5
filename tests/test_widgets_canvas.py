"""course_lib.widgets.canvas: the figure as a vector scene, and the page's pointer and keys."""

from __future__ import annotations

import json

import matplotlib

matplotlib.use("Agg")

import numpy as np
import pytest
from widget_support import MAKERS, close_all

from course_lib import plotting
from course_lib import widgets as W
from course_lib.widgets import canvas as C


@pytest.fixture(autouse=True)
def _close_explorers():
    yield
    close_all()


def scene_of(e):
    head = json.loads(e.canvas.scene)
    verts = np.frombuffer(e.canvas.verts, dtype=np.float32).reshape(-1, 2)
    codes = np.frombuffer(e.canvas.codes, dtype=np.uint8)
    return head, verts, codes


def sent(e, monkeypatch):
    out = []
    monkeypatch.setattr(e.canvas, "send", lambda content, buffers=None: out.append(content))
    return out


def page(e, **content):
    """A message from the page, as the widget's comm delivers it."""
    e.canvas._on_page_message(e.canvas, content, [])


@pytest.mark.parametrize("kind", list(MAKERS))
def test_every_explorer_sends_a_scene_of_its_figure(kind):
    e = MAKERS[kind]()
    e.canvas.draw()
    head, verts, codes = scene_of(e)
    w, h = e.fig.bbox.width, e.fig.bbox.height
    assert (head["w"], head["h"]) == (round(w), round(h))
    assert len(verts) == len(codes) > 10 and set(np.unique(codes)) <= {0, 1, 2, 79}
    assert all(item["t"] in ("p", "m", "x") for item in head["items"])
    for item in head["items"]:
        assert 0 <= item["o"] and item["o"] + item["n"] <= len(codes)
    # the curve's colour is in the scene, and most vertices are on the canvas
    blue = C._colour(matplotlib.colors.to_rgba(plotting.PALETTE["blue"]))
    assert any(item.get("s") == blue for item in head["items"])
    inside = (
        (verts[:, 0] >= -1) & (verts[:, 0] <= w + 1) & (verts[:, 1] >= -1) & (verts[:, 1] <= h + 1)
    )
    assert inside.mean() > 0.75
    # the handles are the explorer's, in CSS pixels
    handles = e.control_positions()
    assert [(n, i) for n, i, *_ in head["handles"]] == [(d["name"], d["index"]) for d in handles]
    for (_, _, x, y, horizontal), d in zip(head["handles"], handles):
        assert x == pytest.approx(d["x"], abs=0.01) and y == pytest.approx(d["y"], abs=0.01)
        assert horizontal == d["horizontal"]


def test_the_handle_is_a_vertex_of_the_scene():
    """The page moves the vertices at a dragged handle: the polygon's corner must be one."""
    e = W.casteljau_explorer()
    e.canvas.draw()
    head, verts, _codes = scene_of(e)
    _, _, x, y, _ = head["handles"][1]
    near = np.hypot(verts[:, 0] - x, verts[:, 1] - y) < 0.75
    assert near.sum() >= 2, "the polygon's vertex and the point's marker"


def test_consecutive_records_of_one_style_are_merged():
    e = W.casteljau_explorer()
    e.canvas.draw()
    head, _, _ = scene_of(e)
    styles = [json.dumps({k: v for k, v in i.items() if k not in "on"}) for i in head["items"]]
    assert all(a != b for a, b in zip(styles, styles[1:]) if '"t": "p"' in a)
    assert e.canvas.last_frame_bytes < 20_000


def test_a_frame_is_much_smaller_than_its_png():
    from course_lib.widgets.png import encode_png

    e = W.casteljau_explorer()
    e.canvas.draw()
    png = encode_png(np.ascontiguousarray(e.canvas.rasterize()))
    assert e.canvas.last_frame_bytes * 2 < len(png)


def test_page_pointer_messages_drag_a_point(monkeypatch):
    e = W.casteljau_explorer()
    e.update(snap=False)
    e.canvas.draw()
    out = sent(e, monkeypatch)
    h = [d for d in e.control_positions() if d["index"] == 2][0]
    frames = e.canvas.frames_sent
    page(e, type="down", x=h["x"], y=h["y"])
    assert e._drag is not None and e._animating
    page(e, type="move", x=h["x"] + 20, y=h["y"] - 10)
    assert e.canvas.frames_sent == frames + 1 and out == [], "a frame answers the move"
    page(e, type="up", x=h["x"] + 20, y=h["y"] - 10)
    assert e._drag is None
    moved = [d for d in e.control_positions() if d["index"] == 2][0]
    assert moved["data"][0] > h["data"][0] and moved["data"][1] > h["data"][1]


def test_a_move_that_draws_nothing_is_acknowledged(monkeypatch):
    e = W.casteljau_explorer()
    assert e.snap
    e.canvas.draw()
    out = sent(e, monkeypatch)
    h = e.control_positions()[1]
    page(e, type="down", x=h["x"], y=h["y"])
    frames = e.canvas.frames_sent
    page(e, type="move", x=h["x"] + 0.5, y=h["y"])  # on the same grid point
    assert e.canvas.frames_sent == frames and out == [{"type": "ack", "of": "move"}]
    page(e, type="up", x=h["x"] + 0.5, y=h["y"])


@pytest.mark.parametrize("kind", list(MAKERS))
def test_arrow_keys_move_the_selected_handle(kind, monkeypatch):
    e = MAKERS[kind]()
    e.canvas.draw()
    handles = e.control_positions()
    h = handles[1] if kind != "basis" else handles[len(handles) // 2]
    page(e, type="key", name=h["name"], index=h["index"], dx=1, dy=0)
    after = [
        d for d in e.control_positions() if (d["name"], d["index"]) == (h["name"], h["index"])
    ]
    assert after[0]["data"][0] > h["data"][0], f"{kind}: right arrow moves the handle right"
    others = [
        (d["name"], d["index"])
        for d, d0 in zip(e.control_positions(), handles)
        if d["data"] != d0["data"]
    ]
    assert others == [(h["name"], h["index"])]
    if not h["horizontal"]:
        page(e, type="key", name=h["name"], index=h["index"], dx=0, dy=1, big=True)
        up = [
            d for d in e.control_positions() if (d["name"], d["index"]) == (h["name"], h["index"])
        ]
        assert up[0]["data"][1] > h["data"][1], f"{kind}: Shift+up moves it up"
    assert e._drag is None and not e._animating


def test_a_key_for_an_unknown_handle_changes_nothing(monkeypatch):
    e = W.casteljau_explorer()
    out = sent(e, monkeypatch)
    P = e.points.copy()
    page(e, type="key", name="points", index=99, dx=1, dy=0)
    page(e, type="key", name="nope", index=0, dx=1, dy=0)
    page(e, type="nonsense")
    assert np.all(e.points == P) and out == [{"type": "ack", "of": "key"}] * 2


def test_the_front_end_ships_with_the_package():
    assert (C.STATIC / "explorer.js").is_file() and (C.STATIC / "explorer.css").is_file()
    js = (C.STATIC / "explorer.js").read_text()
    assert "export default" in js and "ArrowLeft" in js and '"Tab"' in js


def test_the_canvas_functions_check_their_input():
    with pytest.raises(TypeError, match="matplotlib Figure; got list"):
        C.record_scene([])
    with pytest.raises(TypeError, match="figsize must be two numbers"):
        C.new_scene_canvas("big")
    with pytest.raises(ValueError, match=r"in \(0, 50\] inches; got \(0, 3\)"):
        C.new_scene_canvas((0, 3))


def test_a_malformed_page_message_is_ignored(monkeypatch):
    e = W.casteljau_explorer()
    out = sent(e, monkeypatch)
    P = e.points.copy()
    page(e, type="key", name="points", index="one", dx=1, dy=0)
    page(e, type="down", x="left", y=3)
    assert np.all(e.points == P) and out == [{"type": "ack", "of": "key"}]


def drawn_pieces(items, verts, codes):
    """What a scene draws, independent of how records were merged: each subpath with its style,
    each marker with its positions, each text."""
    out = []
    for item in items:
        style = json.dumps({k: v for k, v in item.items() if k not in ("o", "n", "mo", "mn")})
        if item["t"] == "p":
            sub = []
            for k in range(item["o"], item["o"] + item["n"]):
                if codes[k] == 1 and sub:
                    out.append((style, tuple(sub)))
                    sub = []
                sub.append((int(codes[k]), *np.round(verts[k].astype(float), 3)))
            out.append((style, tuple(sub)))
        elif item["t"] == "m":
            marker = np.round(verts[item["mo"] : item["mo"] + item["mn"]].astype(float), 3)
            where = np.round(verts[item["o"] : item["o"] + item["n"]].astype(float), 3)
            out.append((style, marker.tobytes(), where.tobytes()))
        else:
            out.append(style)
    return out


@pytest.mark.parametrize("kind", list(MAKERS))
def test_a_scene_from_kept_layers_draws_what_a_fresh_one_draws(kind):
    """While a handle is dragged and Play runs, the unchanged artists are replayed from the layer
    cache; what the scene draws is the same as when the whole figure is recorded."""
    from matplotlib.backend_bases import MouseEvent

    e = MAKERS[kind]()
    if "snap" in e.state():
        e.update(snap=False)
    _name, ax, pts, horizontal = e._handles()[0]
    pts = np.asarray(pts, dtype=float)
    index = len(pts) // 2 if kind == "basis" else (1 if len(pts) > 2 else 0)
    x, y = ax.transData.transform(pts[index])

    def mouse(name, px, py):
        e.canvas.callbacks.process(name, MouseEvent(name, e.canvas, px, py, button=1))

    def same():
        kept = drawn_pieces(*C.record_scene(e.fig, e.canvas.layers))
        fresh = drawn_pieces(*C.record_scene(e.fig))
        return kept == fresh

    assert same()
    mouse("button_press_event", x, y)
    for k in range(6):
        mouse("motion_notify_event", x + 5 * k, y - (0 if horizontal else 4 * k))
        assert same(), f"dragged frame {k}"
    mouse("button_release_event", x, y)
    assert same()
    if "play" in e.controls:
        for f in (0.1, 0.5, 0.9):
            e._play_to(f)
            assert same(), f"played to {f}"
    assert e.canvas.layers.hits > e.canvas.layers.misses > 0


def test_a_changed_artist_or_view_is_recorded_again():
    e = W.casteljau_explorer()
    layers = e.canvas.layers
    C.record_scene(e.fig, layers)
    misses = layers.misses
    C.record_scene(e.fig, layers)
    assert layers.misses == misses, "nothing changed: every layer replayed"
    e.artists["polygon"].set_color("red")
    C.record_scene(e.fig, layers)
    assert layers.misses == misses + 1
    e.ax.set_xlim(-10, 10)
    C.record_scene(e.fig, layers)
    assert layers.misses > misses + 2, "new view limits place every artist of the axes anew"
    with pytest.raises(TypeError, match="cache must be a LayerCache or None; got dict"):
        C.record_scene(e.fig, {})


def test_moves_wait_for_the_kernel_to_be_idle_and_only_the_newest_is_drawn(monkeypatch):
    """In the kernel (an event loop runs) a move is handled after its message; moves that arrive
    before it is handled replace it, and any other message handles it first."""
    e = W.casteljau_explorer()
    e.update(snap=False)
    e.canvas.draw()
    scheduled = []

    class Loop:
        def call_soon(self, f):
            scheduled.append(f)

    monkeypatch.setattr(C, "_running_loop", lambda: Loop())
    h = e.control_positions()[1]
    page(e, type="down", x=h["x"], y=h["y"])
    frames = e.canvas.frames_sent
    for k in range(1, 4):
        page(e, type="move", x=h["x"] + 10 * k, y=h["y"])
    assert len(scheduled) == 1 and e.canvas.frames_sent == frames, "nothing drawn yet"
    scheduled.pop()()
    assert e.canvas.frames_sent == frames + 1, "one frame, of the newest position"
    moved = e.control_positions()[1]
    assert moved["x"] == pytest.approx(h["x"] + 30, abs=1.5)
    page(e, type="move", x=h["x"] + 40, y=h["y"])
    page(e, type="up", x=h["x"] + 40, y=h["y"])  # the waiting move is handled before the release
    assert e.control_positions()[1]["x"] == pytest.approx(h["x"] + 40, abs=1.5)
    assert e._drag is None
    with pytest.raises(ValueError, match="defer_move takes a move message from the page; got"):
        C.defer_move(e.canvas, {"type": "up"})
