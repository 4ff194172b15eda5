"""Grade a folder of submissions with nbgrader, each kernel in a bubblewrap sandbox.

    course-grade SUBMISSIONS                          # or: python tools/grade.py, make grade
    course-grade SUBMISSIONS --out grading --workers 2 --seed spring-exam

SUBMISSIONS is nbgrader's layout ``<dir>/<student_id>/<assignment>/<notebook>.ipynb`` (what
``nbgrader collect`` / ``nbgrader zip_collect`` produce under ``submitted/``), or a flat folder of
``<student_id>__<assignment>.ipynb`` files. Written to ``--out`` (default ``grading/``):
``grades.csv`` and ``grades.json`` (one row per submitted notebook, with the seed of the hidden
tests' random cases), ``feedback/`` (HTML without hidden tests, for students) and ``autograded/``
(the executed notebooks, for the instructor). See ``docs/grading.md``.

    course-grade ~/course/submitted --course ~/course   # grade into a course folder's gradebook

``--course DIR`` grades with the course folder's source and records the graded notebooks in its
gradebook (``course_tools.classroom``: auto scores and late penalties, hand grades kept), as
``python -m course_tools.classroom grade`` does; see ``docs/classroom.md``.
"""

from __future__ import annotations

import argparse
import concurrent.futures as cf
import dataclasses
import json
import logging
import multiprocessing
import os
import pathlib
import secrets
import shutil
import sys
import tempfile
import time

from .common import ROOT, STATUS_ERROR, Settings
from .discover import check_sources, discover, prepare_course, submitted_assignments
from .execute import base_row, grade_one, warm_up, worker_init
from .export import format_points, write_grades_csv
from .sandbox import check_sandbox, prepare_bytecode, prepare_matplotlib_cache

# =================================================================================================
# the batch


def grade_batch(
    submissions,
    out_dir,
    *,
    workers=None,
    settings: Settings | None = None,
    sources=None,
    workspace=None,
    progress=True,
    stream=None,
    overlay=None,
) -> list[dict]:
    """Grade every submission of a folder; write ``grades.csv``, feedback and autograded notebooks.

    ``sources`` lists the course source folders (default ``[solutions/]``); ``workspace`` is the
    grader's private folder (a fresh temporary one, removed afterwards, by default). Returns the
    rows (one per discovered notebook, in discovery order).
    """
    settings = settings or Settings()
    if not isinstance(settings, Settings):
        raise TypeError(f"settings must be a Settings; got {type(settings).__name__}.")
    if not settings.seed:
        settings = dataclasses.replace(settings, seed=secrets.token_hex(6))
    if overlay is not None and not pathlib.Path(overlay).is_dir():
        raise ValueError(f"overlay must be a folder of hidden tests; got {overlay!r}.")
    stream = stream or sys.stdout
    out = pathlib.Path(out_dir).resolve()
    out.mkdir(parents=True, exist_ok=True)
    sources = check_sources(sources or [ROOT / "solutions"])
    workers = max(1, int(workers or os.cpu_count() or 1))
    own_workspace = workspace is None
    workspace = pathlib.Path(workspace or tempfile.mkdtemp(prefix="course-grade-")).resolve()
    workspace.mkdir(parents=True, exist_ok=True)
    os.chmod(workspace, 0o700)
    t0 = time.perf_counter()
    try:
        logging.getLogger("traitlets").setLevel(logging.ERROR)
        prepare_bytecode()
        check_sandbox(workspace, settings)
        course = prepare_course(
            sources, workspace, overlay=overlay, assignments=submitted_assignments(submissions)
        )
        subs = discover(pathlib.Path(submissions), course)
        prepare_matplotlib_cache(workspace)
        if progress:
            print(
                f"grading {len(subs)} notebook(s) with {workers} worker(s), "
                f"{settings.timeout} s per cell, seed {settings.seed}",
                file=stream,
                flush=True,
            )
        rows = _run_pool(subs, workers, workspace, course, settings, out, progress, stream)
    finally:
        if own_workspace:
            shutil.rmtree(workspace, ignore_errors=True)
    write_grades_csv(rows, out / "grades.csv")
    (out / "grades.json").write_text(json.dumps(rows, indent=1, default=str), encoding="utf-8")
    if progress:
        elapsed = time.perf_counter() - t0
        print(
            f"graded {len(rows)} notebook(s) in {elapsed:.1f} s; grades: {out / 'grades.csv'}",
            file=stream,
            flush=True,
        )
    return rows


def _run_pool(subs, workers, workspace, course, settings, out, progress, stream) -> list[dict]:
    """Grade in a process pool; a crashed worker's submissions are retried once in a fresh pool."""
    results: dict[int, dict] = {}
    attempts = {i: 0 for i in range(len(subs))}
    pending = list(range(len(subs)))
    done = 0
    fork = "fork" in multiprocessing.get_all_start_methods()
    ctx = multiprocessing.get_context("fork" if fork else "spawn")
    if fork:
        warm_up(settings)
    while pending:
        todo, pending = pending, []
        with cf.ProcessPoolExecutor(
            max_workers=min(workers, len(todo)),
            mp_context=ctx,
            initializer=worker_init,
            initargs=(str(workspace), course, settings, str(out)),
        ) as pool:
            futures = {pool.submit(grade_one, subs[i]): i for i in todo}
            for fut in cf.as_completed(futures):
                i = futures[fut]
                try:
                    row = fut.result()
                except Exception as exc:  # noqa: BLE001 - the worker process itself failed
                    attempts[i] += 1
                    if attempts[i] < 2:
                        pending.append(i)
                        continue
                    info = course.get(subs[i].assignment, {}).get(subs[i].notebook)
                    row = base_row(subs[i], info)
                    row.update(
                        status=STATUS_ERROR,
                        message=f"grader process failed twice: {type(exc).__name__}: {exc}",
                    )
                results[i] = row
                done += 1
                if progress:
                    print(_progress_line(done, len(subs), row), file=stream, flush=True)
    return [results[i] for i in range(len(subs))]


def _progress_line(done: int, total: int, row: dict) -> str:
    width = len(str(total))
    score = (
        f"{format_points(row['score'])}/{format_points(row['max_score'])}"
        if row.get("score") is not None
        else "-"
    )
    text = (
        f"[{done:>{width}}/{total}] {row['student']}/{row['assignment']}/{row['notebook']}: "
        f"{score} "
        f"{row['status']} ({row.get('seconds', 0):.1f} s)"
    )
    if row.get("flags"):
        text += f" flags: {len(row['flags'])}"
    if row.get("message"):
        text += f" - {row['message']}"
    return text


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    ap.add_argument("submissions", type=pathlib.Path, help="folder of submissions")
    ap.add_argument(
        "--out",
        type=pathlib.Path,
        default=None,
        help="output folder (default grading/; with --course, DIR/grading/<SUBMISSIONS' name>)",
    )
    ap.add_argument(
        "--course",
        type=pathlib.Path,
        default=None,
        metavar="DIR",
        help="an instructor's course folder (python -m course_tools.classroom init): grade with "
        "its source and record the grades in its gradebook, as the classroom's grade command does",
    )
    ap.add_argument(
        "--workers", type=int, default=None, help="parallel workers (default: number of CPUs)"
    )
    ap.add_argument(
        "--timeout", type=int, default=30, help="seconds per student or test cell (default 30)"
    )
    ap.add_argument(
        "--course-timeout",
        type=int,
        default=180,
        help="seconds per cell of the course's own code (imports, worked examples; default 180)",
    )
    ap.add_argument(
        "--workspace",
        type=pathlib.Path,
        default=None,
        help="grader's private folder (kept afterwards); default: a temporary folder, removed",
    )
    ap.add_argument(
        "--output-limit", type=int, default=100_000, help="characters of output kept per cell"
    )
    ap.add_argument(
        "--source",
        type=pathlib.Path,
        action="append",
        default=None,
        help="course source folder, repeatable (default solutions/)",
    )
    ap.add_argument(
        "--overlay",
        type=pathlib.Path,
        default=None,
        help="folder <assignment>/<notebook>.ipynb of private hidden tests replacing the source's",
    )
    ap.add_argument(
        "--seed",
        default="",
        help="seed of the hidden tests' random cases (default: a fresh one, recorded in grades)",
    )
    ap.add_argument(
        "--budget", type=int, default=900, help="wall-clock seconds per submission (default 900)"
    )
    ap.add_argument(
        "--cpu-budget", type=int, default=600, help="CPU seconds per submission (default 600)"
    )
    ap.add_argument(
        "--tmp-size", type=int, default=64, help="MiB of the sandbox's /tmp (default 64)"
    )
    ap.add_argument(
        "--work-size", type=int, default=256, help="MiB of the working folder (default 256)"
    )
    ap.add_argument("--no-feedback", action="store_true", help="do not write feedback HTML")
    ap.add_argument(
        "--run-all-cells",
        action="store_true",
        help="also run the course cells that cannot affect a grade (slower; same scores)",
    )
    ap.add_argument("--quiet", action="store_true", help="no progress display")
    args = ap.parse_args(argv)
    if not args.submissions.is_dir():
        ap.error(f"SUBMISSIONS must be a folder; got {args.submissions}")
    settings = Settings(
        timeout=args.timeout,
        course_timeout=args.course_timeout,
        output_limit=args.output_limit,
        feedback=not args.no_feedback,
        run_all_cells=args.run_all_cells,
        seed=args.seed,
        budget=args.budget,
        cpu_budget=args.cpu_budget,
        tmp_size=args.tmp_size * 2**20,
        work_size=args.work_size * 2**20,
    )
    for name in ("timeout", "budget", "cpu_budget", "tmp_size", "work_size"):
        if getattr(args, name) <= 0:
            ap.error(
                f"--{name.replace('_', '-')} must be a positive number; got {getattr(args, name)}"
            )
    sources, out = args.source, args.out or ROOT / "grading"
    if args.course is not None:
        from course_tools.classroom import course as classroom
        from course_tools.classroom import gradebook

        try:
            sources = sources or [classroom.source_dir(args.course)]
        except ValueError as exc:
            ap.error(f"--course: {exc}")
        out = args.out or (
            args.course.expanduser().resolve() / "grading" / args.submissions.resolve().name
        )
    try:
        rows = grade_batch(
            args.submissions,
            out,
            workers=args.workers,
            settings=settings,
            sources=sources,
            workspace=args.workspace,
            progress=not args.quiet,
            overlay=args.overlay,
        )
    except ValueError as exc:
        ap.error(str(exc))
    if args.course is not None:
        try:
            result = gradebook.record_results(args.course, out)
        except ValueError as exc:
            print(f"grade: the grades were not recorded in {args.course}: {exc}", file=sys.stderr)
            return 2
        if not args.quiet:
            print(
                f"recorded {len(result['recorded'])} notebook(s) in the gradebook of {args.course}"
            )
    bad = [r for r in rows if r["status"] == STATUS_ERROR]
    return 1 if bad else 0
