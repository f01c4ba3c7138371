# The compendium's commands. `make book` and `make test` are the two a new user needs.
SHELL := /bin/bash
PYTHON ?= $(shell command -v python3.11 || command -v python3)
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed
NOTEBOOKS := $(wildcard book/*.ipynb)
# Use the kernel of this venv, whatever kernels the user has elsewhere
export JUPYTER_PREFER_ENV_PATH := 1
export MPLBACKEND := Agg
export PYDEVD_DISABLE_FILE_VALIDATION := 1
# nbval on every chapter: two notebooks at a time, each in its own kernel, which listens on Unix sockets (-p
# tools.kernels: no TCP port to race for with other processes); a cell that takes longer than _config.yml's timeout
# fails, and so does a kernel that has not answered within tools/kernels.py's STARTUP_TIMEOUT
CELL_TIMEOUT := $(shell sed -n 's/^  timeout: *\([0-9]*\).*/\1/p' _config.yml)
STARTUP_TIMEOUT := $(shell sed -n 's/^STARTUP_TIMEOUT = *\([0-9]*\).*/\1/p' tools/kernels.py)
NBVAL := -m pytest --nbval --nbval-current-env --nbval-sanitize-with book/sanitize.cfg --nbval-cell-timeout=$(CELL_TIMEOUT) \
  --nbval-kernel-startup-timeout=$(STARTUP_TIMEOUT) -p tools.kernels -n 2 --dist loadfile -p no:cacheprovider book
# Another machine's arithmetic, on this one (tools/other_machine.py): numpy's exp, log, sin, cbrt, ... with other last
# bits, glibc's libm without its AVX and FMA variants, one BLAS thread and, on x86-64, OpenBLAS's Sandybridge
# kernels (other summation orders). A stored output that prints digits below the noise of its computation fails.
OTHER_IPYTHONDIR := _build/other-machine
OTHER_MACHINE := IPYTHONDIR=$(OTHER_IPYTHONDIR) GLIBC_TUNABLES=glibc.cpu.hwcaps=-AVX2,-FMA,-AVX OPENBLAS_NUM_THREADS=1 \
  OMP_NUM_THREADS=1
ifeq ($(shell uname -m),x86_64)
OTHER_MACHINE += OPENBLAS_CORETYPE=Sandybridge
endif

.PHONY: book book-student lab test test-browser test-lib test-notebooks test-book test-random lint notebooks figures verification-data explorer-data paper-data preset-data peer-data fe-data bench clean

$(STAMP): requirements.txt pyproject.toml
	@$(PYTHON) -c 'import sys; assert sys.version_info[:2] == (3, 11), "Python 3.11 is required, found " + sys.version' \
	  || { echo "make: set PYTHON=/path/to/python3.11"; exit 1; }
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --disable-pip-version-check -r requirements.txt
	$(BIN)/python -m pip install --quiet --disable-pip-version-check --no-deps --no-build-isolation -e .
	$(BIN)/python -m ipykernel install --sys-prefix --name python3 --display-name "Python 3 (cartilage)" >/dev/null
	@touch $@

## book: build the HTML book into _build/html (the main job)
book: $(STAMP)
	$(BIN)/jupyter-book build . --keep-going
	@echo "Open _build/html/index.html"

## book-student: the book for a class, without the Solution and Answer dropdowns (in the pages and the downloadable
## notebooks), into _build/student/_build/html; the configuration is _config.yml with hide_solutions: true
## (the switched configuration is written beside _config.yml, whose relative paths it keeps, and removed after)
STUDENT_CONFIG := _config.student.yml
book-student: $(STAMP)
	rm -rf _build/student  # a fresh build: nothing of an earlier one (an archive, a page with answers) is kept
	sed 's/^    hide_solutions: false$$/    hide_solutions: true/' _config.yml > $(STUDENT_CONFIG)
	grep -q '^    hide_solutions: true$$' $(STUDENT_CONFIG) || { rm -f $(STUDENT_CONFIG); exit 1; }
	$(BIN)/jupyter-book build . --config $(STUDENT_CONFIG) --path-output _build/student --keep-going; \
	  status=$$?; rm -f $(STUDENT_CONFIG); exit $$status
	@echo "Open _build/student/_build/html/index.html"

## test: library tests, nbval on every chapter, the warning-free book build, the built book in a browser, ruff
test: lint test-lib test-notebooks test-book test-browser

## lint: ruff on the Python, the package's layers (import-linter, pyproject.toml), ESLint on the explorers' JavaScript
lint: $(STAMP)
	$(BIN)/ruff check cartilage tests book/_ext tools
	$(BIN)/ruff check --select F,I book/*.ipynb
	$(BIN)/lint-imports
	@if command -v npm >/dev/null; then \
	  [ -x tools/js/node_modules/.bin/eslint ] || npm ci --prefix tools/js --no-audit --no-fund --silent; \
	  mkdir -p _build/lint; \
	  $(BIN)/python -c "from cartilage.site.explorers import physical_code; print(physical_code())" > _build/lint/physical-code.js; \
	  tools/js/node_modules/.bin/eslint cartilage/site/explorers/js _build/lint/physical-code.js && echo "ESLint: no problems"; \
	elif [ -n "$$REQUIRE_NODE" ]; then echo "make lint: ESLint needs Node.js and npm (REQUIRE_NODE is set)"; exit 1; \
	else echo "make lint: ESLint skipped: Node.js and npm are not installed"; fi

test-lib: $(STAMP)
	$(BIN)/python -m pytest -n 2 tests

## test-notebooks: nbval on every chapter, then again under another machine's arithmetic (OTHER_MACHINE)
test-notebooks: $(STAMP)
	$(BIN)/python $(NBVAL)
	mkdir -p $(OTHER_IPYTHONDIR)/profile_default/startup
	cp tools/other_machine.py $(OTHER_IPYTHONDIR)/profile_default/startup/00-other-machine.py
	env $(OTHER_MACHINE) $(BIN)/python $(NBVAL)

test-book: $(STAMP)
	$(BIN)/jupyter-book build . -W -n --keep-going

## test-browser: the built book in headless Chromium, two browsers in parallel (skips without chromium unless REQUIRE_BROWSER=1)
test-browser: $(STAMP)
	@rm -f _build/time-to-interactive.txt
	$(BIN)/python -m pytest -m browser -o addopts="" -p no:cacheprovider -n 2 tests/browser
	@if [ -f _build/time-to-interactive.txt ]; then cat _build/time-to-interactive.txt; fi

## test-random: the property tests with fresh random examples (hypothesis profile "random"), SEEDS seeds
SEEDS ?= 1 2 3 4 5 6 7 8
test-random: $(STAMP)
	for seed in $(SEEDS); do HYPOTHESIS_PROFILE=random $(BIN)/python -m pytest -q tests/test_properties.py \
	  --hypothesis-seed=$$seed || exit 1; done

## notebooks: re-execute every chapter and store its outputs in place
notebooks: $(STAMP)
	$(BIN)/python tools/execute_notebooks.py $(NOTEBOOKS)
	$(BIN)/python -m cartilage gallery

## figures: regenerate every figure of the book as PNG and PDF into figures/ (python -m cartilage figures --help)
figures: $(STAMP)
	$(BIN)/python -m cartilage figures --out figures

## verification-data: recompute the stored asymptotics-vs-numerics runs of the verification chapter (~1 min)
verification-data: $(STAMP)
	$(BIN)/python -m cartilage data verification

## paper-data: recompute the printed equation numbers from ../shared/paper/paper.tex (book/data/paper-equations.json)
paper-data: $(STAMP)
	$(BIN)/python -m cartilage data paper-equations

## explorer-data: recompute the stored views of the first-order explorer (~1 min)
explorer-data: $(STAMP)
	$(BIN)/python -m cartilage data explorer-first-order

## preset-data: recompute the stored runs of the joint presets of the joints chapter (~2 min)
preset-data: $(STAMP)
	$(BIN)/python -m cartilage data presets

## peer-data: install the optional peer (requirements-peers.txt) and recompute the thin-layer comparison (hours)
peer-data: $(STAMP)
	$(BIN)/python -m pip install --quiet --disable-pip-version-check -r requirements-peers.txt
	$(BIN)/python -m cartilage data thin-layer

## fe-data: install the optional finite-element peer (requirements-fe.txt, NGSolve) and recompute its runs: finite strain (about an hour), the biphasic validation (about 25 min) and the biphasic cases (about an hour)
fe-data: $(STAMP)
	$(BIN)/python -m pip install --quiet --disable-pip-version-check -r requirements-fe.txt
	$(BIN)/python -m cartilage data finite-strain biphasic biphasic-cases

## lab: install JupyterLab (pinned, requirements-lab.txt) into .venv and open the chapters, with the live explorers
lab: $(STAMP)
	$(BIN)/python -m pip install --quiet --disable-pip-version-check -r requirements-lab.txt
	$(BIN)/jupyter lab book

## bench: timing benchmarks (not part of make test)
bench: $(STAMP)
	$(BIN)/python -m pytest -m bench -o addopts="" -s tests/bench

clean:
	rm -rf _build figures .pytest_cache .hypothesis
