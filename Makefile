# Set-up is part of every target: a fresh Debian/Ubuntu machine with Python 3.11 needs
# nothing but `make demo` or `make test`. Running them again does not reinstall.
PYTHON ?= python3
VENV   ?= .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.langmap-installed
WORDNET_STAMP := $(VENV)/.langmap-wordnet

.PHONY: setup test demo bench clean

setup: $(STAMP) $(WORDNET_STAMP)

$(STAMP): pyproject.toml
	@test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --disable-pip-version-check -e '.[test,cluster]'
	@touch $@

# WordNet 3.0 comes from Debian (no network hub is reachable); see DESIGN.md, WordNet.
$(WORDNET_STAMP): $(STAMP)
	@if [ ! -f /usr/share/wordnet/index.sense ]; then \
	  if [ "$$(id -u)" = 0 ]; then SUDO=; elif command -v sudo >/dev/null; then SUDO=sudo; else SUDO=none; fi; \
	  if [ "$$SUDO" != none ] && command -v apt-get >/dev/null; then \
	    $$SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -qq --no-install-recommends wordnet-base wordnet-sense-index >/dev/null; \
	  fi; \
	fi
	@$(PY) -m language.wordnet_setup || echo "WARNING: no WordNet; landmark similarity falls back to string matching"
	@touch $@

test: setup
	$(PY) -m pytest

demo: setup
	$(VENV)/bin/langmap demo

clean:
	rm -rf $(VENV) build *.egg-info
