# symnurbs: `make thesis` runs the main job, `make test` the whole test suite,
# `make notebooks` opens the teaching notebooks in JupyterLab, `make bench` runs
# the side-by-side benchmarks against SymPy, SciPy and geomdl and rewrites the
# README's table of them.
# All create a local virtual environment in .venv and install the project into it,
# once for each set of extras, and again only when pyproject.toml changes.
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
EXTRAS ?= test
# The stamp of an install with $(EXTRAS), e.g. .venv/.installed-test,bench; it lives
# in the venv, so make clean removes it too. Targets name it as $$(STAMP), expanded a
# second time when the target is built, so that a target's own EXTRAS count.
STAMP   = $(VENV)/.installed-$(EXTRAS)

.PHONY: thesis test bench venv notebooks clean
.SECONDEXPANSION:

$(BIN)/python:
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip

$(VENV)/.installed-%: pyproject.toml | $(BIN)/python
	$(BIN)/python -m pip install --quiet -e ".[$*]"
	touch $@

venv: $$(STAMP)

thesis: $$(STAMP)
	$(BIN)/symnurbs thesis

test: $$(STAMP)
	$(BIN)/python -m pytest

# The notebooks are kept as jupytext scripts (notebooks/NN-name.py); the paired
# .ipynb files are made here, are not tracked, and JupyterLab saves edits to both.
notebooks: EXTRAS = notebooks
# JupyterLab refuses to run as root unless told; root is usual in a container.
notebooks: LAB_FLAGS ?= $(if $(filter 0,$(shell id -u)),--allow-root)
notebooks: $$(STAMP)
	$(BIN)/jupytext --sync notebooks/[0-9][0-9]-*.py
	$(BIN)/jupyter lab $(LAB_FLAGS) notebooks/

bench: EXTRAS = test,bench
bench: $$(STAMP)
	SYMNURBS_SLOW=1 $(BIN)/python -m pytest -n 0 tests/test_commands_at_scale.py
	$(BIN)/python -m benchmarks --write-readme

clean:
	rm -rf $(VENV) build *.egg-info .pytest_cache .hypothesis notebooks/*.ipynb notebooks/.ipynb_checkpoints
