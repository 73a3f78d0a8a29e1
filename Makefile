# symnurbs: `make thesis` runs the main job, `make test` the whole test suite,
# `make notebooks` opens the teaching notebooks in JupyterLab, `make notebooks-run`
# executes them headless and keeps their outputs, `make docs` builds the HTML
# documentation into docs/_build/html, `make bench` runs the side-by-side
# benchmarks against SymPy, SciPy and geomdl and rewrites their table in
# docs/performance.md. `make mutants` runs mutation testing of four small modules
# (mutmut; the score and the survivors are in docs/design.md).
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

.PHONY: thesis test bench venv notebooks notebooks-run docs clean classroom-seeds fuzz mutants
.SECONDEXPANSION:

$(BIN)/python:
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip

$(VENV)/.installed-%: pyproject.toml | $(BIN)/python
	$(BIN)/python -m pip install --quiet -e ".[$*]"
	touch $@

# The package alone, no extra: SymPy and mpmath (what `make thesis` needs).
$(VENV)/.installed-core: pyproject.toml | $(BIN)/python
	$(BIN)/python -m pip install --quiet -e .
	touch $@

venv: $$(STAMP)

thesis: EXTRAS = core
thesis: $$(STAMP)
	$(BIN)/symnurbs thesis

test: $$(STAMP)
	$(BIN)/python -m pytest

# The command-line fuzz of tests/test_fuzz.py at full size: SYMNURBS_FUZZ cases (default
# 60) of 4 to 40 points, SYMNURBS_FUZZ_SEED to draw others; CI runs 3 small ones.
SYMNURBS_FUZZ ?= 60
fuzz: $$(STAMP)
	SYMNURBS_FUZZ=$(SYMNURBS_FUZZ) $(BIN)/python -m pytest -o addopts="" -q -rxXf tests/test_fuzz.py

# The notebooks are kept as jupytext scripts (notebooks/NN-name.py); the paired
# .ipynb files are made here, are not tracked, and JupyterLab saves edits to both.
notebooks: EXTRAS = notebooks
# JupyterLab refuses to run as root unless told; root is usual in a container.
notebooks: LAB_FLAGS ?= $(if $(filter 0,$(shell id -u)),--allow-root)
notebooks: $$(STAMP)
	$(BIN)/jupytext --sync notebooks/[0-9][0-9]-*.py
	$(BIN)/jupyter lab $(LAB_FLAGS) notebooks/

# Runs every notebook top to bottom in a kernel of the venv's interpreter (nbclient;
# no server, no nbconvert) and writes notebooks/NN-name.ipynb with the outputs
# beside the script it pairs with (untracked; `make docs` renders them).
notebooks-run: EXTRAS = notebooks
notebooks-run: $$(STAMP)
	$(BIN)/python docs/scripts/run_notebooks.py notebooks/[0-9][0-9]-*.py

# The documentation site (Sphinx, MyST, myst-nb; MathJax shipped); every warning is
# an error. Notebooks without outputs are executed during the build.
docs: EXTRAS = docs
docs: $$(STAMP)
	$(BIN)/python -m sphinx -W --keep-going -q -b html docs docs/_build/html
	@echo "docs/_build/html/index.html"

# Every exercise key value of 50 seeds against tests/reference.py and check (the
# suite runs 10).
classroom-seeds: $$(STAMP)
	SYMNURBS_CLASSROOM_SEEDS=50 $(BIN)/python -m pytest tests/test_classroom_exercise.py -k every_key

bench: EXTRAS = test,bench
bench: $$(STAMP)
	SYMNURBS_SLOW=1 $(BIN)/python -m pytest -n 0 tests/test_commands_at_scale.py
	$(BIN)/python -m benchmarks --write-readme

# Mutation testing (mutmut) of four small modules over the tests that cover them
# ([tool.mutmut] in pyproject.toml); the score and the survivors are in docs/design.md.
mutants: EXTRAS = test,mutants
mutants: $$(STAMP)
	$(BIN)/mutmut run --max-children 1
	$(BIN)/mutmut results

clean:
	rm -rf $(VENV) build mutants *.egg-info .pytest_cache .hypothesis notebooks/*.ipynb notebooks/.ipynb_checkpoints \
	       docs/_build docs/notebooks docs/jupyter_execute
