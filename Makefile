# GaitScope developer entry points. `make demo` and `make test` are all a fresh clone needs.
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed
DEMO   := demo/GaitWatch_demo.mat
export GAITSCOPE_DATA ?= $(abspath ../shared/data)
export NUMBA_CACHE_DIR ?= $(abspath .numba-cache)

.PHONY: install python-deps chromium demo test lint typecheck pytest benchmarks clean clean-numba

install: python-deps chromium

python-deps: $(STAMP)

$(STAMP): pyproject.toml
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e '.[dev]'
	touch $(STAMP)

# Debian's Chromium for the browser tests (Playwright drives it; it never downloads browsers).
chromium:
	@command -v chromium >/dev/null 2>&1 || { \
	  SUDO=$$( [ "$$(id -u)" = 0 ] || echo sudo ); \
	  $$SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -qq chromium; }

$(DEMO): $(STAMP)
	$(BIN)/gaitscope simulate --device gaitwatch --duration 120 --seed 1 --out $(DEMO)

demo: install $(DEMO)
	$(BIN)/gaitscope info $(DEMO)

lint: $(STAMP)
	$(BIN)/ruff check src tests benchmarks
	$(BIN)/ruff format --check src tests benchmarks

typecheck: $(STAMP)
	$(BIN)/mypy

pytest: $(STAMP)
	$(BIN)/pytest

test: install lint typecheck pytest

benchmarks: $(STAMP)
	$(BIN)/python benchmarks/bench_read.py

clean-numba:
	rm -rf .numba-cache
	find src -name '*.nbi' -delete -o -name '*.nbc' -delete

clean: clean-numba
	rm -rf $(VENV) build dist demo test-artifacts .pytest_cache .mypy_cache .ruff_cache
