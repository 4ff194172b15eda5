#!/usr/bin/env python3
"""Run the course's test tiers one after the other, time each, and print a summary.

    python tools/run_tests.py                    # every tier (what `make test` runs)
    python tools/run_tests.py unit               # some tiers: unit, notebooks, grading, browser
    python tools/run_tests.py --quick            # the fast unit tests only (`make quick`)
    python tools/run_tests.py --chapter 05       # one chapter: notebook, exercises, explorers

The tiers:

* ``lint``: ``ruff check`` and ``ruff format --check`` over the repository (pyproject.toml);
* ``unit``: the unit tests, property tests and doctests of ``course_lib`` and the tests of the
  tools, on every core (pytest-xdist), less the tests marked ``browser``, ``grading`` or ``hub``;
* ``notebooks``: the chapter notebooks ``solutions/NN_topic/NN_topic.ipynb`` under nbval (stored
  outputs of ``# NBVAL_CHECK_OUTPUT`` cells compared), a notebook per worker;
* ``grading``: one batch of generated submissions graded in the bubblewrap sandbox, and a small
  class graded in shards;
* ``browser``: the explorers in JupyterLab and Chromium (one server, one browser);
* ``book``: the web edition built by ``tools/build_book.py`` and checked page by page in
  Chromium (``tests/test_book.py``; the build reuses its execution cache);
* ``hub``: a term on a real JupyterHub with local users, the nbgrader exchange and Chromium (as
  root; skipped elsewhere).

Every tier runs even when an earlier one fails; the exit status is 1 if any failed. The summary
gives each tier's time and the machine's load, and ends with one line ``N passed, N failed`` over
all tiers. ``--chapter`` restricts the notebook tier to that chapter, the unit tier to the tests of
its student notebook, the grading batch to it (``GRADING_CHAPTERS``) and the browser tier to its
page (``BROWSER_CHAPTERS``).
"""

from __future__ import annotations

import argparse
import os
import pathlib
import re
import resource
import shlex
import subprocess
import sys
import time

ROOT = pathlib.Path(__file__).resolve().parents[1]
TIERS = ("lint", "unit", "notebooks", "grading", "browser", "book", "hub")
NEEDS_SYSTEM_PACKAGES = ("grading", "browser", "book", "hub")  # bubblewrap, Chromium, Node
SYSTEM_PACKAGES_BOUND = 1800  # seconds to wait for apt-get, far above what a slow mirror takes
WORKERS = str(max(1, min(os.cpu_count() or 1, 4)))
SUMMARY = re.compile(r"(\d+) (passed|failed|errors?|skipped|deselected|xfailed|xpassed)")


def chapter_notebooks(root: pathlib.Path = ROOT, chapter: str | None = None) -> list[pathlib.Path]:
    """``solutions/NN_topic/NN_topic.ipynb`` (the chapter's own notebook, never a copy of it)."""
    found = sorted(
        p / f"{p.name}.ipynb"
        for p in (root / "solutions").glob("[0-9][0-9]_*")
        if (p / f"{p.name}.ipynb").is_file()
    )
    if chapter is not None:
        found = [p for p in found if p.stem == chapter or p.stem.split("_", 1)[0] == chapter]
    return found


def resolve_chapter(spec: str) -> str:
    """The chapter folder named by ``spec`` (``05`` or ``05_rational_bezier``)."""
    matches = chapter_notebooks(chapter=spec)
    if len(matches) != 1:
        names = ", ".join(p.stem for p in chapter_notebooks())
        raise SystemExit(
            f"run_tests: --chapter must name one chapter (its number or folder); got {spec!r}. "
            f"Chapters: {names}"
        )
    return matches[0].stem


def commands(tiers, quick=False, chapter=None):
    """``[(tier, argv, extra environment)]`` of the pytest runs."""
    py = [sys.executable, "-m", "pytest", "-p", "no:cacheprovider", "-q", "-ra"]
    out = []
    for tier in tiers:
        if tier == "lint":  # style first, so that a style error fails in a second
            ruff = f"{shlex.quote(sys.executable)} -m ruff"
            argv = ["sh", "-c", f"{ruff} check . && {ruff} format --check ."]
            out.append((tier, argv, {}))
        elif tier == "unit":
            marks = "not browser and not grading and not book and not hub"
            marks += " and not slow" if quick else ""
            argv = py + ["-n", WORKERS, "-m", marks]
            if chapter:
                argv += ["tests/test_student_notebooks.py", "-k", chapter]
            else:
                argv += ["tests", "course_lib"]
            out.append((tier, argv, {}))
        elif tier == "notebooks":
            nbs = [str(p.relative_to(ROOT)) for p in chapter_notebooks(chapter=chapter)]
            # kernels over local sockets (course_tools/pytest_local_kernels.py), and a start-up
            # bound far above what a loaded machine takes
            argv = py + [
                "-p",
                "course_tools.pytest_local_kernels",
                "-n",
                WORKERS,
                "--dist",
                "loadfile",
                "--nbval-lax",
                "--nbval-sanitize-with",
                "tools/nbval_sanitize.cfg",
                "--nbval-kernel-startup-timeout",
                "300",
                *nbs,
            ]
            out.append((tier, argv, {}))
        elif tier == "grading":
            env = {"GRADING_CHAPTERS": chapter} if chapter else {}
            files = ["tests/test_grading.py"] + ([] if chapter else ["tests/test_classroom.py"])
            out.append((tier, py + ["-m", "grading", *files], env))
        elif tier == "browser":
            env = {"BROWSER_CHAPTERS": chapter} if chapter else {}
            argv = py + ["-m", "browser", "tests/test_browser.py"]
            if chapter:
                argv += ["-k", "chapter_notebook_explorers or console or configuration"]
            out.append((tier, argv, env))
        elif tier == "book" and not chapter:  # the whole edition (no chapter of its own)
            out.append((tier, py + ["-m", "book", "tests/test_book.py"], {}))
        elif tier == "hub" and not chapter:  # a whole term on JupyterHub (no chapter of its own)
            out.append((tier, py + ["-m", "hub", "tests/test_classroom_hub.py"], {}))
    return out


def run(tier, argv, extra_env):
    """Run one tier, its output passed through; return (exit status, seconds, counts, CPU).

    CPU is the user and system time of the tier's processes that ended and were waited for
    (pytest, its workers, the kernels and graders they started), in seconds.
    """
    print(
        f"\n=== {tier}: {' '.join(a if ' ' not in a else repr(a) for a in argv[1:])}", flush=True
    )
    env = {**os.environ, **extra_env}
    # a run starts hundreds of Python processes (workers, kernels, graders): they keep the
    # bytecode of the course's modules and pytest's rewritten tests instead of compiling them anew
    env.pop("PYTHONDONTWRITEBYTECODE", None)
    start = time.monotonic()
    used = resource.getrusage(resource.RUSAGE_CHILDREN)
    proc = subprocess.Popen(
        argv, cwd=ROOT, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT
    )
    tail = b""
    # passed on as it comes (pytest's progress dots have no newline until a line is full)
    while True:
        chunk = os.read(proc.stdout.fileno(), 65536)
        if not chunk:
            break
        sys.stdout.buffer.write(chunk)
        sys.stdout.buffer.flush()
        tail = (tail + chunk)[-20000:]
    last = ""
    for line in tail.decode("utf-8", "replace").splitlines():
        if SUMMARY.search(line) and (" in " in line or line.startswith("=")):
            last = line
    status = proc.wait()
    counts = {
        kind.rstrip("s") if kind.startswith("error") else kind: int(n)
        for n, kind in SUMMARY.findall(last)
    }
    if status == 5 and not counts:  # pytest: nothing collected (e.g. a chapter without explorers)
        status = 0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - used.ru_utime) + (after.ru_stime - used.ru_stime)
    return status, time.monotonic() - start, counts, cpu


def wait_for_system_packages(status: pathlib.Path, bound: float = SYSTEM_PACKAGES_BOUND) -> int:
    """Wait for the background ``ensure_system_packages.py --status`` to finish; its exit status.

    Its log (``status`` with the suffix ``.log``) is printed when it is there. A status that never
    comes within ``bound`` seconds counts as a failure (1); the tiers then report what is missing.
    """
    start = time.monotonic()
    print(f"\n=== system packages: waiting for {status}", flush=True)
    while not status.exists():
        if time.monotonic() - start > bound:
            print(f"system packages: no status after {bound:.0f} s", flush=True)
            return 1
        time.sleep(0.5)
    log = status.with_suffix(".log")
    if log.exists():
        sys.stdout.write(log.read_text(encoding="utf-8", errors="replace"))
    code = int(status.read_text(encoding="utf-8").strip() or 1)
    print(
        f"system packages: done after {time.monotonic() - start:.1f} s of waiting, status {code}"
    )
    return code


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    ap.add_argument("tiers", nargs="*", help=f"tiers to run (default all: {', '.join(TIERS)})")
    ap.add_argument(
        "--quick", action="store_true", help="the unit tier without the tests marked slow"
    )
    ap.add_argument("--chapter", help="one chapter (number or folder name)")
    ap.add_argument(
        "--system-packages",
        type=pathlib.Path,
        metavar="STATUS",
        help="the status file of a background ensure_system_packages.py --status STATUS; "
        "waited for before the grading and browser tiers",
    )
    args = ap.parse_args(argv)
    unknown = [t for t in args.tiers if t not in TIERS]
    if unknown:
        ap.error(f"tiers must be among {', '.join(TIERS)}; got {unknown}")
    tiers = args.tiers or (["lint", "unit"] if args.quick else list(TIERS))
    chapter = resolve_chapter(args.chapter) if args.chapter else None
    rows, failed_tiers = [], []
    total = {"passed": 0, "failed": 0, "error": 0, "skipped": 0}
    wall = time.monotonic()
    waiting = args.system_packages
    for tier, cmd, env in commands(tiers, quick=args.quick, chapter=chapter):
        if waiting is not None and tier in NEEDS_SYSTEM_PACKAGES:
            wait_for_system_packages(waiting)
            waiting = None
        load = os.getloadavg()[0]
        status, seconds, counts, cpu = run(tier, cmd, env)
        rows.append((tier, status, seconds, counts, load, cpu))
        if status != 0:
            failed_tiers.append(tier)
        for key in total:
            total[key] += counts.get(key, 0)
    print(f"\n=== summary (load: 1-minute average when the tier started; {os.cpu_count()} cores)")
    for tier, status, seconds, counts, load, cpu in rows:
        detail = ", ".join(f"{n} {k}" for k, n in counts.items())
        print(
            f"  {tier:10s} {'ok' if status == 0 else 'FAILED':7s} {seconds:7.1f} s"
            f"   CPU {cpu:7.1f} s   load {load:4.2f}   {detail}"
        )
    print(f"  {'total':10s} {'':7s} {time.monotonic() - wall:7.1f} s")
    failed = total["failed"] + total["error"]
    if failed_tiers and not failed:
        failed = len(failed_tiers)  # a tier that failed without a failing test (e.g. collection)
    print(
        f"{total['passed']} passed, {failed} failed"
        + (f", {total['skipped']} skipped" if total["skipped"] else "")
    )
    return 1 if failed_tiers else 0


if __name__ == "__main__":
    sys.exit(main())
