#!/usr/bin/env bash
# The probe of check_core_layers.sh: on a copy of core/ with one include of
# a higher floor added (geometry including coverage), and with a folder
# core/LAYERS does not declare, the check must fail and name the violation;
# on the untouched copy it must pass.
# Usage: core_layers_probe.sh CORE_DIR
set -u
here="$(cd "$(dirname "$0")" && pwd)"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
cp -r "$1" "$tmp/core"
fail=0
if ! bash "$here/check_core_layers.sh" "$tmp/core" >"$tmp/log" 2>&1; then
  echo "FAIL: the untouched copy is refused:"; cat "$tmp/log"; fail=1
fi
# expect_refused WHAT MESSAGE: the check must refuse the copy, saying MESSAGE.
expect_refused() {
  if bash "$here/check_core_layers.sh" "$tmp/core" >"$tmp/log" 2>&1; then
    echo "FAIL: $1 passed the check"; fail=1
  elif grep -q "$2" "$tmp/log"; then
    echo "ok: $1 refused"
  else
    echo "FAIL: refused for another reason:"; cat "$tmp/log"; fail=1
  fi
}
printf '#pragma once\n#include "core/coverage/route.hpp"\n' >"$tmp/core/geometry/layering_probe.hpp"
expect_refused "geometry including coverage" \
  'core/geometry/layering_probe.hpp:2 includes core/coverage/route.hpp: coverage is above geometry'
rm "$tmp/core/geometry/layering_probe.hpp"
mkdir "$tmp/core/undeclared_probe"
expect_refused "an undeclared folder" 'core/undeclared_probe is not declared'
exit $fail
