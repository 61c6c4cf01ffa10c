# The README's two commands: `make demo` and `make test`. Both set up .venv themselves.
SHELL := /bin/bash
VENV := .venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.installed
export MUJOCO_GL ?= egl
export HF_HUB_OFFLINE ?= 1
export TOKENIZERS_PARALLELISM ?= false

# LeRobot 0.6 needs Python 3.12+. Prefer an explicit PYTHON=..., then pythonX.Y on PATH, then pyenv.
find_python = $(shell for c in $(PYTHON) python3.13 python3.12 $$(ls -d $$HOME/.pyenv/versions/3.1[2-9]*/bin/python 2>/dev/null) python3; do \
	p=$$(command -v $$c 2>/dev/null) || continue; \
	$$p -c 'import sys; sys.exit(0 if sys.version_info >= (3, 12) else 1)' 2>/dev/null && { echo $$p; break; }; done)

.PHONY: setup demo demo-cameras test bench clean-venv

setup: $(STAMP)

$(STAMP): pyproject.toml
	@if [ ! -x $(PY) ]; then \
		py="$(call find_python)"; \
		if [ -z "$$py" ]; then \
			echo "error: lerobot 0.6 needs Python >= 3.12 and none was found (python3 is $$(python3 --version 2>&1))." >&2; \
			echo "  install one, e.g. 'pyenv install 3.12' or 'apt-get install python3.12-venv', or pass PYTHON=/path/to/python3.12" >&2; \
			exit 1; \
		fi; \
		echo "creating $(VENV) with $$py"; \
		$$py -m venv $(VENV); \
	fi
	$(PY) -m pip install -q --retries 10 --upgrade pip
	@# The package index's downloads are sometimes cut short: resume them and, failing that, try the install again.
	@for attempt in 1 2 3; do \
		$(PY) -m pip install -q --retries 10 --resume-retries 20 -e '.[test]' && exit 0; \
		echo "pip install failed (attempt $$attempt of 3); retrying" >&2; sleep 10; \
	done; exit 1
	@touch $(STAMP)

demo: $(STAMP)
	$(PY) -m lerobot_diffuser.demo

# The same loop from the two cameras, at a size that checks the pipeline only (its learned rows fail).
demo-cameras: $(STAMP)
	$(PY) -m lerobot_diffuser.demo --cameras

# One pytest worker per CPU core (pytest-xdist): most tests wait on one single-threaded subprocess.
test: $(STAMP)
	$(PY) -m pytest -q -x -n auto --durations=15 tests

bench: $(STAMP)
	$(PY) benchmarks/bench_planning.py
	$(PY) benchmarks/bench_feasibility.py
	$(PY) benchmarks/bench_label_returns.py

clean-venv:
	rm -rf $(VENV)
