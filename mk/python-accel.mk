# The optional C decoder of the Python package: generated/python/xfgcu/_accel.c (a copy of
# runtime/python/xfgcu/_accel.c), built in place beside its source, where the tests and tools
# import it; pip builds the same file when it installs the package (ext-modules in pyproject.toml).
#
#   make python-accel       the extension module (pytest and make bench need it)
#   make python-accel-test  gcc and clang -Werror on it, and tests/test_accel.py once more with
#                           the module built under AddressSanitizer + UndefinedBehaviorSanitizer
#                           (-s: a sanitizer report goes to stderr, which pytest would keep)
#
# The generator leaves the built module alone (generator/cache.py: a file a build wrote), and git
# ignores it.
ACCEL_SRC := generated/python/xfgcu/_accel.c
# The interpreter .venv is made from: the same headers and file name as .venv/bin/python's. The file
# name is needed to read the rules (one interpreter start per make); the headers only by a recipe.
ACCEL_SUFFIX := $(shell $(PYTHON) -c 'import sysconfig; print(sysconfig.get_config_var("EXT_SUFFIX"))' 2>/dev/null)
ACCEL_PYINC = $(shell $(PYTHON) -c 'import sysconfig; print(sysconfig.get_paths()["include"])')
ACCEL_SO := generated/python/xfgcu/_accel$(ACCEL_SUFFIX)
ACCEL_WARN := -std=c11 -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Wcast-align -Werror
ACCEL_OUT := build/python-accel

PYTEST_NEEDS += $(ACCEL_SO)
LANG_TESTS += python-accel-test

.PHONY: python-accel python-accel-test

python-accel: $(ACCEL_SO)

$(ACCEL_SO): $(ACCEL_SRC)
	$(C_GCC) $(ACCEL_WARN) -O2 -fPIC -shared -I$(ACCEL_PYINC) $< -o $@

# The sanitized module goes into a copy of the package; the test runs against that copy, with
# the sanitizers' runtime preloaded into the interpreter (which was not built with them), and
# every Python object in a malloc block of its own (PYTHONMALLOC=malloc), where AddressSanitizer
# sees a read past its end.
python-accel-test: $(STAMP) $(ACCEL_SO)
	$(C_CLANG) $(ACCEL_WARN) -fsyntax-only -I$(ACCEL_PYINC) $(ACCEL_SRC)
	rm -rf $(ACCEL_OUT) && mkdir -p $(ACCEL_OUT)
	cp -r generated/python/xfgcu $(ACCEL_OUT)/xfgcu
	rm -f $(ACCEL_OUT)/xfgcu/_accel*.so
	$(C_GCC) $(ACCEL_WARN) -O1 -g $(C_SAN) -fPIC -shared -I$(ACCEL_PYINC) $(ACCEL_SRC) -o $(ACCEL_OUT)/xfgcu/_accel$(ACCEL_SUFFIX)
	LD_PRELOAD="$$($(C_GCC) -print-file-name=libasan.so) $$($(C_GCC) -print-file-name=libubsan.so)" \
		ASAN_OPTIONS=detect_leaks=0 PYTHONMALLOC=malloc XFGCU_PACKAGE_DIR=$(ACCEL_OUT) \
		$(PY) -m pytest -q -s -p no:cacheprovider tests/test_accel.py
