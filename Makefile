# Two commands for a fresh Linux machine with Python 3 (no conda):
#   make lab    create .venv and open the course in JupyterLab
#   make test   create .venv and run every test (unit, doctests, notebooks, browser, grading)
PYTHON ?= python3
VENV   ?= .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.installed
PORT   ?= 8888

.PHONY: lab test quick notebooks check-notebooks grade benchmarks clean

$(STAMP): pyproject.toml tools/configure_lab.py
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -e ".[test]"
	$(PY) tools/configure_lab.py
	touch $(STAMP)

lab: $(STAMP)
	$(PY) tools/student_lab.py --port $(PORT)

# Unit tests, doctests, grading and browser tests first, then the chapter notebooks under nbval;
# both always run, and the target fails if either fails.
test: $(STAMP)
	$(PY) tools/ensure_system_packages.py
	status=0; \
	$(PY) -m pytest -p no:cacheprovider tests course_lib -q -ra || status=1; \
	$(PY) -m pytest -p no:cacheprovider --nbval-lax --nbval-sanitize-with tools/nbval_sanitize.cfg solutions -q -ra || status=1; \
	exit $$status

quick: $(STAMP)
	$(PY) -m pytest -p no:cacheprovider tests course_lib -q -m "not browser and not grading"

notebooks: $(STAMP)
	$(PY) tools/make_student_notebooks.py

check-notebooks: $(STAMP)
	$(PY) tools/make_student_notebooks.py --check

grade: $(STAMP)
	$(PY) tools/grade.py $(SUBMISSIONS)

benchmarks: $(STAMP)
	$(PY) benchmarks/evaluate.py
	$(PY) benchmarks/widget_frames.py
	$(PY) benchmarks/symbolic_timings.py
	$(PY) benchmarks/chapter_times.py
	$(PY) benchmarks/grading_throughput.py
	$(PY) tools/ensure_system_packages.py
	$(PY) benchmarks/browser_frames.py

clean:
	rm -rf $(VENV) .pytest_cache artifacts
