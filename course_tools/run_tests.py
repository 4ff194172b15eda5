#!/usr/bin/env python3
"""Run the course's test tiers, one after the other or side by side; time each and summarize.

    python tools/run_tests.py                    # every tier, one after the other
    python tools/run_tests.py unit               # some tiers: unit, notebooks, grading, browser
    python tools/run_tests.py --quick            # the fast unit tests only (`make quick`)
    python tools/run_tests.py --chapter 05       # one chapter: notebook, exercises, explorers
    python tools/run_tests.py --jobs 3           # three tiers at a time (what `make test` runs)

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
gives each tier's time, its CPU time and the machine's load, and ends with one line
``N passed, N failed`` over all tiers. ``--jobs 3`` (what ``make test`` runs) runs three tiers at a
time, the longest first, each starting once what it needs is installed (``--system-packages``,
``--book-environment``); each tier's output is then kept in ``artifacts/tiers/<tier>.log`` and
printed whole when the tier ends. No tier's verdict depends on what runs beside it.

``--chapter`` restricts the notebook tier to that chapter, the unit tier to the tests of its
student notebook, the grading batch to it (``GRADING_CHAPTERS``) and the browser tier to its page
(``BROWSER_CHAPTERS``).
"""

from __future__ import annotations

import argparse
import os
import pathlib
import re
import shlex
import subprocess
import sys
import time

ROOT = pathlib.Path(__file__).resolve().parents[1]
TIERS = ("lint", "unit", "notebooks", "grading", "browser", "book", "hub")
NEEDS_SYSTEM_PACKAGES = ("grading", "browser", "book", "hub")  # bubblewrap, Chromium, Node
# side by side (--jobs 2 or more), a free place goes to the first of these that can start: the
# longest first, so that the short ones fill the end
PRIORITY = ("lint", "grading", "unit", "browser", "hub", "notebooks", "book")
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
    # the slowest tests of each tier are listed, so that a log shows where a tier's time goes
    py = [sys.executable, "-m", "pytest", "-p", "no:cacheprovider", "-q", "-ra", "--durations=12"]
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
            # quick: the property tests draw a fifth of their examples (tests/property_support.py)
            out.append((tier, argv, {"COURSE_QUICK": "1"} if quick else {}))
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
            # three workers, each its own JupyterLab and Chromium: the demo page, and the chapters
            # in two halves (tests/test_browser.py); the tier mostly waits, so they overlap
            argv = py + [
                "-n",
                "3",
                "--dist",
                "loadgroup",
                "-m",
                "browser",
                "tests/test_browser.py",
            ]
            if chapter:
                argv += ["-k", "chapter_notebook_explorers or console or configuration"]
            out.append((tier, argv, env))
        elif tier == "book" and not chapter:  # the whole edition (no chapter of its own)
            out.append((tier, py + ["-m", "book", "tests/test_book.py"], {}))
        elif tier == "hub" and not chapter:  # a whole term on JupyterHub (no chapter of its own)
            out.append((tier, py + ["-m", "hub", "tests/test_classroom_hub.py"], {}))
    return out


def _environment(extra_env) -> dict:
    env = {**os.environ, **extra_env}
    # a run starts hundreds of Python processes (workers, kernels, graders): they keep the
    # bytecode of the course's modules and pytest's rewritten tests instead of compiling them anew
    env.pop("PYTHONDONTWRITEBYTECODE", None)
    return env


def _header(tier, argv) -> str:
    return f"\n=== {tier}: {' '.join(a if ' ' not in a else repr(a) for a in argv[1:])}"


def _counts(tail: str) -> dict:
    """The counts of pytest's last summary line in ``tail`` (``{"passed": 3, "failed": 1}``)."""
    last = ""
    for line in tail.splitlines():
        if SUMMARY.search(line) and (" in " in line or line.startswith("=")):
            last = line
    return {
        kind.rstrip("s") if kind.startswith("error") else kind: int(n)
        for n, kind in SUMMARY.findall(last)
    }


def _result(status, counts, usage):
    if status == 5 and not counts:  # pytest: nothing collected (e.g. a chapter without explorers)
        status = 0
    return status, counts, usage.ru_utime + usage.ru_stime


def machine_cpu(stat: pathlib.Path = pathlib.Path("/proc/stat")):
    """``(busy, total)`` core-seconds the whole machine has spent since it started
    (``/proc/stat``), or ``None`` where there is no such file. Unlike a tier's CPU, this counts
    every process: the sandboxed kernels, the browsers, and whatever else runs on the machine."""
    try:
        fields = stat.read_text().splitlines()[0].split()
    except (OSError, IndexError):
        return None
    if not fields or fields[0] != "cpu":
        return None
    ticks = [int(f) for f in fields[1:9]]  # user nice system idle iowait irq softirq steal
    hz = os.sysconf("SC_CLK_TCK") if hasattr(os, "sysconf") else 100
    idle = ticks[3] + ticks[4]
    return (sum(ticks) - idle) / hz, sum(ticks) / hz


def _machine_line(before, after, cores) -> str:
    if before is None or after is None or after[1] <= before[1]:
        return "machine CPU: not measured (no /proc/stat)"
    busy, total = after[0] - before[0], after[1] - before[1]
    return (
        f"machine CPU: {busy:.0f} core-s busy of {total:.0f} ({busy / total:.0%} of {cores} "
        "cores; every process on the machine, the sandboxed kernels and browsers included)"
    )


def _wait(pid: int, block: bool = True):
    """``(exit status, resource usage)`` of the child ``pid`` once it ended, else ``None``.

    The usage is the child's own and that of every process it waited for (a tier's workers,
    kernels and graders), so that tiers running side by side are measured apart.
    """
    done, code, usage = os.wait4(pid, 0 if block else os.WNOHANG)
    if done == 0:
        return None
    return os.waitstatus_to_exitcode(code), usage


def run(tier, argv, extra_env):
    """Run one tier, its output passed through; return (exit status, seconds, counts, CPU).

    CPU is the user and system time of the tier's processes that ended and were waited for
    (pytest, its workers, the kernels and graders they started), in seconds.
    """
    print(_header(tier, argv), flush=True)
    start = time.monotonic()
    proc = subprocess.Popen(
        argv,
        cwd=ROOT,
        env=_environment(extra_env),
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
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
    proc.stdout.close()
    code, usage = _wait(proc.pid)
    proc.returncode = code
    status, counts, cpu = _result(code, _counts(tail.decode("utf-8", "replace")), usage)
    return status, time.monotonic() - start, counts, cpu


class Tier:
    """A tier started in the background, its output going to ``log``."""

    def __init__(self, tier, argv, extra_env, log: pathlib.Path):
        self.tier, self.argv, self.log = tier, argv, log
        log.parent.mkdir(parents=True, exist_ok=True)
        self.out = open(log, "wb")  # noqa: SIM115 - closed by finished()
        self.start = time.monotonic()
        self.load = os.getloadavg()[0]
        self.proc = subprocess.Popen(
            argv, cwd=ROOT, env=_environment(extra_env), stdout=self.out, stderr=subprocess.STDOUT
        )

    def finished(self):
        """``(exit status, seconds, counts, CPU)`` once the tier ended, else ``None``."""
        ended = _wait(self.proc.pid, block=False)
        if ended is None:
            return None
        code, usage = ended
        self.proc.returncode = code
        seconds = time.monotonic() - self.start
        self.out.close()
        text = self.log.read_bytes().decode("utf-8", "replace")
        status, counts, cpu = _result(code, _counts(text[-20000:]), usage)
        return status, seconds, counts, cpu


def wait_for_system_packages(status: pathlib.Path, bound: float = SYSTEM_PACKAGES_BOUND) -> int:
    """Wait for the background ``ensure_system_packages.py --status`` to finish; its exit status.

    Its log (``status`` with the suffix ``.log``) is printed when it is there. A status that never
    comes within ``bound`` seconds counts as a failure (1); the tiers then report what is missing.
    """
    start = time.monotonic()
    print(f"\n=== {status.stem}: waiting for {status}", flush=True)
    while not status.exists():
        if time.monotonic() - start > bound:
            print(f"{status.stem}: no status after {bound:.0f} s", flush=True)
            return 1
        time.sleep(0.5)
    return _report_status(status, time.monotonic() - start)


def _report_status(status: pathlib.Path, waited: float) -> int:
    log = status.with_suffix(".log")
    if log.exists():
        sys.stdout.write(log.read_text(encoding="utf-8", errors="replace"))
    text = status.read_text(encoding="utf-8").strip()
    code = int(text) if text.lstrip("-").isdigit() else 1
    print(f"{status.stem}: done after {waited:.1f} s of waiting, status {code}", flush=True)
    return code


def run_side_by_side(planned, jobs: int, waits: dict, logs: pathlib.Path, bound=None):
    """Run the tiers ``planned`` (``[(tier, argv, env)]``) with up to ``jobs`` at once.

    A tier starts when a place is free and every status file ``waits`` names for it exists (the
    background installs it needs); among the tiers that can start, the one that comes first in
    ``planned`` starts first. Each tier's output goes to ``logs/<tier>.log`` and is printed whole
    when the tier ends. Returns ``[(tier, status, seconds, counts, load, CPU)]`` in the order of
    ``planned``.
    """
    bound = SYSTEM_PACKAGES_BOUND if bound is None else bound
    pending, running, results = list(planned), [], {}
    begun = time.monotonic()
    seen = {}  # status file -> whether its arrival was reported
    while pending or running:
        for path in {p for tier, _a, _e in pending for p in waits.get(tier, ())}:
            if path not in seen and (path.exists() or time.monotonic() - begun > bound):
                if path.exists():
                    _report_status(path, time.monotonic() - begun)
                else:
                    print(f"{path.stem}: no status after {bound:.0f} s", flush=True)
                seen[path] = True
        free = jobs - len(running)
        for item in list(pending):
            if free <= 0:
                break
            tier, argv, env = item
            if all(p in seen for p in waits.get(tier, ())):
                pending.remove(item)
                running.append(Tier(tier, argv, env, logs / f"{tier}.log"))
                print(
                    f"--- {tier}: started ({running[-1].load:.2f} load, "
                    f"{', '.join(t.tier for t in running)} running)",
                    flush=True,
                )
                free -= 1
        for t in list(running):
            done = t.finished()
            if done is None:
                continue
            running.remove(t)
            status, seconds, counts, cpu = done
            results[t.tier] = (t.tier, status, seconds, counts, t.load, cpu)
            print(_header(t.tier, t.argv), flush=True)
            sys.stdout.write(t.log.read_bytes().decode("utf-8", "replace"))
            print(
                f"--- {t.tier}: {'ok' if status == 0 else 'FAILED'} in {seconds:.1f} s "
                f"(CPU {cpu:.1f} s)",
                flush=True,
            )
        time.sleep(0.2)
    return [results[tier] for tier, _a, _e in planned]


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
        f"waited for before the tiers that need it ({', '.join(NEEDS_SYSTEM_PACKAGES)})",
    )
    ap.add_argument(
        "--book-environment",
        type=pathlib.Path,
        metavar="STATUS",
        help="the status file of the background build of .venv-book (its exit status); waited "
        "for before the book tier",
    )
    ap.add_argument(
        "--jobs",
        type=int,
        default=1,
        metavar="N",
        help="tiers run side by side (default 1: one after the other, output as it comes; with "
        "more, each tier's output is printed whole when it ends and kept in artifacts/tiers/)",
    )
    args = ap.parse_args(argv)
    unknown = [t for t in args.tiers if t not in TIERS]
    if unknown:
        ap.error(f"tiers must be among {', '.join(TIERS)}; got {unknown}")
    if args.jobs < 1:
        ap.error(f"--jobs must be a whole number of at least 1; got {args.jobs}")
    tiers = args.tiers or (["lint", "unit"] if args.quick else list(TIERS))
    chapter = resolve_chapter(args.chapter) if args.chapter else None
    planned = commands(tiers, quick=args.quick, chapter=chapter)
    waits = {}
    for tier, _a, _e in planned:
        if args.system_packages is not None and tier in NEEDS_SYSTEM_PACKAGES:
            waits.setdefault(tier, []).append(args.system_packages)
        if args.book_environment is not None and tier == "book":
            waits.setdefault(tier, []).append(args.book_environment)
    wall, machine_before = time.monotonic(), machine_cpu()
    if args.jobs > 1:
        order = sorted(planned, key=lambda item: PRIORITY.index(item[0]))
        rows = run_side_by_side(order, args.jobs, waits, ROOT / "artifacts" / "tiers")
        rows.sort(key=lambda row: TIERS.index(row[0]))
    else:
        rows, reported = [], set()
        for tier, cmd, env in planned:
            for path in waits.get(tier, ()):
                if path not in reported:
                    wait_for_system_packages(path)
                    reported.add(path)
            load, before = os.getloadavg()[0], machine_cpu()
            status, seconds, counts, cpu = run(tier, cmd, env)
            print(f"--- {tier}: " + _machine_line(before, machine_cpu(), os.cpu_count()))
            rows.append((tier, status, seconds, counts, load, cpu))
    failed_tiers = [row[0] for row in rows if row[1] != 0]
    total = {"passed": 0, "failed": 0, "error": 0, "skipped": 0}
    for row in rows:
        for key in total:
            total[key] += row[3].get(key, 0)
    jobs = f"{args.jobs} tiers at once" if args.jobs > 1 else "one tier at a time"
    print(
        f"\n=== summary ({jobs}; load: 1-minute average when the tier started; "
        f"{os.cpu_count()} cores)"
    )
    for tier, status, seconds, counts, load, cpu in rows:
        detail = ", ".join(f"{n} {k}" for k, n in counts.items())
        print(
            f"  {tier:10s} {'ok' if status == 0 else 'FAILED':7s} {seconds:7.1f} s"
            f"   CPU {cpu:7.1f} s   load {load:4.2f}   {detail}"
        )
    print(f"  {'total':10s} {'':7s} {time.monotonic() - wall:7.1f} s")
    print("  " + _machine_line(machine_before, machine_cpu(), os.cpu_count()))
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
