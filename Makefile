# Quick start:  make train   (set-up + the default experiment)
#               make test    (set-up + the test suite)
VENV ?= .venv
PYTHON := $(VENV)/bin/python
# The CPU build of torch goes in first, so that the project's "torch>=..." installs nothing more.
TORCH_VERSION ?= 2.13.0
STAMP := $(VENV)/.installed

.PHONY: setup train test lint bench clean

setup: $(STAMP)

$(STAMP): pyproject.toml
	test -x $(PYTHON) || python3 -m venv $(VENV)
	$(PYTHON) -m pip install --quiet "torch==$(TORCH_VERSION)"
	$(PYTHON) -m pip install --quiet -e ".[dev]"
	touch $(STAMP)

train: $(STAMP)
	$(PYTHON) train.py $(ARGS)

test: $(STAMP)
	$(PYTHON) -m ruff check .
	$(PYTHON) -m pytest -q $(PYTEST_ARGS)

lint: $(STAMP)
	$(PYTHON) -m ruff check .
	$(PYTHON) -m ruff format --check .

bench: $(STAMP)
	$(PYTHON) scripts/bench_env.py
	$(PYTHON) scripts/bench_learning.py algo=nfqca
	$(PYTHON) scripts/bench_learning.py algo=nfq

clean:
	rm -rf runs .pytest_cache
