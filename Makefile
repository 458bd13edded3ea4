# Every target creates .venv when it is missing and installs what it needs.
PYTHON ?= python3.11
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: demo test bench clean

$(STAMP): pyproject.toml
	@test -x $(BIN)/python || { echo "make: creating the virtual environment $(VENV) with $(PYTHON)"; $(PYTHON) -m venv $(VENV); }
	@echo "make: installing teachbus and its dependencies (SAPIEN, Zenoh, numpy, scipy, ...) into $(VENV):"
	@echo "      a few hundred MB the first time, a couple of minutes; pip shows its progress below)"
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --progress-bar on -e '.[test]'
	@touch $(STAMP)
	@echo "make: installed; the command is $(BIN)/teachbus"

demo: $(STAMP)
	$(BIN)/teachbus demo

# Two workers: most tests wait on a session's processes, so one core idles in a serial run.
test: $(STAMP)
	$(BIN)/python -m pytest -n 2

bench: $(STAMP)
	$(BIN)/python -m tests.bench.run

clean:
	rm -rf $(VENV) runs .pytest_cache .hypothesis
