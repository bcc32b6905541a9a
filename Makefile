# Two commands do everything on a fresh machine:
#   make study   set up .venv if needed, execute the notebooks in order, write figures and results
#   make test    set up .venv if needed, run pytest on tests/ and nbval on the notebooks
# PROFILE=quick gives a small, fast run (CI); the default, PROFILE=full, is thesis scale.

PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.installed
PROFILE ?= full
export PROFILE
NOTEBOOKS := $(sort $(wildcard notebooks/[0-9][0-9]-*.ipynb))

.PHONY: setup study test test-unit test-notebooks bench clean-data

$(STAMP): environment.txt pyproject.toml
	@test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --disable-pip-version-check -r environment.txt
	$(PY) -m pip install --quiet --disable-pip-version-check --no-deps --no-build-isolation -e .
	@touch $(STAMP)

setup: $(STAMP)

study: $(STAMP)
	$(PY) -m shipstudy.notebooks $(NOTEBOOKS)

test: test-unit test-notebooks

test-unit: $(STAMP)
	$(PY) -m pytest tests -q

test-notebooks: $(STAMP)
	$(PY) -m pytest --nbval-lax --nbval-cell-timeout=1200 -q $(NOTEBOOKS)

bench: $(STAMP)
	@for b in benchmarks/*.py; do echo "== $$b"; $(PY) $$b || exit 1; done

clean-data:
	rm -rf data/raw data/interim data/processed figures/quick
