"""Command line of the classroom tools (``python -m course_tools.classroom --help``)."""

from __future__ import annotations

import argparse
import json
import os
import pathlib
import subprocess
import sys

from . import course, gradebook, lms, rubric, shard

ROOT = course.ROOT


def grader_command() -> list[str]:
    """The sandboxed grader's command (``COURSE_GRADER`` overrides it, split on spaces)."""
    if os.environ.get("COURSE_GRADER"):
        return os.environ["COURSE_GRADER"].split()
    return [sys.executable, str(ROOT / "tools" / "grade.py")]


def run_grader(staged, out, source, workers=None, timeout=None) -> None:
    argv = grader_command() + [str(staged), "--out", str(out), "--source", str(source), "--quiet"]
    if workers:
        argv += ["--workers", str(workers)]
    if timeout:
        argv += ["--timeout", str(timeout)]
    result = pathlib.Path(out) / "grades.json"
    result.unlink(missing_ok=True)
    proc = subprocess.run(argv)
    if not result.is_file():
        raise SystemExit(f"the grader failed (exit {proc.returncode}): {' '.join(argv)}")


def cmd_init(a):
    folder = course.init_course(
        a.course_dir,
        source=a.source,
        assignments=a.assignment,
        course_id=a.course_id,
        exchange=a.exchange,
    )
    print(f"course folder {folder}; gradebook {course.gradebook_url(folder)}")


def cmd_grade(a):
    folder = pathlib.Path(a.course_dir).expanduser().resolve()
    cfg = course.load_course_config(folder)
    source = course.source_dir(folder, cfg)
    part = shard.parse_shard(a.shard) if a.shard else None
    tag = f"{a.assignment}" + (f"-shard-{part[0]}-of-{part[1]}" if part else "")
    out = pathlib.Path(a.out).resolve() if a.out else folder / "grading" / tag
    staged = out.with_name(out.name + ".input")
    students = shard.stage(folder / "submitted", a.assignment, staged, part)
    out.mkdir(parents=True, exist_ok=True)
    if students:
        run_grader(staged, out, source, a.workers, a.timeout)
    else:
        (out / "grades.json").write_text("[]", encoding="utf-8")
    if part:
        shard.write_manifest(out, a.assignment, part, students)
        print(f"shard {part[0]}/{part[1]}: {len(students)} student(s) graded into {out}")
        return
    result = gradebook.record_results(folder, out)
    print(f"graded {len(students)} student(s); recorded {len(result['recorded'])} notebook(s)")


def cmd_merge(a):
    rows = shard.merge(a.shards, a.out)
    print(f"merged {len(rows)} row(s) into {a.out}")
    if a.course_dir:
        result = gradebook.record_results(a.course_dir, a.out)
        print(f"recorded {len(result['recorded'])} notebook(s)")


def cmd_record(a):
    result = gradebook.record_results(a.course_dir, a.grading_dir)
    print(json.dumps(result, indent=1))


def cmd_export(a):
    folder = pathlib.Path(a.course_dir).expanduser().resolve()
    cfg = course.load_course_config(folder)
    db_url = cfg.CourseDirectory.get("db_url") or course.gradebook_url(folder)
    rows = gradebook.table(db_url, cfg)
    gradebook.write_table(rows, a.csv or folder / "grades.csv")
    if a.canvas or a.moodle:
        if not a.roster:
            raise SystemExit("--canvas and --moodle need --roster ROSTER.csv")
        roster = lms.read_roster(a.roster)
        if a.canvas:
            lms.canvas_csv(rows, roster, a.canvas)
        if a.moodle:
            lms.moodle_csv(rows, roster, a.moodle)
    print(f"{len(rows)} row(s) exported")


def cmd_rubric_view(a):
    import nbformat

    path = pathlib.Path(a.notebook).resolve()
    rubrics = rubric.assignment_rubrics(path.parent.parent, path.parent.name)
    nb = nbformat.read(path, as_version=4)
    out = pathlib.Path(a.out)
    if out.resolve() == path:
        raise SystemExit("the instructor's view must not replace its source notebook")
    nbformat.write(nbformat.from_dict(rubric.with_rubrics(nb, rubrics)), out)
    print(f"{len(rubrics)} rubric(s) placed beside the written answers in {out}")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m course_tools.classroom", description=__doc__)
    sub = ap.add_subparsers(dest="command", required=True)
    p = sub.add_parser("init", help="create a course folder (source, nbgrader_config.py)")
    p.add_argument("course_dir")
    p.add_argument("--source", help="folder of assignments (default: the course's solutions/)")
    p.add_argument("--assignment", action="append", help="assignment to copy (repeatable)")
    p.add_argument("--course-id", default=course.DEFAULT_COURSE_ID)
    p.add_argument("--exchange", default=course.DEFAULT_EXCHANGE)
    p.set_defaults(func=cmd_init)
    p = sub.add_parser(
        "grade", help="grade submitted/ with the sandboxed grader, record the grades"
    )
    p.add_argument("course_dir")
    p.add_argument("assignment")
    p.add_argument("--shard", help="K/N: grade only shard K of N (merge afterwards)")
    p.add_argument("--out", help="grading folder (default grading/<assignment>[-shard-K-of-N])")
    p.add_argument("--workers", type=int)
    p.add_argument("--timeout", type=int)
    p.set_defaults(func=cmd_grade)
    p = sub.add_parser("merge", help="join shards' grading folders (and record them)")
    p.add_argument("shards", nargs="+")
    p.add_argument("--out", required=True)
    p.add_argument("--course-dir", help="record the merged grades in this course's gradebook")
    p.set_defaults(func=cmd_merge)
    p = sub.add_parser("record", help="record a grading folder's results in the gradebook")
    p.add_argument("course_dir")
    p.add_argument("grading_dir")
    p.set_defaults(func=cmd_record)
    p = sub.add_parser("export", help="the grade table (CSV) and the LMS imports")
    p.add_argument("course_dir")
    p.add_argument("--csv", help="table path (default <course>/grades.csv)")
    p.add_argument("--roster", help="roster CSV (student_id,lms_id,name,email,...)")
    p.add_argument("--canvas", help="write Canvas's gradebook import here")
    p.add_argument("--moodle", help="write Moodle's grade import here")
    p.set_defaults(func=cmd_export)
    p = sub.add_parser("rubric-view", help="an instructor's copy of a notebook with its rubrics")
    p.add_argument("notebook")
    p.add_argument("out")
    p.set_defaults(func=cmd_rubric_view)
    a = ap.parse_args(argv)
    try:
        a.func(a)
    except (ValueError, TypeError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
