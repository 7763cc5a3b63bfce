# neurocore: every set-up step a fresh Debian machine needs, each safe to run twice.
#   make demo   the paper's reproduction: figures, metrics.json and report.md in out/
#   make test   every test: C++ (GoogleTest via ctest), Python (pytest), the docs build,
#               the wheel installed into a fresh venv
#   make wheel  a manylinux wheel in dist/
#   make docs   the documentation (API reference, theory) as HTML in build/docs
#   make bench  the benchmarks (never part of the tests' pass/fail)
#   make bench-studies  the robots and benchmark studies' wall time against b59406b (20-40 min)

PYTHON ?= python3
VENV   := .venv
VPY    := $(VENV)/bin/python
JOBS   ?= $(shell nproc 2>/dev/null || echo 2)
APT_PACKAGES := libeigen3-dev libgtest-dev libbenchmark-dev clang-format
SUDO   := $(shell [ "$$(id -u)" = 0 ] || echo sudo)
SOURCES := $(shell find cpp bindings python -type f -not -name '*.pyc') CMakeLists.txt pyproject.toml
OUT    ?= out
# RobotArm (URDF robots through Pinocchio), optional: the build enables it when it finds these.
# pin (Pinocchio's Python bindings) only cross-checks RobotArm in the tests.
ROBOT_PACKAGES ?= "libpinocchio>=4.1,<5" cmeel-urdfdom-headers "example-robot-data>=4" pin
# MujocoArm (MJCF/URDF robots through MuJoCo), optional: PyPI's mujoco-core ships the C library
# and headers the build links (the `mujoco` extra of pyproject.toml; not `mujoco`, which adds
# the viewer's packages).
MUJOCO_PACKAGES ?= "mujoco-core>=4.2,<4.3"

.PHONY: demo test lint format test-cpp test-python test-fuzz test-sanitize docs bench benchmark \
  bench-studies instructions soak \
  mutants stubs wheel wheel-check \
  system-deps clean

demo: $(VENV)/.installed
	$(VENV)/bin/neurocore reproduce --out $(OUT)

# wheel-check last: about 40 s (the wheel packs the already-built tree, pip installs the extras
# from its cache); it shares build/cpp with test-cpp, so run `make test` without -j
test: lint test-cpp test-python docs test-fuzz test-sanitize wheel-check

# C++ formatting is checked, not applied: `make format` applies it
CXX_SOURCES = $(shell git ls-files 'cpp/*.hpp' 'cpp/*.cpp' 'bindings/*.hpp' 'bindings/*.cpp' \
  'tests/*.hpp' 'tests/*.cpp' 'examples/*.hpp' 'examples/*.cpp' 'bench/*.hpp' 'bench/*.cpp' 2>/dev/null)
lint: $(VENV)/.deps | system-deps
	$(VPY) -m ruff check python tests bench bindings docs/tutorials
	clang-format --dry-run --Werror $(CXX_SOURCES)

format: | system-deps
	clang-format -i $(CXX_SOURCES)

test-cpp: $(VENV)/.installed
	$(CPP_TESTS_ON)
	cmake --build build/cpp -j $(JOBS)
	ctest --test-dir build/cpp --output-on-failure -j $(JOBS)

# pytest-xdist spreads the tests over $(JOBS) processes (each test is one process's work)
test-python: $(VENV)/.installed
	$(VPY) -m pytest -n $(JOBS)

# The documentation as HTML in build/docs: the API reference (autodoc imports the installed
# package and its compiled module), the theory and the tutorial notebooks (myst-nb executes
# them, a few seconds); any Sphinx warning fails the build.
docs: $(VENV)/.installed $(VENV)/.docs-deps
	$(VPY) -m sphinx -b html -W --keep-going -E -q docs build/docs

# Sphinx and its extensions: the `docs` extra of pyproject.toml, read from there.
$(VENV)/.docs-deps: $(VENV)/.deps pyproject.toml
	$(VPY) -c 'import tomllib; print("\n".join(tomllib.load(open("pyproject.toml", "rb"))["project"]["optional-dependencies"]["docs"]))' \
	  > $(VENV)/docs-requirements.txt
	$(VPY) -m pip install -q -r $(VENV)/docs-requirements.txt
	touch $@

# atheris fuzzes, for a bounded time each (60 s in all): the configuration entry points through
# the bindings (fuzz_config.py), and the public Python API, TOML files, the command line and
# result files with hostile values (fuzz_api.py). A crash, a signal or a broken contract fails.
FUZZ_SECONDS ?= 30
test-fuzz: $(VENV)/.installed $(VENV)/.fuzz-deps
	mkdir -p build/fuzz/corpus build/fuzz/corpus-api
	$(VPY) tests/fuzz/fuzz_config.py -max_total_time=$(FUZZ_SECONDS) -seed=1 -print_final_stats=1 \
	  -artifact_prefix=build/fuzz/ build/fuzz/corpus
	$(VPY) tests/fuzz/fuzz_api.py -max_total_time=$(FUZZ_SECONDS) -seed=1 -print_final_stats=1 \
	  -rss_limit_mb=4096 -artifact_prefix=build/fuzz/api- build/fuzz/corpus-api

$(VENV)/.fuzz-deps: $(VENV)/.deps
	$(VPY) -m pip install -q atheris
	touch $@

# The C++ tests and the Python tests again, on a core built with AddressSanitizer and
# UndefinedBehaviorSanitizer (any finding aborts). Python loads the sanitized extension from
# build/asan/pkg with the ASan runtime preloaded; the path is absolute because the tests run
# examples and the CLI in subprocesses from temporary folders, which must load it too.
# libstdc++ is preloaded too: ASan must find __cxa_throw when it starts, before Python loads it
ASAN_RT := $(shell $(CXX) -print-file-name=libasan.so 2>/dev/null) \
           $(shell $(CXX) -print-file-name=libstdc++.so 2>/dev/null)
SAN_ENV := ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
test-sanitize: build/asan/.configured
	cmake --build build/asan -j $(JOBS)
	$(SAN_ENV) ctest --test-dir build/asan --output-on-failure -j $(JOBS)
	rm -rf build/asan/pkg && mkdir -p build/asan/pkg
	cp -r python/neurocore build/asan/pkg/ && cp build/asan/bindings/_core*.so build/asan/pkg/neurocore/
	cd build/asan && $(SAN_ENV) LD_PRELOAD="$(ASAN_RT)" PYTHONPATH=$(abspath build/asan/pkg) \
	  ../../$(VPY) -m pytest -p no:cacheprovider -q -x -n $(JOBS) ../../tests/python \
	  $(foreach t,$(SANITIZE_SKIP),--ignore=../../tests/python/$(t).py) \
	  -k "not reproduce and not studies and not sweep"

# Left out of the sanitized run (they all run in test-python): the long pure-Python oracles
# and claim runs, the command line, examples, README, packaging and the tutorial notebooks
# (in a Jupyter kernel) in subprocesses, and the studies. They reach the bindings through the same calls the in-process tests make, and
# under ASan they would take most of the stage's time.
SANITIZE_SKIP := test_against_numpy test_claims test_cli test_cli_contract test_cli_outputs \
  test_examples test_readme test_packaging test_import_cost test_interrupt_pool test_stubs \
  test_mutants_apply test_study_robots test_study_benchmark test_studies test_notebooks

# -O1 -g1 (line tables, which the sanitizers' reports need), not -O2 -g: the sanitized build
# compiles in half the time (the stage's longest part); -O1 is what ASan's documentation suggests
build/asan/.configured: CMakeLists.txt $(VENV)/.deps | system-deps
	cmake -S . -B build/asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DNEUROCORE_SANITIZE=ON \
	  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
	  -DNEUROCORE_BUILD_TESTS=ON -DNEUROCORE_BUILD_PYTHON=ON -DPython_EXECUTABLE=$(abspath $(VPY)) \
	  -Dpybind11_DIR=$$($(VPY) -m pybind11 --cmakedir)
	touch $@

# Not part of `make test`: the randomized robustness program at a million cases and a random
# seed (about 40 min on one core); a failure prints the --case-seed that reruns it.
SOAK_CASES ?= 1000000
soak: $(VENV)/.installed
	$(CPP_TESTS_ON)
	cmake --build build/cpp -j $(JOBS) --target neurocore_robustness
	build/cpp/tests/cpp/neurocore_robustness --cases $(SOAK_CASES) --seed $$(od -An -N4 -tu4 /dev/urandom | tr -d ' ')

# Not part of `make test`: applies each mutant of tests/mutants.py to a copy of the tree,
# rebuilds, runs the suites and reports which mutants survived (every one must be killed).
mutants: $(VENV)/.installed
	$(VPY) tests/mutants.py --python $(abspath $(VPY))

# Not part of `make test`: the benchmark study (every controller, three arms, eight conditions;
# several minutes on 2 cores), then its summary copied to docs/benchmark/summary.md and its
# headline into the README's block, which tests keep equal (commit both).
benchmark: $(VENV)/.installed
	$(VENV)/bin/neurocore study benchmark --out $(OUT)/studies/benchmark
	$(VPY) -c 'import sys; from neurocore.studies import benchmark; benchmark.publish(sys.argv[1])' \
	  $(OUT)/studies/benchmark

bench: $(VENV)/.installed build/bench/.configured
	cmake --build build/bench -j $(JOBS)
	$(VPY) bench/run_all.py

# Not part of `make bench` (a few minutes under valgrind): instructions per control tick and per
# closed-loop tick, this tree against the commit before the one-family change (OLD), counted by
# callgrind, so that the comparison holds on a loaded machine; writes
# docs/performance/instructions.md. Builds both trees itself in build/instructions.
OLD ?= 8377d5f
instructions: | system-deps
	$(PYTHON) bench/instructions.py --old $(OLD) --jobs $(JOBS) --write

# Not part of `make bench` (20 to 40 minutes on 2 cores): the robots study, the benchmark's runs
# of STUDY_OLD (the same set on both trees) and the whole benchmark study, timed with this tree
# and with STUDY_OLD (a commit, built in a worktree under build/study_speed, or a checkout with
# its venv), interleaved; writes docs/performance/studies.md (bench/study_speed.py).
STUDY_OLD ?= b59406b
bench-studies: $(VENV)/.installed
	NEUROCORE_BENCH_MAKE=1 $(VPY) bench/study_speed.py $(STUDY_OLD) --jobs $(JOBS) --write

# Debian packages: installed only when missing.
system-deps:
	@missing=""; for p in $(APT_PACKAGES); do \
	  dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q "ok installed" || missing="$$missing $$p"; \
	done; \
	if [ -n "$$missing" ]; then \
	  echo "installing Debian packages:$$missing"; \
	  $(SUDO) apt-get update -qq && DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -qq $$missing; \
	fi

# imageio: Gymnasium's MuJoCo environments import it (its `mujoco` extra, whose PyPI `mujoco`
# the viewer's packages come with, is not installed); `make bench` times their Reacher-v5
$(VENV)/.deps: pyproject.toml Makefile | system-deps
	$(PYTHON) -m venv $(VENV)
	$(VPY) -m pip install -q "scikit-build-core>=0.11" "pybind11>=2.12" "cmeel-eigen>=3.4,<3.5" \
	  numpy matplotlib tomli-w pytest pytest-xdist nbclient ipykernel scipy hypothesis tqdm pandas tabulate xarray "dask[distributed]" ruff \
	  mypy "pybind11-stubgen==3.0.0" "gymnasium>=1.0" imageio $(ROBOT_PACKAGES) $(MUJOCO_PACKAGES)
	touch $@

# Rebuilt only when a source file changed; the CMake build tree makes it incremental. One tree,
# build/cpp, serves the package and the C++ tests: pip builds the package in it (tests off, as
# pyproject.toml sets), and CPP_TESTS_ON turns the tests and examples on in the same tree (its
# cache keeps pip's compiler, Release and the venv's Python, where CMake finds libpinocchio), so
# the core is compiled once for both; each side's reconfigure only adds or drops targets.
$(VENV)/.installed: $(VENV)/.deps $(SOURCES)
	$(VPY) -m pip install -q --no-build-isolation --no-deps -C build-dir=build/cpp .
	touch $@

# A wheel in dist/ that installs in seconds, on this machine or another Linux of the same CPU
# architecture and a glibc at least as new as its manylinux tag: pip packs it from the build tree
# the venv's install uses (build/cpp, so after `make demo` or `make test` nothing recompiles),
# and auditwheel repairs it into a manylinux wheel (it checks the symbols the extensions use
# against the manylinux policies and names the oldest one they satisfy). --exclude keeps
# Pinocchio's and MuJoCo's shared libraries (and Boost's and urdfdom's, which libpinocchio
# brings) out of the wheel: the `robots` and `mujoco` extras install them from their own wheels
# (libpinocchio, mujoco-core), where the extensions' RUNPATH finds them ($ORIGIN/../cmeel.prefix/lib,
# $ORIGIN/../mujoco); grafted copies would add tens of MB and could differ from the copy that
# `import pinocchio` or `import mujoco` loads into the same process.
WHEEL_EXCLUDE := libpinocchio_*.so* libboost_*.so* liburdfdom_*.so* libconsole_bridge.so* \
  libcoal*.so* libmujoco.so*
wheel: $(VENV)/.installed $(VENV)/.wheel-deps
	rm -rf build/wheel && mkdir -p build/wheel dist && rm -f dist/neurocore-*.whl
	$(VPY) -m pip wheel -q --no-build-isolation --no-deps -C build-dir=build/cpp -w build/wheel .
	PATH="$(abspath $(VENV))/bin:$$PATH" auditwheel repair -w dist $(foreach l,$(WHEEL_EXCLUDE),--exclude '$(l)') \
	  build/wheel/neurocore-*.whl
	@ls dist/neurocore-*.whl

$(VENV)/.wheel-deps: $(VENV)/.deps
	$(VPY) -m pip install -q auditwheel patchelf
	touch $@

# The wheel of `make wheel` installed as a user would, into a fresh virtual environment with
# the robots and mujoco extras (their wheels come from the package index, or pip's cache), then
# tests/wheel_check.py there: the extensions load from that environment (not this tree) and run
# the paper's arm, a UR5 through Pinocchio and the two-link MJCF through MuJoCo.
wheel-check: wheel
	rm -rf build/wheel-venv && $(PYTHON) -m venv build/wheel-venv
	build/wheel-venv/bin/pip install -q "$$(ls dist/neurocore-*.whl)[robots,mujoco]"
	cd build && wheel-venv/bin/python ../tests/wheel_check.py

CPP_TESTS_ON = cmake -S . -B build/cpp -DNEUROCORE_BUILD_TESTS=ON -DNEUROCORE_BUILD_EXAMPLES=ON >/dev/null

build/bench/.configured: CMakeLists.txt $(VENV)/.deps | system-deps
	cmake -S . -B build/bench -G Ninja -DCMAKE_BUILD_TYPE=Release \
	  -DNEUROCORE_BUILD_TESTS=OFF -DNEUROCORE_BUILD_BENCH=ON -DNEUROCORE_BUILD_EXAMPLES=ON \
	  -DPython_EXECUTABLE=$(abspath $(VPY)) -Dpybind11_DIR=$$($(VPY) -m pybind11 --cmakedir)
	touch $@

# Regenerates the extensions' type stubs after a binding change (commit the result; the tests
# fail while the committed stubs differ from what the build generates: tests/python/test_stubs.py).
stubs: $(VENV)/.installed
	rm -rf build/stubs && mkdir -p build/stubs
	$(VPY) bindings/stub_signatures.py --generate build/stubs > build/stubs/files.txt
	cd build/stubs && cp --parents $$(cat files.txt) ../../python/

clean:
	rm -rf build $(VENV) $(OUT)
