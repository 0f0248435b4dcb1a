#!/usr/bin/env bash
# Usage: check_kernel_symbols.sh TAG OBJECT...
# Fails when a kernel object of variant TAG defines a weak (shared, mergeable) symbol outside
# the namespaces of its instruction set (eldyn::kernels::TAG, eldyn::packed::TAG,
# eldyn::joint::TAG, eldyn::math::TAG): the linker would then pick one copy for every variant.
# NM: the nm to read the objects with (a cross toolchain's for a cross build), nm by default.
set -euo pipefail
nm="${NM:-nm}"
tag="$1"
shift
bad=$("$nm" -C --defined-only "$@" | awk '$2 ~ /^[WVu]$/' | cut -d' ' -f3- |
      grep -v -E "^(eldyn::(kernels|packed|joint|math)::${tag}::|typeinfo|vtable|guard variable)" || true)
if [ -n "$bad" ]; then
  echo "kernel variant ${tag}: weak symbols outside its namespace:"
  echo "$bad"
  exit 1
fi
echo "kernel variant ${tag}: $("$nm" --defined-only "$@" | wc -l) symbols, none shared with another variant"
