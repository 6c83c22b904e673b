# petriplan: `make demo` builds the environment (if missing) and plans the shipped example;
# `make test` builds it (if missing) and runs the tests.
PYTHON ?= python3
VENV ?= .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.petriplan-installed

.PHONY: env demo test test-fast lint bench clean

env: $(STAMP)

$(STAMP): pyproject.toml
	@test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e '.[dev]'
	@touch $(STAMP)

demo: $(STAMP)
	$(BIN)/petriplan plan examples/seed.yaml --out plan.json --plot plan.png

test: $(STAMP)
	$(BIN)/python -m pytest -q

test-fast: $(STAMP)
	$(BIN)/python -m pytest -q -m "not slow"

lint: $(STAMP)
	$(BIN)/ruff check petriplan tests bench
	$(BIN)/ruff format --check petriplan tests bench
	$(BIN)/mypy

bench: $(STAMP)
	$(BIN)/python bench/boolean.py

clean:
	rm -rf $(VENV) plan.json plan.png .pytest_cache
