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
printf '#pragma once\n#include "core/coverage/route.hpp"\n' >"$tmp/core/geometry/layering_probe.hpp"
if bash "$here/check_core_layers.sh" "$tmp/core" >"$tmp/log" 2>&1; then
  echo "FAIL: geometry including coverage passed the check"; fail=1
elif grep -q 'core/geometry/layering_probe.hpp:2 includes core/coverage/route.hpp: coverage is above geometry' "$tmp/log"; then
  echo "ok: geometry including coverage refused"
else
  echo "FAIL: refused for another reason:"; cat "$tmp/log"; fail=1
fi
rm "$tmp/core/geometry/layering_probe.hpp"
mkdir "$tmp/core/undeclared_probe"
if bash "$here/check_core_layers.sh" "$tmp/core" >"$tmp/log" 2>&1; then
  echo "FAIL: an undeclared folder passed the check"; fail=1
elif grep -q 'core/undeclared_probe is not declared' "$tmp/log"; then
  echo "ok: an undeclared folder refused"
else
  echo "FAIL: refused for another reason:"; cat "$tmp/log"; fail=1
fi
exit $fail
