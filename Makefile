# corrugate: the two entry points a new user needs are `make demo` and `make test`.
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: venv demo test bench clean

$(STAMP): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(BIN)/pip install --quiet --upgrade pip
	$(BIN)/pip install --quiet -e '.[test]'
	touch $(STAMP)

venv: $(STAMP)

demo: $(STAMP)
	$(BIN)/corrugate contact configs/contact_paper.yaml
	mkdir -p runs
	$(BIN)/corrugate run configs/smoke.yaml -o runs/smoke.h5 --overwrite
	$(BIN)/corrugate info runs/smoke.h5
	$(BIN)/python -m corrugate.plotting runs/smoke.h5 depth runs/smoke_depth.png

test: $(STAMP)
	$(BIN)/python -m pytest -q

bench: $(STAMP)
	$(BIN)/python benchmarks/contact.py
	$(BIN)/python benchmarks/dynamics.py

clean:
	rm -rf $(VENV) runs/*.h5
