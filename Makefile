# Build and test pipeline of the book.  See README.md.
#
#   make book       set up, build the book (warnings are errors), print the page to open
#   make test       set up, build the book, run unit tests + notebooks (nbval) + browser check,
#                   on every core (TEST_JOBS=auto; TEST_JOBS=0 for one process)
#   make app        set up, serve the snake explorer app with Voila on 127.0.0.1:8866
#   make lab        set up, start JupyterLab on book/
#   make notebooks  set up, re-execute every book/*.ipynb in place (outputs + widget state)
#   make clean      remove _build/
#   make bench      benchmarks beside peer libraries, in their own venv (.venv-bench);
#                   writes book/_generated/benchmarks.{json,md}.  Not part of `make test`.
#                   `make bench BENCH_BOOK=1` also times a clean `make book` and `make test`.
#
# Set-up is incremental: the venv is (re)installed when requirements.txt,
# constraints.txt or lib/pyproject.toml change, the vendored JavaScript when
# package-lock.json or scripts/ change.

SHELL := /bin/bash
.SHELLFLAGS := -euo pipefail -c
.DEFAULT_GOAL := book

PYTHON3  ?= python3
VENV     := .venv
PY       := $(VENV)/bin/python
CHROMIUM := /usr/bin/chromium
# root (CI, these machines) runs apt-get directly; anyone else through sudo.
SUDO     := $(shell [ "$$(id -u)" -eq 0 ] || echo sudo)

VENV_STAMP   := $(VENV)/.installed
VENDOR_STAMP := _vendor/.installed
HTML_INDEX   := _build/html/index.html

# Extra flags for jupyter-book, e.g. `make book BOOK_FLAGS=--all` to re-read
# every page (an incremental build does not repeat warnings of unchanged pages).
BOOK_FLAGS ?=
# Extra flags for `make lab` (e.g. --no-browser); root needs --allow-root.
LAB_FLAGS  ?= $(if $(SUDO),,--allow-root)
NOTEBOOKS  := $(wildcard book/*.ipynb)

export PIP_DISABLE_PIP_VERSION_CHECK := 1

# Benchmarks: a separate venv, since geomstats 2.8 (a peer) needs numpy < 2.4.
BENCH_VENV  := .venv-bench
BENCH_PY    := $(BENCH_VENV)/bin/python
BENCH_STAMP := $(BENCH_VENV)/.installed
BENCH_BOOK  ?= 0
# Extra flags for tests/benchmarks/run.py, e.g. BENCH_FLAGS="--only se2 snake" or "--quick".
BENCH_FLAGS ?=

.PHONY: setup book book-stored test app lab notebooks clean bench

setup: $(VENV_STAMP) $(VENDOR_STAMP) $(CHROMIUM)

$(VENV_STAMP): requirements.txt constraints.txt lib/pyproject.toml
	[ -x $(PY) ] || $(PYTHON3) -m venv $(VENV)
	$(PY) -m pip install -r requirements.txt -c constraints.txt
	touch $@

$(VENDOR_STAMP): package.json package-lock.json scripts/vendor_js.py scripts/widgets-offline-setup.js
	npm ci --no-audit --no-fund
	$(PYTHON3) scripts/vendor_js.py
	touch $@

# Debian's Chromium for the browser check (Playwright must never download one).
$(CHROMIUM):
	$(SUDO) apt-get update
	DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y chromium chromium-driver

# `make book` executes every chapter afresh, as _config.yml asks (execute_notebooks: force),
# but on every core: before a build that reads every page (the first into _build/, the first
# after `make book-stored`, or BOOK_FLAGS=--all) jupyter-cache's local-parallel executor runs
# the chapters side by side (one process per core) into an emptied cache, and the build takes
# their outputs from it (a copy of _config.yml with execute_notebooks: cache). Sphinx's own
# parallel read (-j) cannot do this: jupyter-book's command line has no -j, and sphinx-proof's
# domain cannot merge parallel reads. The cache is emptied before every build, so no output
# is ever reused: a page that an incremental build re-reads is executed by the build itself,
# as before. A chapter that fails here is run again by the build, which reports its error.
BOOK_CONFIG   := _build/_config.executed.yml
BOOK_CACHE    := _build/.jupyter_cache
# present while _build/.doctrees holds the environment of a `make book` build
BOOK_ENV_MARK := _build/.make-book-environment

book: setup
	mkdir -p _build
	sed -e 's/^  execute_notebooks: force$$/  execute_notebooks: cache/' \
	    -e 's|^    book_pages: book/_ext$$|    book_pages: ../book/_ext|' _config.yml > $(BOOK_CONFIG)
	grep -q '^  execute_notebooks: cache$$' $(BOOK_CONFIG)
	grep -q '^    book_pages: ../book/_ext$$' $(BOOK_CONFIG)
	rm -rf $(BOOK_CACHE)
	if [ ! -e $(BOOK_ENV_MARK) ] || [[ " $(BOOK_FLAGS) " == *" --all "* ]]; then \
	    printf 'y\n' | $(VENV)/bin/jcache notebook -p $(BOOK_CACHE) add $(NOTEBOOKS) > /dev/null; \
	    $(VENV)/bin/jcache project -p $(BOOK_CACHE) execute --executor local-parallel --timeout 600; \
	fi
	touch $(BOOK_ENV_MARK)
	$(VENV)/bin/jupyter-book build . -W -n --keep-going --config $(BOOK_CONFIG) $(BOOK_FLAGS)
	@echo
	@echo "Open the book: $(abspath $(HTML_INDEX))"

# `make test` builds the book from the notebooks' stored outputs: nbval, in the same run,
# re-executes every chapter and fails if a stored output differs from what the code produces
# now, so the pages it checks are the pages `make book` would build, and each chapter is
# not executed twice more than needed. (`make book` itself executes every notebook.)
STORED_CONFIG := _build/_config.stored-outputs.yml

book-stored: setup
	mkdir -p _build
	rm -f $(BOOK_ENV_MARK)
	sed -e 's/^  execute_notebooks: force$$/  execute_notebooks: "off"/' \
	    -e 's|^    book_pages: book/_ext$$|    book_pages: ../book/_ext|' _config.yml > $(STORED_CONFIG)
	grep -q '^  execute_notebooks: "off"$$' $(STORED_CONFIG)
	grep -q '^    book_pages: ../book/_ext$$' $(STORED_CONFIG)
	$(VENV)/bin/jupyter-book build . -W -n --keep-going --config $(STORED_CONFIG) $(BOOK_FLAGS)

# One pytest run spread over the cores by pytest-xdist: -n $(TEST_JOBS) workers (auto: one per
# core; `make test TEST_JOBS=0` runs everything in this one process), --dist loadgroup with the
# work units of tests/conftest.py (each notebook's cells together in one kernel, every other test
# on its own). --durations lists the slowest tests at the end, to see where the time goes.
TEST_JOBS ?= auto

test: setup book-stored
	$(PY) -m pytest tests book lib/geomech lib/geomech_book --nbval --doctest-modules -p no:cacheprovider \
	    -n $(TEST_JOBS) --dist loadgroup --durations=25

# The standalone snake explorer (book/app/snake_explorer.ipynb) served by Voila on
# 127.0.0.1, with the app's own template (book/app/share: no CDN links).
APP_PORT ?= 8866

app: setup
	@echo "Snake explorer: http://127.0.0.1:$(APP_PORT)/ (Ctrl-C to stop)"
	JUPYTER_PATH=$(abspath book/app/share) $(VENV)/bin/voila book/app/snake_explorer.ipynb \
	    --no-browser --Voila.ip=127.0.0.1 --port=$(APP_PORT) --theme=light --template=geomech

lab: setup
	$(VENV)/bin/jupyter lab --notebook-dir=book --ip=127.0.0.1 $(LAB_FLAGS)

notebooks: setup
ifeq ($(NOTEBOOKS),)
	@echo "No notebooks in book/."
else
	$(VENV)/bin/jupyter nbconvert --to notebook --execute --inplace \
	    --ExecutePreprocessor.timeout=600 \
	    --ExecutePreprocessor.store_widget_state=True \
	    $(NOTEBOOKS)
endif

clean:
	rm -rf _build

# The book's requirements and constraints without their numpy pin, plus the peers and
# the bench environment's own pins (tests/benchmarks/constraints.txt).  OPENBLAS_CORETYPE / OPENBLAS_L2_SIZE (set on
# some of these machines for old OpenBLAS builds) slow a current numpy down: they are
# unset for the benchmark command only; the report records the BLAS kernel in use.
$(BENCH_STAMP): requirements.txt constraints.txt lib/pyproject.toml tests/benchmarks/requirements.txt tests/benchmarks/constraints.txt
	[ -x $(BENCH_PY) ] || $(PYTHON3) -m venv $(BENCH_VENV)
	grep -v '^numpy==' requirements.txt > $(BENCH_VENV)/requirements-book.txt
	grep -v '^numpy==' constraints.txt > $(BENCH_VENV)/constraints-book.txt
	$(BENCH_PY) -m pip install -r $(BENCH_VENV)/requirements-book.txt -r tests/benchmarks/requirements.txt \
	    -c $(BENCH_VENV)/constraints-book.txt -c tests/benchmarks/constraints.txt
	touch $@

# The page book/computational_notes.ipynb renders the JSON: it is re-executed in place so
# that its stored outputs (which nbval compares) match the new figures; commit both.
bench: $(BENCH_STAMP) $(if $(filter 1,$(BENCH_BOOK)),$(VENDOR_STAMP))
	env -u OPENBLAS_CORETYPE -u OPENBLAS_L2_SIZE MPLBACKEND=Agg GEOMSTATS_BACKEND=numpy \
	    $(BENCH_PY) tests/benchmarks/run.py $(if $(filter 1,$(BENCH_BOOK)),--book) $(BENCH_FLAGS)
	$(BENCH_VENV)/bin/jupyter nbconvert --to notebook --execute --inplace \
	    --ExecutePreprocessor.timeout=600 book/computational_notes.ipynb
