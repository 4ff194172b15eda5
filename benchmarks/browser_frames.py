"""Frame rates of the explorers in Chromium + JupyterLab, with the course's JupyterLab configuration
(``tools/configure_lab.py``) and with JupyterLab's defaults.

    .venv/bin/python benchmarks/browser_frames.py [--pages demo,04_derivatives_and_continuity] [--reps 2]

For each page (``demo`` is ``tests/data/explorers_demo.ipynb`` with all nine explorers, the others are
chapter notebooks) and each explorer on it: Play for 3 s, then ``--reps`` drags of 2 s in which the page
moves the mouse once per display frame, back and forth at 120-150 px/s with snapping off, both as
``tests/test_browser.py`` measures them (canvas images per second; ``DRAG_SWEEPS=1`` in the
environment gives the slow one-way drag of 15 px/s, which measures how often the pointer reaches a
new pixel rather than the explorer). The two configurations run one after the other on fresh
JupyterLab servers; the table gives both and their medians. Needs Chromium (``tools/ensure_system_packages.py`` installs it).
"""

from __future__ import annotations

import argparse
import pathlib
import statistics
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))

import browser_support as B  # noqa: E402
import test_browser as T  # noqa: E402


def measure(pages, reps, lab_defaults):
    from playwright.sync_api import sync_playwright

    chromium = B.find_chromium()
    if chromium is None:
        raise SystemExit("browser_frames: no Chromium; run tools/ensure_system_packages.py (as root) first")
    root, work = pathlib.Path(tempfile.mkdtemp()), pathlib.Path(tempfile.mkdtemp())
    lab = B.JupyterLab(root, work, lab_defaults=lab_defaults)
    lab.paths = B.copy_notebooks(root, B.chapter_notebooks())
    unknown = [p for p in pages if p not in lab.paths]
    if unknown:
        raise SystemExit(f"browser_frames: unknown pages {unknown}; choose from {sorted(lab.paths)}")
    rows = []
    lab.start()
    pw = sync_playwright().start()
    browser = pw.chromium.launch(executable_path=chromium, args=B.CHROMIUM_ARGS)
    try:
        context = browser.new_context(viewport=T.VIEWPORT, device_scale_factor=1)
        context.add_init_script(B.FRAME_COUNTER)
        page = context.new_page()
        page.set_default_timeout(90_000)
        for name in pages:
            session = T.NotebookSession(page, lab, lab.paths[name])
            session.check_executed()
            for explorer in session.explorers:
                canvas = session.canvas(explorer)
                canvas.scroll_into_view_if_needed()
                B.settle(canvas)
                play = T._play(session, explorer)
                drags = []
                for k in range(reps):
                    B.settle(canvas)
                    handle, dx, dy = T._handle_to_drag(session, explorer)
                    sign = 1 if k % 2 == 0 else -1  # there and back
                    drags.append(T._drag_rate(session, explorer, handle, sign * dx, sign * dy)[0])
                rows.append((name, explorer["kind"], play, statistics.median(drags)))
                print(f"  {'defaults' if lab_defaults else 'course':8s} {name[:30]:30s} {explorer['kind']:12s} "
                      f"play {play:5.1f}  drag {' '.join(f'{d:5.1f}' for d in drags)}", flush=True)
        context.close()
    finally:
        browser.close()
        pw.stop()
        lab.stop()
    return rows


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--pages", default="demo", help="comma-separated: demo and/or chapter names (default demo)")
    ap.add_argument("--reps", type=int, default=2, help="drags per explorer (default 2)")
    args = ap.parse_args(argv)
    if args.reps < 1:
        ap.error(f"--reps must be at least 1; got {args.reps}")
    pages = [p.strip() for p in args.pages.split(",") if p.strip()]
    course = measure(pages, args.reps, lab_defaults=False)
    default = measure(pages, args.reps, lab_defaults=True)
    print(f"\n{'page, explorer':44s} {'course config':>22s} {'JupyterLab defaults':>22s}")
    print(f"{'':44s} {'play':>10s} {'drag':>11s} {'play':>10s} {'drag':>11s}")
    for (name, kind, p1, d1), (_n, _k, p2, d2) in zip(course, default):
        print(f"{(name[:30] + ', ' + kind):44s} {p1:10.1f} {d1:11.1f} {p2:10.1f} {d2:11.1f}")
    med = [statistics.median(col) for col in zip(*[(r[2], r[3], s[2], s[3]) for r, s in zip(course, default)])]
    print(f"{'median':44s} {med[0]:10.1f} {med[1]:11.1f} {med[2]:10.1f} {med[3]:11.1f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
