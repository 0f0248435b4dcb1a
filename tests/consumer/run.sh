#!/usr/bin/env bash
# Usage: run.sh BUILD_DIR SCRATCH_DIR
# Installs the library built in BUILD_DIR into SCRATCH_DIR/prefix, checks that its CMake package
# hands no compile flag or definition to its users, builds tests/consumer as a user would
# (find_package(eldyn)) three times: plain flags, -mavx2 -mfma, and -mavx2 -mfma with
# AddressSanitizer and UndefinedBehaviorSanitizer; runs each on the Panda, and fails unless all
# three print the same numbers, bit for bit.
set -euo pipefail
build="$1" scratch="$2"
here="$(cd "$(dirname "$0")" && pwd)"
rm -rf "$scratch" && mkdir -p "$scratch"
cmake --install "$build" --prefix "$scratch/prefix" >/dev/null
targets="$(cat "$scratch"/prefix/lib*/cmake/eldyn/eldynTargets*.cmake)"
for word in INTERFACE_COMPILE_DEFINITIONS INTERFACE_COMPILE_OPTIONS EIGEN_MAX psabi march; do
  if grep -q "$word" <<<"$targets"; then
    echo "the installed package hands its users '$word':" && grep "$word" <<<"$targets"
    exit 1
  fi
done
flags_plain=""
flags_avx2="-mavx2 -mfma"
flags_asan="-mavx2 -mfma -fsanitize=address,undefined -fno-omit-frame-pointer"
for kind in plain avx2 asan; do
  flags="flags_$kind"
  cmake -S "$here" -B "$scratch/$kind" -DCMAKE_PREFIX_PATH="$scratch/prefix" \
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS="${!flags}" >/dev/null
  cmake --build "$scratch/$kind" >/dev/null
  ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=halt_on_error=1 \
    "$scratch/$kind/consumer" "$here/../../models/panda.urdf" >"$scratch/$kind.txt" 2>"$scratch/$kind.err" ||
    { echo "consumer ($kind: ${!flags}) failed:"; cat "$scratch/$kind.err"; exit 1; }
  echo "consumer ($kind: ${!flags:-no flags}): $(cat "$scratch/$kind.err")"
done
cmp "$scratch/plain.txt" "$scratch/avx2.txt"
cmp "$scratch/plain.txt" "$scratch/asan.txt"
echo "same results, bit for bit, from all three builds ($(wc -l <"$scratch/plain.txt") quantities)"
