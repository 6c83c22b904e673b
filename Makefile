# petriplan: `make demo` builds the environment (if missing) and plans the shipped example;
# `make test` builds it (if missing) and runs the tests.
PYTHON ?= python3
VENV ?= .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.petriplan-installed

# the studio's browser tests drive Debian's chromium (Playwright's own download is not used)
CHROMIUM ?= /usr/bin/chromium
SUDO := $(shell [ "$$(id -u)" = 0 ] || echo sudo)

.PHONY: env browser demo test test-fast lint bench web clean

env: $(STAMP)

$(STAMP): pyproject.toml
	@test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e '.[dev]'
	@touch $(STAMP)

demo: $(STAMP)
	$(BIN)/petriplan plan examples/seed.yaml --out plan.json --plot plan.png

browser:
	@test -x $(CHROMIUM) || { echo "installing Debian's chromium for the studio's browser tests"; \
	  $(SUDO) apt-get update -qq && \
	  $(SUDO) env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium; }

test: $(STAMP) browser
	$(BIN)/python -m pytest -q

test-fast: $(STAMP)
	$(BIN)/python -m pytest -q -m "not slow"

lint: $(STAMP)
	$(BIN)/ruff check petriplan tests bench
	$(BIN)/ruff format --check petriplan tests bench
	$(BIN)/mypy

bench: $(STAMP)
	$(BIN)/python bench/boolean.py

# the studio's front end (web/ -> petriplan/studio/static/, committed): developers only
web:
	cd web && npm ci && npm run check && npm run build

clean:
	rm -rf $(VENV) plan.json plan.png .pytest_cache
