#!/usr/bin/env bash
# What the C codec's steps (mk/c.mk) need on a fresh Debian machine: gcc and clang (warning
# builds, sanitizers via gcc's libasan/libubsan), clang's libFuzzer, ASan and UBSan runtimes
# (libclang-rt-14-dev: make fuzz-c), the Cortex-M cross compiler with newlib, CMake for the
# consumer build, and valgrind (callgrind instruction counts: make bench-c). Idempotent; run
# by .ci/setup (make setup), or alone (as root, or with a sudo that asks no password).
set -euo pipefail
source "$(dirname "$0")/lib.bash"
need_apt make make "the build itself"
need_apt gcc gcc "C codec: the sanitized tests, the conformance driver and the example (mk/c.mk)"
need_apt libc6-dev - "C codec: the C library headers gcc and clang build against"
need_apt clang clang "C codec: the clang -Werror builds, and the libFuzzer targets of make fuzz"
need_apt libclang-rt-14-dev - "C codec: clang's libFuzzer, ASan and UBSan runtimes (make fuzz-c)"
need_apt gcc-arm-none-eabi arm-none-eabi-gcc "C codec: the Cortex-M4 build, its size and worst-case stack (c-size)"
need_apt libnewlib-arm-none-eabi - "C codec: the C library of the Cortex-M4 build"
need_apt binutils-arm-none-eabi arm-none-eabi-size "C and Rust: the Cortex-M4 sizes (c-size, rust-size)"
need_apt cmake cmake "C codec: the CMake consumer build of tests/c/cmake"
need_apt valgrind valgrind "the callgrind instruction counts of make bench"
show_version gcc --version
show_version clang --version
show_version arm-none-eabi-gcc --version
show_version cmake --version
show_version valgrind --version
setup_main "$@"
