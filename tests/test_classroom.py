"""The classroom tools without a hub: rubrics, the course folder, the one gradebook (auto grades
from the grader's notebooks, manual grades through nbgrader's API, re-grading, late submissions),
the table and the LMS exports, zip_collect of Moodle and Canvas downloads, and sharding."""

from __future__ import annotations

import csv
import datetime
import json
import os
import pathlib
import subprocess
import sys
import zipfile

import grading_support as S
import nbformat
import pytest

from course_tools.classroom import course, gradebook, lms, rubric, shard
from course_tools.classroom.late import FractionPerDay

ROOT = pathlib.Path(__file__).resolve().parents[1]
A = S.FIXTURE
WRITTEN = f"{A}-ex5-answer"


# rubrics


def test_every_written_answer_of_every_chapter_has_a_rubric():
    for name in S.chapter_names():
        nb = json.loads((S.SOLUTIONS / name / f"{name}.ipynb").read_text(encoding="utf-8"))
        answers = rubric.written_answers(nb)
        rubrics = rubric.assignment_rubrics(S.SOLUTIONS, name)  # checks points and grade ids
        assert set(rubrics) == set(answers), name


def test_student_notebooks_hold_no_rubric_text():
    texts = []
    for name in S.chapter_names():
        texts += rubric.rubric_texts(rubric.assignment_rubrics(S.SOLUTIONS, name))
    assert len(texts) > 30
    assert not list((ROOT / "notebooks").rglob("rubric.yaml"))
    for path in sorted((ROOT / "notebooks").glob("*/*.ipynb")):
        text = path.read_text(encoding="utf-8")
        leaked = [t for t in texts if t in text]
        assert not leaked, f"{path}: {leaked[:2]}"
        nb = json.loads(text)
        assert not [c for c in nb["cells"] if rubric.RUBRIC_TAG in c.get("metadata", {})]


def test_generated_releases_hold_no_rubric_file(tmp_path):
    """The release the generator (and the grader, which uses it) makes leaves rubric.yaml out."""
    from course_tools.notebooks import generate

    generate(S.FIXTURE_SOURCE, tmp_path / "release")
    assert (tmp_path / "release" / A / f"{A}.ipynb").is_file()
    assert not list((tmp_path / "release").rglob("rubric.yaml"))


def test_with_rubrics_puts_each_rubric_after_its_answer_once():
    nb = json.loads((S.FIXTURE_SOURCE / A / f"{A}.ipynb").read_text(encoding="utf-8"))
    rubrics = rubric.assignment_rubrics(S.FIXTURE_SOURCE, A)
    once = rubric.with_rubrics(nb, rubrics)
    twice = rubric.with_rubrics(once, rubrics)
    assert once == twice and len(once["cells"]) == len(nb["cells"]) + 1
    k = next(i for i, c in enumerate(once["cells"]) if rubric.RUBRIC_TAG in c["metadata"])
    assert once["cells"][k - 1]["metadata"]["nbgrader"]["grade_id"] == WRITTEN
    assert "nbgrader" not in once["cells"][k]["metadata"]
    assert all(t in once["cells"][k]["source"] for t in rubric.rubric_texts(rubrics))


@pytest.mark.parametrize(
    "text, message",
    [
        ("rubrics: []\n", "must map 'rubrics'"),
        ("rubrics:\n  x-answer: []\n", "non-empty list of criteria"),
        ("rubrics:\n  x-answer:\n    - criterion: ok\n      points: 0\n", "positive 'points'"),
        ("rubrics:\n  x-answer:\n    - points: 1\n", "non-empty 'criterion'"),
    ],
)
def test_bad_rubric_files_are_refused(tmp_path, text, message):
    path = tmp_path / "rubric.yaml"
    path.write_text(text, encoding="utf-8")
    with pytest.raises(ValueError, match=message):
        rubric.load_rubrics(path)


def test_rubric_points_must_match_the_answer(tmp_path):
    nb = json.loads((S.FIXTURE_SOURCE / A / f"{A}.ipynb").read_text(encoding="utf-8"))
    with pytest.raises(ValueError, match=r"add up to the answer's points \(2\).*adds up to 1"):
        rubric.check_rubrics({WRITTEN: [{"criterion": "x", "points": 1.0}]}, nb)
    with pytest.raises(ValueError, match="needs a rubric"):
        rubric.check_rubrics({}, nb)
    with pytest.raises(TypeError, match="must be a path"):
        rubric.load_rubrics(3)


# the course folder and the gradebook


def _nbgrader(folder, *args):
    path = f"{pathlib.Path(sys.executable).parent}{os.pathsep}{os.environ.get('PATH', '')}"
    env = {**os.environ, "PYTHONPATH": str(ROOT), "JUPYTER_CONFIG_PATH": "", "PATH": path}
    proc = subprocess.run(
        [sys.executable, "-m", "nbgrader", *args],
        cwd=folder,
        env=env,
        capture_output=True,
        text=True,
    )
    assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-2000:]
    return proc


@pytest.fixture(scope="module")
def course_dir(tmp_path_factory):
    folder = tmp_path_factory.mktemp("term") / "course"
    course.init_course(
        folder,
        source=S.FIXTURE_SOURCE,
        assignments=[A],
        course_id="cagd_test",
        exchange=str(folder.parent / "exchange"),
    )
    _nbgrader(folder, "generate_assignment", A)
    return folder


def test_init_course_refuses_bad_input(tmp_path):
    with pytest.raises(ValueError, match="outside the course repository"):
        course.init_course(ROOT / "somewhere")
    with pytest.raises(ValueError, match="course id must be"):
        course.init_course(tmp_path / "c", course_id="a+b")
    with pytest.raises(ValueError, match="absolute path"):
        course.init_course(tmp_path / "c", exchange="relative/exchange")
    with pytest.raises(ValueError, match="'nope' is not"):
        course.init_course(tmp_path / "c", source=S.FIXTURE_SOURCE, assignments=["nope"])


@pytest.mark.slow  # nbgrader makes a course folder (make test runs it; make quick does not)
def test_course_folder_keeps_the_rubric_out_of_the_release(course_dir):
    assert (course_dir / "source" / A / "rubric.yaml").is_file()
    assert not (course_dir / "release" / A / "rubric.yaml").exists()
    assert (course_dir / "gradebook.db").is_file()
    assert oct(course_dir.stat().st_mode & 0o777) == "0o700"
    cfg = course.load_course_config(course_dir)
    assert cfg.CourseDirectory.db_url == course.gradebook_url(course_dir)


def _graded(course_dir, failing=()) -> nbformat.NotebookNode:
    """A graded notebook as the grader leaves it: the release with the answers, each test cell
    with an output (an error for the grade ids in ``failing``)."""
    chapter = S.load_chapter(A, S.FIXTURE_SOURCE, course_dir / "release")
    answers = chapter.answers()
    answers[WRITTEN] = "Convex combinations stay in the hull."
    nb = nbformat.from_dict(chapter.answered(answers))
    for cell in nb.cells:
        meta = cell.metadata.get("nbgrader", {})
        if cell.cell_type == "code" and meta.get("grade"):
            cell.outputs = [
                nbformat.v4.new_output("error", ename="AssertionError", evalue="", traceback=[])
                if meta["grade_id"] in failing
                else nbformat.v4.new_output("stream", name="stdout", text="ok\n")
            ]
    return nb


def _submit(course_dir, student, when: datetime.datetime):
    folder = course_dir / "submitted" / student / A
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "timestamp.txt").write_text(when.strftime("%Y-%m-%d %H:%M:%S.%f UTC"))


@pytest.mark.slow  # nbgrader makes a course folder (make test runs it; make quick does not)
def test_gradebook_keeps_manual_grades_and_marks_late_work(course_dir, tmp_path):
    from nbgrader.api import Gradebook

    db = course.gradebook_url(course_dir)
    due = datetime.datetime(2030, 3, 1, 12, 0)
    with Gradebook(db) as gb:
        gb.update_or_create_assignment(A, duedate=due)
    chapter = S.load_chapter(A, S.FIXTURE_SOURCE, course_dir / "release")
    ex1 = next(e for e in chapter.exercises if e.key.endswith("ex1"))
    hidden = list(ex1.hidden)
    cfg = course.load_course_config(course_dir)
    _submit(course_dir, "ada", due - datetime.timedelta(hours=1))
    _submit(course_dir, "bob", due + datetime.timedelta(hours=30))  # two started days late
    for student, failing in (("ada", ()), ("bob", hidden)):
        nb = _graded(course_dir, failing)
        gradebook.record_submission(db, course_dir, student, A, A, nb, cfg)
    # the hand grades, as Formgrader sets them
    with Gradebook(db) as gb:
        gb.find_grade(WRITTEN, A, A, "ada").manual_score = 2.0
        gb.find_grade(WRITTEN, A, A, "bob").manual_score = 1.0
        gb.db.commit()
    # re-grading both keeps them
    for student, failing in (("ada", ()), ("bob", hidden)):
        gradebook.record_submission(
            db, course_dir, student, A, A, _graded(course_dir, failing), cfg
        )
    rows = {r["student"]: r for r in gradebook.table(db, cfg)}
    ada, bob = rows["ada"], rows["bob"]
    assert ada["auto"] == chapter.total and ada["manual"] == 2.0
    assert ada["status"] == "graded" and ada["penalty"] == 0 and ada["total"] == chapter.total + 2
    assert bob["auto"] == chapter.total - ex1.points + sum(ex1.visible.values())
    assert bob["manual"] == 1.0 and bob["status"] == "graded; late"
    assert bob["seconds_late"] == 30 * 3600
    assert bob["penalty"] == pytest.approx(0.2 * (bob["auto"] + 1.0))
    assert ada[f"{A}-ex5 manual"] == 2.0 and ada[f"{A}-ex1 auto"] == ex1.points
    path = gradebook.write_table(list(rows.values()), tmp_path / "grades.csv")
    table = {r["student"]: r for r in csv.DictReader(path.open())}
    assert table["ada"][f"{A}-ex5 manual"] == "2" and table["bob"]["status"] == "graded; late"
    assert float(table["bob"]["total"]) == pytest.approx(bob["total"])
    with Gradebook(db) as gb:  # nbgrader's own record of the penalty (from the re-grade) agrees
        assert gb.find_submission(A, "bob").late_submission_penalty == pytest.approx(
            bob["penalty"]
        )
    roster = [
        {"student_id": "ada", "lms_id": "101", "name": "Ada L", "email": "ada@example.org"},
        {"student_id": "bob", "lms_id": "102", "name": "Bob M", "email": "bob@example.org"},
    ]
    canvas = list(
        csv.reader(lms.canvas_csv(list(rows.values()), roster, tmp_path / "c.csv").open())
    )
    assert canvas[0] == ["Student", "ID", "SIS User ID", "SIS Login ID", "Section", A]
    assert canvas[1][0] == "Points Possible" and float(canvas[1][5]) == chapter.total + 2
    assert canvas[2][:2] == ["Ada L", "101"] and float(canvas[2][5]) == ada["total"]
    moodle = list(
        csv.reader(lms.moodle_csv(list(rows.values()), roster, tmp_path / "m.csv").open())
    )
    assert moodle[0] == ["Email address", "ID number", A]
    assert moodle[2][0] == "bob@example.org" and float(moodle[2][2]) == pytest.approx(bob["total"])


def test_late_penalty_rule():
    plugin = FractionPerDay(fraction_per_day=0.25, max_fraction=0.5)
    assert plugin.late_submission_penalty("s", 10.0, 0) == 0
    assert plugin.late_submission_penalty("s", 10.0, 1) == 2.5
    assert plugin.late_submission_penalty("s", 10.0, 86400 * 5) == 5.0
    with pytest.raises(ValueError, match=r"lie in \[0, 1\]"):
        FractionPerDay(fraction_per_day=2)
    with pytest.raises(ValueError, match="Seconds late"):
        plugin.late_submission_penalty("s", 1.0, -1)


@pytest.mark.slow  # nbgrader makes a course folder (make test runs it; make quick does not)
def test_record_submission_refuses_bad_input(course_dir):
    db = course.gradebook_url(course_dir)
    with pytest.raises(ValueError, match="plain name"):
        gradebook.record_submission(db, course_dir, "../x", A, A, _graded(course_dir))
    with pytest.raises(TypeError, match="NotebookNode"):
        gradebook.record_submission(db, course_dir, "ada", A, A, {"cells": []})
    with pytest.raises(ValueError, match="generate_assignment nope"):
        gradebook.record_submission(db, course_dir, "ada", "nope", "nope", _graded(course_dir))
    with pytest.raises(ValueError, match="SQLAlchemy URL"):
        gradebook.table("gradebook.db")


@pytest.mark.slow  # nbgrader makes a course folder (make test runs it; make quick does not)
def test_the_grader_grades_into_a_course_folder(tmp_path, monkeypatch):
    """``course-grade SUBMISSIONS --course DIR``: the course's source, an output folder in the
    course folder and the graded notebooks recorded in its gradebook (the sandbox is left out:
    the batch is replaced by one that returns what the grader writes)."""
    from course_tools.grader import cli

    folder = tmp_path / "course"
    course.init_course(folder, source=S.FIXTURE_SOURCE, assignments=[A], exchange="/nonexistent")
    _nbgrader(folder, "generate_assignment", A)
    chapter = S.load_chapter(A, S.FIXTURE_SOURCE, folder / "release")
    ex1 = next(e for e in chapter.exercises if e.key.endswith("ex1"))
    failing = next(iter(ex1.visible))
    submitted = folder / "submitted"
    for student in ("ada", "bob"):
        (submitted / student / A).mkdir(parents=True)
    calls = []

    def batch(submissions, out, *, sources, **kw):
        calls.append((pathlib.Path(submissions), pathlib.Path(out), sources))
        rows = []
        for student, fails in (("ada", ()), ("bob", (failing,))):
            path = pathlib.Path(out) / "autograded" / student / A / f"{A}.ipynb"
            path.parent.mkdir(parents=True, exist_ok=True)
            nbformat.write(_graded(folder, fails), path)
            rows.append(
                {"student": student, "assignment": A, "notebook": A, "status": "graded"}
                | {"autograded": str(path), "feedback": ""}
            )
        rows.append({"student": "cy", "assignment": A, "notebook": A, "status": "unreadable"})
        pathlib.Path(out, "grades.json").write_text(json.dumps(rows), encoding="utf-8")
        return rows

    monkeypatch.setattr(cli, "grade_batch", batch)
    assert cli.main([str(submitted), "--course", str(folder), "--quiet"]) == 0
    out = folder.resolve() / "grading" / "submitted"
    assert calls == [(submitted, out, [folder.resolve() / "source"])]
    rows = {r["student"]: r for r in gradebook.table(course.gradebook_url(folder))}
    assert rows["ada"]["auto"] == chapter.total
    assert rows["bob"]["auto"] == chapter.total - ex1.visible[failing]
    assert (folder / "autograded" / "ada" / A / f"{A}.ipynb").is_file()
    # --source and --out win over the course's; a folder that is not a course is refused
    assert cli.main([str(submitted), "--course", str(folder), "--out", str(tmp_path / "o")]) == 0
    assert calls[-1][1] == tmp_path / "o" and calls[-1][2] == [folder.resolve() / "source"]
    with pytest.raises(SystemExit):
        cli.main([str(submitted), "--course", str(tmp_path / "no-course")])
    assert course.source_dir(folder) == folder.resolve() / "source"
    with pytest.raises(TypeError, match="must be a path"):
        course.source_dir(3)


# LMS downloads


def test_download_names():
    assert lms.parse_download_name(
        "extracted/Ada Lovelace_4711_assignsubmission_file_fixture_bezier.ipynb"
    ) == {"lms": "moodle", "lms_id": "4711", "file_id": "fixture_bezier.ipynb", "late": False}
    assert lms.parse_download_name("x/Ada Lovelace_4711_assignsubmission_file/f.ipynb")["lms_id"]
    canvas = lms.parse_download_name("lovelaceada_LATE_1001_52_fixture_bezier-2.ipynb")
    assert canvas == {
        "lms": "canvas",
        "lms_id": "1001",
        "file_id": "fixture_bezier.ipynb",
        "late": True,
    }
    assert lms.parse_download_name("notes.txt") is None
    with pytest.raises(ValueError, match="non-empty string"):
        lms.parse_download_name("")


@pytest.mark.slow
@pytest.mark.parametrize("system", ["moodle", "canvas"])
def test_zip_collect_of_an_lms_download(course_dir, tmp_path, system):
    nb_text = (course_dir / "release" / A / f"{A}.ipynb").read_text(encoding="utf-8")
    roster = tmp_path / "roster.csv"
    roster.write_text("student_id,lms_id,name,email\nzed,9001,Zed Z,z@x\nyan,9002,Yan Y,y@x\n")
    names = {
        "moodle": [
            f"Zed Z_9001_assignsubmission_file_{A}.ipynb",
            f"Yan Y_9002_assignsubmission_file/{A}.ipynb",
        ],
        "canvas": [f"zedz_9001_311_{A}.ipynb", f"yany_LATE_9002_312_{A}-1.ipynb"],
    }[system]
    archive = course_dir / "downloaded" / A / "archive"
    archive.mkdir(parents=True, exist_ok=True)
    for old in archive.iterdir():
        old.unlink()
    with zipfile.ZipFile(archive / f"{system}.zip", "w") as z:
        for name in names:
            z.writestr(name, nb_text)
    _nbgrader(
        course_dir,
        "zip_collect",
        A,
        "--force",
        f"--LmsFileNameCollector.roster={roster}",
    )
    for student in ("zed", "yan"):
        path = course_dir / "submitted" / student / A / f"{A}.ipynb"
        assert path.read_text(encoding="utf-8") == nb_text, system


# sharding


def test_shards_partition_a_class():
    students = [f"s{i:03d}" for i in range(400)]
    shares = [[s for s in students if shard.shard_of(s, 3) == k] for k in range(3)]
    assert sorted(sum(shares, [])) == students and all(shares)
    assert shard.shard_of("ada", 7) == shard.shard_of("ada", 7)
    assert shard.parse_shard("2/3") == (2, 3)
    for bad in ("0/3", "4/3", "x", "1/0"):
        with pytest.raises(ValueError, match="K/N"):
            shard.parse_shard(bad)
    with pytest.raises(ValueError, match="integer >= 1"):
        shard.shard_of("ada", 0)


def _fake_shard(folder, k, n, students, rows_for=None):
    folder.mkdir(parents=True)
    rows = [
        {"student": s, "assignment": A, "notebook": A, "score": 1.0, "max_score": 1.0}
        | {"status": "graded", "flags": [], "message": "", "exercises": {}}
        for s in (rows_for if rows_for is not None else students)
    ]
    (folder / "grades.json").write_text(json.dumps(rows))
    shard.write_manifest(folder, A, (k, n), students)
    return folder


def test_merge_checks_the_shards(tmp_path):
    ok = [_fake_shard(tmp_path / f"s{k}", k, 3, [f"x{k}"]) for k in (1, 2, 3)]
    rows = shard.merge(ok, tmp_path / "merged")
    assert [r["student"] for r in rows] == ["x1", "x2", "x3"]
    assert (tmp_path / "merged" / "grades.csv").read_text().count("\n") == 4
    with pytest.raises(ValueError, match="every shard 1/3 .. 3/3 once, got 1/3, 2/3"):
        shard.merge(ok[:2], tmp_path / "m2")
    twice = _fake_shard(tmp_path / "t3", 3, 3, ["x1"])
    with pytest.raises(ValueError, match="x1 is in"):
        shard.merge([ok[0], ok[1], twice], tmp_path / "m3")
    lost = _fake_shard(tmp_path / "l3", 3, 3, ["x3"], rows_for=[])
    with pytest.raises(ValueError, match="none for x3"):
        shard.merge([ok[0], ok[1], lost], tmp_path / "m4")


def _sandbox_sees_this_checkout() -> bool:
    """The grader (a process started with this environment) binds the course_lib it imports into
    its sandbox: is it this checkout's?"""
    code = "import course_lib; print(course_lib.__file__)"
    env = {"PATH": os.environ.get("PATH", "")}
    if os.environ.get("PYTHONPATH"):
        env["PYTHONPATH"] = os.environ["PYTHONPATH"]
    proc = subprocess.run(
        [sys.executable, "-c", code],
        cwd="/",
        env=env,
        capture_output=True,
        text=True,
    )
    found = pathlib.Path(proc.stdout.strip() or "/").resolve().parent
    return proc.returncode == 0 and found == (ROOT / "course_lib").resolve()


# the sharded class: four students whose ids fall in each of three shards (one shard has two)
CLASS = ("st0", "st9", "st5", "st1")


@pytest.mark.grading
def test_sharded_grading_equals_unsharded(course_dir, tmp_path):
    """Three shards of a small class graded in the sandbox and merged give the unsharded rows."""
    from course_tools.classroom.__main__ import main
    from course_tools.classroom.shard import shard_of

    if not _sandbox_sees_this_checkout():
        pytest.skip(
            "the grader would import another checkout's course_lib (its sandbox binds that one)"
        )

    chapter = S.load_chapter(
        A, S.FIXTURE_SOURCE, course_dir / "release", S.FIXTURE_CASES / f"{A}.yaml"
    )
    folder = tmp_path / "course"
    course.init_course(folder, source=S.FIXTURE_SOURCE, assignments=[A], exchange="/nonexistent")
    _nbgrader(folder, "generate_assignment", A)
    answers = chapter.answers()
    wrong = dict(answers)
    wrong.update({k: v for k, v in list(chapter.wrong.items())[:1]})
    assert {shard_of(s, 3) for s in CLASS} == {0, 1, 2}
    for i, student in enumerate(CLASS):
        sub = folder / "submitted" / student / A
        sub.mkdir(parents=True)
        nb = chapter.answered(answers if i % 2 == 0 else wrong)
        (sub / f"{A}.ipynb").write_text(json.dumps(nb), encoding="utf-8")
    # the unsharded run, then the three shards (one after the other here; on a cluster at once)
    assert main(["grade", str(folder), A, "--workers", "2"]) == 0
    outs = [str(tmp_path / f"shard{k}") for k in (1, 2, 3)]
    for k, out in zip((1, 2, 3), outs):
        assert main(["grade", str(folder), A, "--shard", f"{k}/3", "--out", out]) == 0
    whole = json.loads((folder / "grading" / A / "grades.json").read_text())
    assert main(["merge", *outs, "--out", str(tmp_path / "merged")]) == 0
    merged = json.loads((tmp_path / "merged" / "grades.json").read_text())

    def key(rows):
        return sorted(
            (r["student"], r["score"], r["status"], json.dumps(r["exercises"], sort_keys=True))
            for r in rows
        )

    assert key(merged) == key(whole) and len(whole) == len(CLASS)
    wrong_id = next(iter(chapter.wrong))
    ex = next(e for e in chapter.exercises if e.answer_id == wrong_id)
    expected = {
        student: chapter.total - (0 if i % 2 == 0 else sum(ex.hidden.values()))
        for i, student in enumerate(CLASS)
    }
    assert {r["student"]: r["score"] for r in merged} == expected
    # and the merged rows are in the course's gradebook
    assert (
        main(["merge", *outs, "--out", str(tmp_path / "merged2"), "--course-dir", str(folder)])
        == 0
    )
    rows = {r["student"]: r for r in gradebook.table(course.gradebook_url(folder))}
    assert {s: r["auto"] for s, r in rows.items()} == expected


# the hub configuration (without a hub)


def _hub_config(monkeypatch, group: str):
    from traitlets.config import Config

    monkeypatch.setenv("COURSE_INSTRUCTORS", group)
    monkeypatch.setenv("COURSE_ID", "cagd_x")
    cfg = Config()
    namespace = {
        "get_config": lambda: cfg,
        "__file__": str(ROOT / "deploy/jupyterhub_config.d/course.py"),
    }
    exec(
        compile((ROOT / "deploy/jupyterhub_config.d/course.py").read_text(), "course.py", "exec"),
        namespace,
    )
    return cfg, namespace


def test_hub_configuration_gives_students_no_instructor_tools(monkeypatch):
    import grp as _grp
    import pwd as _pwd
    import types

    me = _pwd.getpwuid(os.getuid()).pw_name
    my_group = _grp.getgrgid(os.getgid()).gr_name
    cfg, ns = _hub_config(monkeypatch, my_group)
    assert cfg.Spawner.mem_limit == "2G" and cfg.Spawner.cpu_limit == 1.0
    assert ns["course_role"](me) == "instructor"
    assert ns["course_role"]("no-such-user-here") == "student"
    with pytest.raises(ValueError, match="non-empty string"):
        ns["course_role"]("")
    for name, role in ((me, "instructor"), ("no-such-user-here", "student")):
        spawner = types.SimpleNamespace(
            user=types.SimpleNamespace(name=name), environment={}, args=[]
        )
        cfg.Spawner.pre_spawn_hook(spawner)
        assert spawner.environment["COURSE_ROLE"] == role
        assert spawner.environment["COURSE_ID"] == "cagd_x"
        assert spawner.environment["JUPYTER_CONFIG_PATH"].endswith(f"deploy/jupyter/{role}")
        off = [a for a in spawner.args if "formgrader=False" in a]
        assert bool(off) == (role == "student")
    page = json.loads((ROOT / "deploy/jupyter/student/labconfig/page_config.json").read_text())
    assert page["disabledExtensions"]["@jupyter/nbgrader:formgrader"] is True
    assert "@jupyter/nbgrader:assignment-list" not in page["disabledExtensions"]


@pytest.mark.slow  # nbgrader makes a course folder (make test runs it; make quick does not)
def test_feedback_after_hand_grading_shows_no_rubric_or_hidden_test(course_dir):
    from nbgrader.api import Gradebook

    db = course.gradebook_url(course_dir)
    student = "cyd"
    chapter = S.load_chapter(A, S.FIXTURE_SOURCE, course_dir / "release")
    ex1 = next(e for e in chapter.exercises if e.key.endswith("ex1"))
    from course_tools.grader.cases import cell_source

    source = {S.grade_id(c): cell_source(c) for c in chapter.source["cells"] if S.grade_id(c)}
    nb = _graded(course_dir, failing=list(ex1.hidden))
    hidden_lines = []
    for cell in nb.cells:  # the hidden tests are back in a graded notebook
        gid = cell.metadata.get("nbgrader", {}).get("grade_id")
        if "### BEGIN HIDDEN TESTS" in source.get(gid, ""):
            cell.source = source[gid]
            hidden_lines += [ln.strip() for ln in source[gid].splitlines() if "assert" in ln]
    assert hidden_lines
    _submit(course_dir, student, datetime.datetime(2030, 1, 1))
    gradebook.record_submission(
        db, course_dir, student, A, A, nb, course.load_course_config(course_dir)
    )
    with Gradebook(db) as gb:
        gb.find_grade(WRITTEN, A, A, student).manual_score = 1.5
        gb.find_comment(WRITTEN, A, A, student).manual_comment = "the hull argument is missing"
        gb.db.commit()
    rubrics = rubric.assignment_rubrics(course_dir / "source", A)
    dest = course_dir / "autograded" / student / A
    dest.mkdir(parents=True, exist_ok=True)
    nbformat.write(nbformat.from_dict(rubric.with_rubrics(nb, rubrics)), dest / f"{A}.ipynb")
    _nbgrader(course_dir, "generate_feedback", A, "--student", student, "--force")
    html = (course_dir / "feedback" / student / A / f"{A}.html").read_text(encoding="utf-8")
    assert "the hull argument is missing" in html and "hidden test failed" in html
    assert not [t for t in rubric.rubric_texts(rubrics) if t in html]
    assert "BEGIN HIDDEN TESTS" not in html
    assert not [ln for ln in hidden_lines if ln in html], "a hidden test line in the feedback"


def test_hide_grader_only_refuses_a_non_notebook():
    from course_tools.classroom.feedback import hide_grader_only

    with pytest.raises(TypeError, match="list of cells"):
        hide_grader_only({"cells": []})
