# quatkit: every target sets itself up on a fresh machine (venv, pinned deps, release build).
PYTHON ?= python3
VENV   := .venv
PY     := $(VENV)/bin/python
PIP    := $(PY) -m pip install --quiet --constraint constraints.txt
STAMP  := $(VENV)/.deps-stamp
BUILT  := $(VENV)/.built-stamp
SOURCES := $(shell find crates -name '*.rs' -o -name Cargo.toml) Cargo.toml Cargo.lock pyproject.toml

.PHONY: demo test test-rust test-python lint bench build clean

$(PY):
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip

$(STAMP): $(PY) constraints.txt pyproject.toml
	$(PIP) maturin numpy scipy pytest hypothesis mpmath ruff matplotlib
	touch $@

# Release build of the extension, installed into the venv (editable: python/ is used in place).
$(BUILT): $(STAMP) $(SOURCES)
	$(VENV)/bin/maturin develop --release --quiet
	touch $@

build: $(BUILT)

demo: $(BUILT)
	$(PY) -m quatkit demo

test: test-rust test-python

test-rust:
	cargo test --workspace --exclude quatkit-py --quiet

test-python: $(BUILT)
	$(PY) -m pytest -q

lint: $(STAMP)
	cargo fmt --all --check
	cargo clippy --workspace --all-targets -- -D warnings
	$(VENV)/bin/ruff check python tests benchmarks
	$(VENV)/bin/ruff format --check python tests benchmarks

bench: $(BUILT)
	$(PIP) numpy-quaternion quaternionic
	$(PY) benchmarks/run.py $(BENCH_ARGS)

clean:
	rm -rf $(VENV) target
