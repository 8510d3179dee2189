# Set-up is part of every target: a fresh Debian/Ubuntu machine with Python 3.11 needs
# nothing but `make demo` or `make test`. Running them again does not reinstall.
PYTHON ?= python3
VENV   ?= .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.langmap-installed
WORDNET_STAMP := $(VENV)/.langmap-wordnet
BROWSER_STAMP := $(VENV)/.langmap-browser

.PHONY: setup test demo bench clean

setup: $(STAMP) $(WORDNET_STAMP)

$(STAMP): pyproject.toml
	@test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --disable-pip-version-check -e '.[test,cluster]'
	@touch $@

# WordNet 3.0 comes from Debian's packages (no network hub is reachable; language/wordnet_setup.py).
$(WORDNET_STAMP): $(STAMP)
	@if [ ! -f /usr/share/wordnet/index.sense ]; then \
	  if [ "$$(id -u)" = 0 ]; then SUDO=; elif command -v sudo >/dev/null; then SUDO=sudo; else SUDO=none; fi; \
	  if [ "$$SUDO" != none ] && command -v apt-get >/dev/null; then \
	    $$SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -qq --no-install-recommends wordnet-base wordnet-sense-index >/dev/null; \
	  fi; \
	fi
	@$(PY) -m language.wordnet_setup || echo "WARNING: no WordNet; landmark similarity falls back to string matching"
	@touch $@

# Headless Chromium for the console's browser test, from Debian, only as root with apt-get
# (the test skips, saying why, where there is none).
$(BROWSER_STAMP): $(STAMP)
	@if ! command -v chromium >/dev/null && [ "$$(id -u)" = 0 ] && command -v apt-get >/dev/null; then \
	  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium >/dev/null \
	    || echo "WARNING: could not install chromium; the console's browser test will skip"; \
	fi
	@touch $@

test: setup $(BROWSER_STAMP)
	$(PY) -m pytest

demo: setup
	$(VENV)/bin/langmap demo

clean:
	rm -rf $(VENV) build *.egg-info
