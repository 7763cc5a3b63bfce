# neurocore: every set-up step a fresh Debian machine needs, each safe to run twice.
#   make demo   the paper's reproduction: figures, metrics.json and report.md in out/
#   make test   every test: C++ (GoogleTest via ctest) and Python (pytest)
#   make bench  the benchmarks (never part of the tests' pass/fail)

PYTHON ?= python3
VENV   := .venv
VPY    := $(VENV)/bin/python
JOBS   ?= $(shell nproc 2>/dev/null || echo 2)
APT_PACKAGES := libeigen3-dev libgtest-dev libbenchmark-dev
SUDO   := $(shell [ "$$(id -u)" = 0 ] || echo sudo)
SOURCES := $(shell find cpp bindings python -type f -not -name '*.pyc') CMakeLists.txt pyproject.toml
OUT    ?= out

.PHONY: demo test test-cpp test-python bench system-deps clean

demo: $(VENV)/.installed
	$(VENV)/bin/neurocore reproduce --out $(OUT)

test: test-cpp test-python

test-cpp: build/cpp/.configured
	cmake --build build/cpp -j $(JOBS)
	ctest --test-dir build/cpp --output-on-failure -j $(JOBS)

test-python: $(VENV)/.installed
	$(VPY) -m pytest

bench: $(VENV)/.installed build/bench/.configured
	cmake --build build/bench -j $(JOBS)
	$(VPY) bench/run_all.py

# Debian packages: installed only when missing.
system-deps:
	@missing=""; for p in $(APT_PACKAGES); do \
	  dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q "ok installed" || missing="$$missing $$p"; \
	done; \
	if [ -n "$$missing" ]; then \
	  echo "installing Debian packages:$$missing"; \
	  $(SUDO) apt-get update -qq && DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -qq $$missing; \
	fi

$(VENV)/.deps: pyproject.toml | system-deps
	$(PYTHON) -m venv $(VENV)
	$(VPY) -m pip install -q "scikit-build-core>=0.10" "pybind11>=2.12" numpy matplotlib \
	  pytest scipy hypothesis
	touch $@

# Rebuilt only when a source file changed; the CMake build tree in build/ makes it incremental.
$(VENV)/.installed: $(VENV)/.deps $(SOURCES)
	$(VPY) -m pip install -q --no-build-isolation --no-deps .
	touch $@

build/cpp/.configured: CMakeLists.txt | system-deps
	cmake -S . -B build/cpp -G Ninja -DCMAKE_BUILD_TYPE=Release \
	  -DNEUROCORE_BUILD_TESTS=ON -DNEUROCORE_BUILD_EXAMPLES=ON
	touch $@

build/bench/.configured: CMakeLists.txt | system-deps
	cmake -S . -B build/bench -G Ninja -DCMAKE_BUILD_TYPE=Release \
	  -DNEUROCORE_BUILD_TESTS=OFF -DNEUROCORE_BUILD_BENCH=ON -DNEUROCORE_BUILD_EXAMPLES=ON
	touch $@

clean:
	rm -rf build $(VENV) $(OUT)
