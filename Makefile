# Three commands for a fresh Linux machine with Python 3.11-3.13 (no conda):
#   make lab    create .venv and open the course in JupyterLab (your work goes to workspace/)
#   make test   create .venv and run every test tier (unit, notebooks, grading, browser)
#   make quick  the unit tests without the slow ones (notebook runs, servers)
#   make book   build the web edition into build/book/html (its tools in .venv-book)
# Both set-up commands install the exact versions of requirements/lock.txt (the tested set).
PYTHON ?= python3
VENV   ?= .venv
PY     := $(VENV)/bin/python
UV     := $(VENV)/bin/uv
STAMP  := $(VENV)/.installed
LOCK   := requirements/lock.txt
UV_VERSION := 0.13.15
PORT   ?= 8888

.PHONY: book lock-book lab test quick test-chapter notebooks check-notebooks grade benchmarks lock format lint clean

# the environment: uv installs the lock's exact versions (pip does it when uv cannot be had),
# compiled to bytecode at once, so that no process compiles them again where Python is told not
# to write bytecode (PYTHONDONTWRITEBYTECODE): hundreds of kernels and workers start in a run
$(STAMP): pyproject.toml $(LOCK) course_tools/lab_config.py
	$(PYTHON) -m venv $(VENV)
	if $(PY) -m pip install --quiet --disable-pip-version-check "uv==$(UV_VERSION)"; then \
	  $(UV) pip install --quiet --python $(PY) --no-deps --compile-bytecode -r $(LOCK) && \
	  $(UV) pip install --quiet --python $(PY) --no-deps -e . ; \
	else \
	  $(PY) -m pip install --quiet --no-deps -r $(LOCK) && \
	  $(PY) -m pip install --quiet --no-deps -e . ; \
	fi
	$(PY) tools/configure_lab.py
	touch $(STAMP)

# the web edition: Sphinx + MyST-NB in their own environment (requirements/book-lock.txt); the
# chapters are executed with the course's environment and cached in build/book/cache
BOOK_VENV  ?= .venv-book
BOOK_LOCK  := requirements/book-lock.txt
BOOK_STAMP := $(BOOK_VENV)/.installed

$(BOOK_STAMP): $(BOOK_LOCK) | $(STAMP)
	$(PYTHON) -m venv $(BOOK_VENV)
	if test -x $(UV); then \
	  $(UV) pip install --quiet --python $(BOOK_VENV)/bin/python -r $(BOOK_LOCK) ; \
	else \
	  $(BOOK_VENV)/bin/python -m pip install --quiet -r $(BOOK_LOCK) ; \
	fi
	touch $(BOOK_STAMP)

book: $(STAMP) $(BOOK_STAMP)
	$(PY) tools/build_book.py --sphinx $(BOOK_VENV)/bin/sphinx-build

lock-book: $(STAMP)
	$(UV) pip compile requirements/book.in --universal --python-version 3.11 --upgrade \
	  --quiet -o $(BOOK_LOCK)

lab: $(STAMP)
	$(PY) tools/student_lab.py --port $(PORT)

# every tier, each timed; all run even when one fails, and the target fails if any failed
# Chromium and bubblewrap are installed in the background while the environment is built and the
# first tiers run, and so is .venv-book (only the book tier needs it); run_tests.py starts each
# tier once what it needs is there, JOBS tiers at a time (the longest first; JOBS=1: one after
# the other, output as it comes)
SYSPKG  := artifacts/system-packages.status
BOOKENV := artifacts/book-environment.status
JOBS    ?= 3

test:
	@mkdir -p artifacts && rm -f $(SYSPKG) $(SYSPKG:.status=.log) $(BOOKENV) $(BOOKENV:.status=.log)
	$(PYTHON) tools/ensure_system_packages.py --status $(SYSPKG) > $(SYSPKG:.status=.log) 2>&1 &
	$(MAKE) --no-print-directory $(STAMP)
	{ $(MAKE) --no-print-directory $(BOOK_STAMP) > $(BOOKENV:.status=.log) 2>&1; \
	  echo $$? > $(BOOKENV).part; mv $(BOOKENV).part $(BOOKENV); } &
	$(PY) tools/run_tests.py --jobs $(JOBS) --system-packages $(SYSPKG) --book-environment $(BOOKENV)

quick: $(STAMP)
	$(PY) tools/run_tests.py --quick

# one chapter's notebook, student notebook, grading and explorers: make test-chapter CH=05
test-chapter:
	@test -n "$(CH)" || { echo "make test-chapter: give the chapter, e.g. make test-chapter CH=05"; exit 2; }
	@mkdir -p artifacts && rm -f $(SYSPKG) $(SYSPKG:.status=.log)
	$(PYTHON) tools/ensure_system_packages.py --status $(SYSPKG) > $(SYSPKG:.status=.log) 2>&1 &
	$(MAKE) --no-print-directory $(STAMP)
	$(PY) tools/run_tests.py --chapter $(CH) --system-packages $(SYSPKG)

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

# style: ruff formats and lints the code and the solution notebooks (pyproject: [tool.ruff]);
# the notebooks keep the course's canonical JSON, and notebooks/ is regenerated from solutions/
format: $(STAMP)
	$(VENV)/bin/ruff check --fix --quiet .
	$(VENV)/bin/ruff format --quiet .
	$(PY) tools/canonical_notebooks.py solutions tests/data
	$(PY) tools/make_student_notebooks.py

lint: $(STAMP)
	$(VENV)/bin/ruff check .
	$(VENV)/bin/ruff format --check .

# refresh the lock from pyproject.toml (newest releases that satisfy it), then run make test.
# Left out: rfc3987-syntax (and lark, which only it needs), an optional IRI checker of jsonschema
# whose import compiles its grammar, 2-8 s in every process that imports nbformat or Jupyter's
# servers; nothing of the course validates IRIs. The lock is complete, so it installs --no-deps.
LOCK_OPTIONS := --extra test --extra instructor --universal --python-version 3.11 \
  --no-emit-package rfc3987-syntax --no-emit-package lark

lock: $(STAMP)
	$(UV) pip compile pyproject.toml $(LOCK_OPTIONS) --upgrade --quiet -o $(LOCK)

clean:
	rm -rf $(VENV) $(BOOK_VENV) .pytest_cache artifacts build/book
