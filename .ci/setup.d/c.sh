#!/usr/bin/env bash
# What the C codec's steps (mk/c.mk) need on a fresh Debian machine, as root:
# gcc and clang (warning builds, sanitizers via gcc's libasan/libubsan), clang's libFuzzer,
# ASan and UBSan runtimes (libclang-rt-14-dev: make fuzz-c), the Cortex-M cross compiler with
# newlib, CMake for the consumer build, and valgrind (callgrind instruction counts: make
# bench-c). Idempotent.
set -euo pipefail
packages=(make gcc libc6-dev clang libclang-rt-14-dev gcc-arm-none-eabi libnewlib-arm-none-eabi binutils-arm-none-eabi cmake valgrind)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ "${#missing[@]}" -gt 0 ]; then
  export DEBIAN_FRONTEND=noninteractive
  apt-get update
  apt-get install -y --no-install-recommends "${missing[@]}"
fi
gcc --version | head -n 1
clang --version | head -n 1
arm-none-eabi-gcc --version | head -n 1
cmake --version | head -n 1
valgrind --version
