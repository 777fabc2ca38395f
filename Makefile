# The two commands of the README: `make generate` and `make test`.
PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.installed

.PHONY: setup generate test test-steps check gate diff lint spec-check pytest package bench bench-run bench-build bench-generate fuzz fuzz-run clean snapshots

# Each language beyond Python adds its build, lint and test steps in mk/<lang>.mk:
# it appends its driver build targets to DRIVERS (built before the conformance
# suite runs), any other program the Python tests run to PYTEST_NEEDS, and its own
# test targets to LANG_TESTS.
DRIVERS :=
PYTEST_NEEDS :=
LANG_TESTS :=
FUZZERS := fuzz-python
-include mk/*.mk

# Python writes its compiled modules (__pycache__, ignored by git) even where the environment
# says not to (PYTHONDONTWRITEBYTECODE): without them every test process and every run of the
# generator compiles the generator, the codec and the tests again (3 s of CPU per pytest process).
export PYTHONDONTWRITEBYTECODE :=

# The tools' virtual environment, rebuilt when requirements.txt changes.
$(STAMP): requirements.txt requirements-mavlink.txt
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --disable-pip-version-check -r requirements.txt
	touch $(STAMP)

## setup: find the toolchains the build and tests need, and install what is missing (.ci/setup)
# Quiet and a few milliseconds once everything is there (a stamp in build/). `make test`,
# `make bench` and `make fuzz` run it first, before any build step, then their steps
# (recursively, so that `make -j` cannot start a build before it).
setup:
	@.ci/setup

## generate: regenerate generated/ from the newest spec (sets up .venv first)
generate: $(STAMP)
	$(PY) -m generator generate

## test: everything: spec check, lint, type checks, generator and conformance tests
# The longest chain is the drivers, then pytest (its tests in PYTEST_WORKERS processes,
# pytest-xdist; 1: in its own process). So make test builds the drivers first, then runs
# pytest (its output in build/pytest.log, shown when it ends) beside every other step, those
# side by side too (TEST_JOBS at a time, each step's output kept in one piece). Both halves
# run to the end; make test fails if either failed.
NPROC := $(shell nproc 2>/dev/null || echo 2)
TEST_JOBS ?= $(NPROC)
PYTEST_WORKERS ?= $(NPROC)

test: setup
	@$(MAKE) --no-print-directory -j$(TEST_JOBS) $(STAMP) $(DRIVERS) $(PYTEST_NEEDS)
	@mkdir -p build; \
	$(PYTEST) > build/pytest.log 2>&1 & pytest=$$!; \
	$(MAKE) --no-print-directory -j$(TEST_JOBS) --output-sync=target test-steps; steps=$$?; \
	wait $$pytest; tests=$$?; \
	cat build/pytest.log; \
	[ $$steps -eq 0 ] || echo "make test: a step failed (see above)"; \
	[ $$tests -eq 0 ] || echo "make test: pytest failed (see above, or build/pytest.log)"; \
	[ $$steps -eq 0 ] && [ $$tests -eq 0 ]

# Every step of make test but pytest.
test-steps: $(STAMP) spec-check lint package $(LANG_TESTS)

spec-check: $(STAMP)
	$(PY) -m generator check spec/gcu-v*.yaml

lint: $(STAMP)
	$(PY) -m ruff check --no-cache generator conformance tests bench fuzz tools runtime generated/python generated/sigrok templates/*/filters.py
	$(PY) -m ruff format --no-cache --check generator conformance tests bench fuzz tools runtime generated/python generated/sigrok templates/*/filters.py
	$(PY) -m mypy --strict generator generated/python/xfgcu conformance/drivers/python conformance/harness.py conformance/tools tools/xfgcu_mavlink
	MYPYPATH=tests/stubs $(PY) -m mypy --strict generated/sigrok/xfgcu
	@for f in templates/*/filters.py; do $(PY) -m mypy --strict --no-error-summary $$f || exit 1; done
	$(PY) -m mypy --strict tests/filters

# The generated package must build and install as users will install it.
package: $(STAMP)
	rm -rf build/pkg build/src && mkdir -p build/pkg
	$(PY) -c "import shutil; shutil.copytree('generated/python', 'build/src', ignore=shutil.ignore_patterns('__pycache__'))"
	$(PY) -m pip install --quiet --disable-pip-version-check --no-deps --no-build-isolation --target build/pkg ./build/src
	cd build/pkg && ../../$(PY) -c "import xfgcu, pathlib; assert (pathlib.Path(xfgcu.__file__).parent / 'py.typed').exists(); assert xfgcu.codec.ACCELERATED, 'pip did not build xfgcu._accel'; print('package ok, with its C decoder:', xfgcu.__file__)"

PYTEST = $(PY) -m pytest -q $(if $(filter-out 0 1,$(PYTEST_WORKERS)),-n $(PYTEST_WORKERS) --dist worksteal)
pytest: $(STAMP) $(DRIVERS) $(PYTEST_NEEDS)
	$(PYTEST)

## snapshots: rewrite tests/snapshots/ from the fixture specs (tests/fixtures/specs/) after an intended template change
# Then review `git diff tests/snapshots` and commit it with the change; tests/test_generator_snapshots.py
# compares the renderings with these files byte for byte.
snapshots: $(STAMP)
	UPDATE_SNAPSHOTS=1 $(PY) -m pytest -q tests/test_generator_snapshots.py -k "renders_as_its_snapshot or every_snapshot_folder"

## diff: changelog between two revisions, e.g. `make diff FROM=2.0.5 TO=2.0.6`
diff: $(STAMP)
	@test -n "$(FROM)" -a -n "$(TO)" || { echo "usage: make diff FROM=<revision> TO=<revision>"; exit 2; }
	@$(PY) -m generator diff $(FROM) $(TO)

## gate: a released revision (spec/released.yaml) keeps its wire format; BASE (default HEAD~1) explains a change
BASE ?= HEAD~1
gate: $(STAMP)
	$(PY) -m generator gate --base $(BASE)

## check: the compatibility gate, then regenerate and fail if generated/ differs from what is committed
# --no-cache: the drift check regenerates from scratch, trusting no cache of generator/cache.py.
check: gate
	$(PY) -m generator generate --no-cache
	@if [ -n "$$(git status --porcelain --untracked-files=all -- generated)" ]; then \
		echo "generated/ is out of date with the spec or templates:"; \
		git status --porcelain --untracked-files=all -- generated; \
		git --no-pager diff --stat -- generated; \
		exit 1; \
	fi
	@echo "generated/ matches the spec and templates"

## bench: every language's benchmark against its baselines; writes bench/results.json
bench: setup
	@$(MAKE) --no-print-directory bench-run

# Not the conformance drivers: no benchmark runs them. bench/run.py builds what the benchmarks
# run (bench-build, under -j) beside the Python instruction counts, then times one at a time.
bench-run: $(STAMP) $(ACCEL_SO)
	$(PY) bench/run.py

## bench-build: build what make bench runs (side by side under -j): the C benchmark in both CRC
# builds, the Rust one with both features, the compiled TypeScript package
bench-build: $(STAMP) $(C_OUT)/bench/bench_c_table $(C_OUT)/bench/bench_c_slice8 $(C_OUT)/golden.hex bench-rust-build $(TS_DIR)/.built

## bench-generate: only the `make generate` timings of `make bench` (bench/generate_bench.py), into bench/results.json
bench-generate: $(STAMP)
	$(PY) bench/run.py generate

## fuzz: run every fuzz target for FUZZ_SECONDS each (seed corpus from the conformance vectors)
FUZZ_SECONDS ?= 120
fuzz: setup
	@$(MAKE) --no-print-directory fuzz-run

fuzz-run: $(FUZZERS)

build/fuzz/corpus-seed: $(STAMP) conformance/vectors/packets.yaml fuzz/seed_corpus.py
	rm -rf $@ && $(PY) fuzz/seed_corpus.py $@

fuzz-python: build/fuzz/corpus-seed
	@for target in decode stream; do \
		mkdir -p build/fuzz/python-$$target; \
		$(PY) fuzz/python_fuzz.py $$target build/fuzz/python-$$target build/fuzz/corpus-seed \
			-max_total_time=$(FUZZ_SECONDS) -print_final_stats=1 2> build/fuzz/python-$$target.log \
			|| { tail -30 build/fuzz/python-$$target.log; exit 1; }; \
		echo "python $$target: $$(grep -h 'stat::number_of_executed_units' build/fuzz/python-$$target.log | tr -s ' ' | cut -d' ' -f2) executions, no crash"; \
	done

clean:
	rm -rf build .pytest_cache .mypy_cache .ruff_cache
