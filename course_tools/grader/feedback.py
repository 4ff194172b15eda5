"""Feedback pages for students: the graded notebook without its hidden tests."""

from __future__ import annotations

import copy
import pathlib
import re

import nbformat

from .common import HIDDEN_BEGIN, Submission, source_of
from .discover import NotebookInfo
from .state import WORKER as _WORKER


def _feedback_exporter_class(html_exporter):
    """nbgrader's feedback exporter, faster for a batch of the same notebook.

    Highlighted code and rendered Markdown are cached across submissions (most cells are the
    course's own and identical), and the accessibility pass of ``HTMLExporter`` over the whole page
    (alternative texts, tab stops: one BeautifulSoup parse of a large page) is left out. Should
    nbconvert's internals differ, the ordinary ``HTMLExporter`` path is used.
    """
    from jinja2 import pass_context
    from nbconvert.exporters import TemplateExporter
    from nbconvert.filters.highlight import Highlight2HTML
    from nbconvert.filters.widgetsdatatypefilter import WidgetsDataTypeFilter

    class FeedbackExporter(html_exporter):
        _highlighted: dict = {}
        _markdown: dict = {}

        @pass_context
        def markdown2html(self, context, source):
            if context.get("cell", {}).get("attachments"):
                return super().markdown2html(context, source)
            if source not in self._markdown:
                self._markdown[source] = super().markdown2html(context, source)
            return self._markdown[source]

        def from_notebook_node(self, nb, resources=None, **kw):
            langinfo = nb.metadata.get("language_info", {})
            plain = Highlight2HTML(
                pygments_lexer=langinfo.get("pygments_lexer", langinfo.get("name")), parent=self
            )

            def highlight(source, language=None, metadata=None):
                key = (source, language, (metadata or {}).get("magics_language"))
                if key not in self._highlighted:
                    self._highlighted[key] = plain(source, language, metadata)
                return self._highlighted[key]

            try:
                resources = self._init_resources(resources)
                self.register_filter("highlight_code", highlight)
                self.register_filter(
                    "filter_data_type",
                    WidgetsDataTypeFilter(
                        notebook_metadata=self._nb_metadata, parent=self, resources=resources
                    ),
                )
            except (AttributeError, TypeError):
                return super().from_notebook_node(nb, resources, **kw)
            return TemplateExporter.from_notebook_node(self, nb, resources, **kw)

    return FeedbackExporter


def feedback_exporter():
    """The exporter of the feedback pages, built once per process (with its templates loaded).

    Built in the batch's parent before its workers are forked, it is shared by all of them.
    """
    exporter = _WORKER.get("exporter")
    if exporter is None:
        import nbgrader
        from nbconvert.exporters import HTMLExporter
        from traitlets.config import Config

        base = pathlib.Path(nbgrader.__file__).parent / "server_extensions" / "formgrader"
        c = Config()
        c.HTMLExporter.template_name = "feedback"
        # the notebook is validated once, after the last of the exporter's preprocessors (not
        # after each of them)
        c.HTMLExporter.optimistic_validation = True
        c.HTMLExporter.extra_template_basedirs = [str(base / "templates")]
        c.HTMLExporter.extra_template_paths = [
            str(base / "static" / "node_modules" / "bootstrap" / "dist" / "css")
        ]
        exporter = _feedback_exporter_class(HTMLExporter)(config=c)
        # the first page loads and compiles the templates
        empty = nbformat.v4.new_notebook()
        res = {"nbgrader": {"notebook": "-", "score": 0, "max_score": 0, "late_penalty": 0}}
        exporter.from_notebook_node(empty, resources=res)
        _WORKER["exporter"] = exporter
    return exporter


def write_feedback(
    nb, info: NotebookInfo, sub: Submission, resources: dict, score: float, out: pathlib.Path
):
    """Feedback HTML (nbgrader's feedback template) of the notebook without its hidden tests."""
    redacted = nbformat.from_dict(
        redact_hidden_tests(
            nb, [source_of(c) for c in info.source["cells"] if HIDDEN_BEGIN in source_of(c)]
        )
    )
    exporter = feedback_exporter()
    res = {
        "nbgrader": {
            "notebook": f"{sub.assignment}/{sub.notebook}",
            "score": score,
            "max_score": info.max_score,
            "late_penalty": 0,
        }
    }
    html, _ = exporter.from_notebook_node(redacted, resources=res)
    path = out / "feedback" / sub.student / sub.assignment / f"{sub.notebook}.html"
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(html, encoding="utf-8")
    return path


_HIDDEN_BEGIN = "### BEGIN HIDDEN TESTS"
_HIDDEN_REGION = re.compile(r"### BEGIN HIDDEN TESTS(.*?)### END HIDDEN TESTS", re.S)


def redact_hidden_tests(nb, hidden_sources=()):
    """The student's feedback copy of a graded notebook (a new dict; ``nb`` is not changed).

    Every cell whose source contains ``### BEGIN HIDDEN TESTS`` keeps its points and score but its
    source becomes ``# hidden test`` and its outputs one line, ``hidden test passed`` or
    ``hidden test failed``. In every other output, the lines of the hidden test regions (from the
    notebook and from ``hidden_sources``) that appear nowhere else in the notebook's sources are
    replaced by ``[hidden test line]``, so a student cell that printed the kernel's history shows
    nothing of them.

    Parameters
    ----------
    nb : dict
        A notebook (nbformat 4 JSON structure) after grading.
    hidden_sources : iterable of str
        Extra hidden-test sources to redact.

    Returns
    -------
    dict

    Raises
    ------
    TypeError
        If ``nb`` has no list of cells.

    >>> src = "### BEGIN HIDDEN TESTS\\nassert f(2) == 4\\n### END HIDDEN TESTS"
    >>> error = {"output_type": "error", "ename": "AssertionError", "evalue": "",
    ...          "traceback": ["assert f(2) == 4"]}
    >>> cell = {"cell_type": "code", "source": src, "outputs": [error],
    ...         "metadata": {"nbgrader": {"grade": True, "points": 2}}}
    >>> out = redact_hidden_tests({"cells": [cell]})["cells"][0]
    >>> out["source"], out["outputs"][0]["text"]
    ('# hidden test', 'hidden test failed\\n')
    """

    cells = nb.get("cells") if isinstance(nb, dict) else None
    if not isinstance(cells, list):
        raise TypeError(
            f"nb must be a notebook dict with a list of cells; got {type(nb).__name__}."
        )
    hidden_sources = list(hidden_sources) if not isinstance(hidden_sources, str) else None
    if hidden_sources is None or not all(isinstance(h, str) for h in hidden_sources):
        raise TypeError("hidden_sources must be an iterable of source strings.")
    new = copy.deepcopy(nb)
    public = "\n".join(_HIDDEN_REGION.sub("", _source(c)) for c in cells)
    secrets = set()
    for src in hidden_sources + [_source(c) for c in cells if _HIDDEN_BEGIN in _source(c)]:
        for region in _HIDDEN_REGION.findall(src) or [src]:
            for line in region.splitlines():
                s = line.strip()
                if len(s) >= 8 and "HIDDEN TESTS" not in s and s not in public:
                    secrets.add(s)
    for cell in new["cells"]:
        if cell.get("cell_type") != "code":
            continue
        if _HIDDEN_BEGIN in _source(cell):
            failed = any(
                o.get("output_type") == "error"
                or (o.get("output_type") == "stream" and o.get("name") == "stderr")
                for o in cell.get("outputs", [])
            )
            cell["source"] = "# hidden test"
            text = "hidden test failed\n" if failed else "hidden test passed\n"
            message = _course_message(cell.get("outputs", [])) if failed else None
            if message:
                text += message + "\n"
            cell["outputs"] = [{"output_type": "stream", "name": "stdout", "text": text}]
            continue
        if secrets:
            cell["outputs"] = [_redact(o, secrets) for o in cell.get("outputs", [])]
    return new


_TRIPWIRE_MESSAGE = re.compile(
    r"[\w.-]+-ex\d+ asks you to write this yourself: the course function [\w.]+ may not be "
    r"used in its answer \(allowed: (none|[\w.]+(, [\w.]+)*)\)"
)
GRADER_MESSAGES = {
    "NotRun": (
        "the kernel stopped before this cell (os._exit, exit() or a crash)",
        "the kernel did not respond to an interrupt and was stopped",
        "the submission's time budget was used up before this cell",
        "the submission's CPU budget was used up before this cell",
    ),
}


def _course_message(outputs) -> str | None:
    """The course's own message of a failed hidden test, if its error is one (else ``None``).

    Only messages the course itself writes are shown: the tripwire's (checked against its exact
    form) and the grader's reasons for not running a cell. Anything else the cell printed or raised
    may come from the student's code and is never shown.
    """
    for out in outputs:
        if out.get("output_type") != "error":
            continue
        ename, evalue = out.get("ename"), out.get("evalue")
        if not isinstance(evalue, str) or len(evalue) > 400:
            continue
        if ename == "ForbiddenCall" and _TRIPWIRE_MESSAGE.fullmatch(evalue):
            return evalue
        if evalue in GRADER_MESSAGES.get(ename, ()):
            return evalue
    return None


def _source(cell) -> str:
    src = cell.get("source", "")
    return "".join(src) if isinstance(src, list) else str(src)


_ANSI = re.compile(r"\x1b\[[0-9;]*[A-Za-z]")


def _redact(value, secrets):
    """Replace hidden-test lines in every string of an output (ANSI colours dropped where it
    hits)."""
    if isinstance(value, dict):
        return {k: _redact(v, secrets) for k, v in value.items()}
    if isinstance(value, list):
        return [_redact(v, secrets) for v in value]
    if isinstance(value, str):
        plain = _ANSI.sub("", value)
        hits = [s for s in secrets if s in plain]
        if not hits:
            return value
        for s in sorted(hits, key=len, reverse=True):
            plain = plain.replace(s, "[hidden test line]")
        return plain
    return value
