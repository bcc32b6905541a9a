# Two commands do everything on a fresh machine:
#   make study   set up .venv if needed, execute the notebooks in order, write figures and results
#   make test    set up .venv if needed, lint, run pytest on tests/ (on every core: pytest-xdist, one worker per
#                test file) and nbval on the notebooks
# PROFILE picks the run's size: `make test` defaults to PROFILE=quick (a small, fast run, as in CI),
# `make study` to PROFILE=full (thesis scale); set it to override either (`PROFILE=full make test`).
# Only a full study rewrites the committed notebooks; other profiles write theirs to notebooks/PROFILE/.

PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.installed
NOTEBOOKS := $(sort $(wildcard notebooks/[0-9][0-9]-*.ipynb))
LINTED := shipstudy tests benchmarks experiments

.PHONY: setup study test lint test-unit test-notebooks test-results bench clean-data

# A PROFILE given on the command line or in the environment wins over these defaults.
STUDY_PROFILE := $(or $(PROFILE),full)
TEST_PROFILE := $(or $(PROFILE),quick)

$(STAMP): environment.txt pyproject.toml
	@test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --disable-pip-version-check -r environment.txt
	$(PY) -m pip install --quiet --disable-pip-version-check --no-deps --no-build-isolation -e .
	@touch $(STAMP)

setup: $(STAMP)

study: $(STAMP)
	PROFILE=$(STUDY_PROFILE) $(PY) -m shipstudy.notebooks $(NOTEBOOKS)
	@if [ "$(STUDY_PROFILE)" = full ]; then $(PY) -m shipstudy.evaluation.readme; fi

test: lint test-unit test-notebooks test-results

lint: $(STAMP)
	$(PY) -m ruff check $(LINTED)

test-unit: $(STAMP)
	PROFILE=$(TEST_PROFILE) $(PY) -m pytest tests -q -n auto --dist loadfile

test-notebooks: $(STAMP)
	PROFILE=$(TEST_PROFILE) $(PY) -m pytest --nbval-lax --nbval-cell-timeout=1200 -q $(NOTEBOOKS)

# The test profile's results against the committed reference: a change of results is a visible diff.
test-results:
	@ref=tests/reference/results-$(TEST_PROFILE).md; out=figures/$(TEST_PROFILE)/results.md; \
	if [ ! -f $$ref ]; then echo "no reference results for PROFILE=$(TEST_PROFILE) ($$ref)"; \
	elif diff -u $$ref $$out; then echo "results as the reference ($$ref)"; \
	else echo "the $(TEST_PROFILE) results differ from $$ref (above); if the change is meant, copy $$out over it"; exit 1; fi

bench: $(STAMP)
	@for b in $(filter-out benchmarks/record.py benchmarks/ais_synthetic.py,$(wildcard benchmarks/*.py)); do \
		echo "== $$b"; PROFILE=$(STUDY_PROFILE) $(PY) $$b || exit 1; done
	$(PY) benchmarks/record.py

clean-data:
	rm -rf data/raw data/interim data/processed figures/quick notebooks/quick
