# AUVSIM — the two commands that matter: `make run` and `make test`.
PY ?= python3
# Python writes its bytecode caches (__pycache__, ignored by git) whatever the caller's environment says:
# with PYTHONDONTWRITEBYTECODE set, every process of the suite (each server, its workers' fork server,
# each CLI call, each pytest worker's collection and assertion rewriting) compiled the project's
# modules again, 0.7 s of CPU for each server's imports alone.
unexport PYTHONDONTWRITEBYTECODE
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: install run test lint typecheck browser postgres sdformat octave openapi bench container-test clean docs lock

LOCK := --quiet --generate-hashes --strip-extras --allow-unsafe --no-emit-index-url --no-emit-find-links

# The locked versions (requirements/test.txt: the package's, test, bem, postgres and cluster extras, with
# hashes), then
# the project itself on top, editable and without resolving anything again.
$(STAMP): pyproject.toml requirements/test.txt
	test -x $(BIN)/python || $(PY) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet --require-hashes -r requirements/test.txt
	$(BIN)/python -m pip install --quiet --no-deps -e .
	$(BIN)/python -c "from auvsim_core import api; s = api.warm_up(); c = api.kernel_cache(); print(f'simulator {\"compiled\" if c.compiled else \"loaded\"} in {s:.1f} s ({c.path})')"
	$(BIN)/python -c "from auvsim_core import api; api.warm_up(); assert not api.kernel_cache().compiled, 'a new process compiled the kernel again'"
	touch $(STAMP)

install: $(STAMP)

run: install
	$(BIN)/auvsim serve --demo

lint: install
	$(BIN)/ruff check .
	$(BIN)/ruff format --check .
	$(BIN)/lint-imports --no-cache

typecheck: install
	$(BIN)/mypy

# Debian's chromium for the GUI's browser tests (Playwright drives it; it never downloads a browser).
CHROMIUM ?= /usr/bin/chromium
browser:
	@test -x $(CHROMIUM) || { \
	  if [ "$$(id -u)" = 0 ] && command -v apt-get >/dev/null; then \
	    apt-get update && apt-get install -y chromium; \
	  else \
	    echo "the GUI tests need Debian's chromium: run  sudo apt-get update && sudo apt-get install -y chromium" >&2; \
	    exit 1; \
	  fi; }

# PostgreSQL's server for the tests on PostgreSQL: tests/pg_support.py starts a throwaway cluster of
# its own (a temp folder, a free 127.0.0.1 port), stopped and removed when the tests end.
postgres:
	@test -x "$$(pg_config --bindir 2>/dev/null)/initdb" || ls /usr/lib/postgresql/*/bin/initdb >/dev/null 2>&1 || { \
	  if [ "$$(id -u)" = 0 ] && command -v apt-get >/dev/null; then \
	    apt-get update && apt-get install -y postgresql; \
	  else \
	    echo "the PostgreSQL tests need PostgreSQL's server: run  sudo apt-get install -y postgresql" >&2; \
	    exit 1; \
	  fi; }

# SDFormat's element descriptions (Debian's sdformat-sdf: up to SDF 1.9) for the gz-sim export's check
# (tests/test_export_gz_sim.py).
SDF_DESCRIPTIONS ?= /usr/share/sdformat12/1.9/root.sdf
sdformat:
	@test -f $(SDF_DESCRIPTIONS) || { \
	  if [ "$$(id -u)" = 0 ] && command -v apt-get >/dev/null; then \
	    apt-get update && apt-get install -y sdformat-sdf; \
	  else \
	    echo "the gz-sim export's check needs Debian's sdformat-sdf: run  sudo apt-get install -y sdformat-sdf" >&2; \
	    exit 1; \
	  fi; }

# GNU Octave (Debian's octave) for the MSS export's check (tests/test_export_mss.py).
octave:
	@command -v octave >/dev/null || { \
	  if [ "$$(id -u)" = 0 ] && command -v apt-get >/dev/null; then \
	    apt-get update && apt-get install -y --no-install-recommends octave; \
	  else \
	    echo "the MSS export's check needs GNU Octave: run  sudo apt-get install -y octave" >&2; \
	    exit 1; \
	  fi; }

# The suite on TEST_WORKERS processes, each given whole test files (a module's real servers are
# shared by its tests), the longest files first (tests/conftest.py orders them by the last CI run's
# times, bench/ci.py), each file's tests in a random order (pytest-randomly; the seed is printed,
# `-p randomly -p "randomly_seed=N"` replays it); the 20 slowest tests listed at the end
# (docs/development.md says why each takes its time). One process a core: three on this 2-core
# machine gained nothing (bench/ci.py's clean clones: pytest 490 s on 3, 487 s on 2), the tests'
# time being mostly CPU, not waits. The JUnit file gives bench/ci.py each file's time.
# mypy (one process, 20 s on a fresh clone) runs beside pytest, on the CPU its waits leave idle; its
# report comes after pytest's, and either failing fails the target.
TEST_WORKERS ?= 2
test: install lint browser postgres sdformat octave
	@mkdir -p test-artifacts
	$(BIN)/mypy > test-artifacts/mypy.txt 2>&1 & mypy=$$!; \
	$(BIN)/python -m pytest -n $(TEST_WORKERS) --dist loadfile --no-loadscope-reorder --durations=20 --junitxml=test-artifacts/junit.xml; \
	tests=$$?; wait $$mypy; types=$$?; echo "mypy:"; cat test-artifacts/mypy.txt; \
	[ $$tests -eq 0 ] && [ $$types -eq 0 ]

# Lock files from pyproject.toml's ranges (pip-tools): base (the image: the service with PostgreSQL's
# driver, and its Dask scheduler and workers) and test (make, CI).
lock: install
	$(BIN)/python -m pip install --quiet pip-tools==7.7.0
	$(BIN)/pip-compile $(LOCK) --extra postgres --extra cluster -o requirements/base.txt pyproject.toml
	$(BIN)/pip-compile $(LOCK) --extra test --extra bem --extra postgres --extra cluster -o requirements/test.txt pyproject.toml

# The documentation site (MkDocs, docs/ and the API reference from the docstrings) into build/site.
docs: install
	NO_MKDOCS_2_WARNING=1 $(BIN)/mkdocs build --strict

openapi: install
	$(BIN)/python -m service.openapi_export openapi/openapi.json

bench: install
	$(BIN)/python bench/derivatives.py
	$(BIN)/python bench/simulate.py

container-test: install
	bash scripts/container-test.sh

clean:
	rm -rf $(VENV) .pytest_cache .mypy_cache .ruff_cache
