#!/usr/bin/env bash
# The documented CSV column table (docs/columns.md) is the code's: the block between the
# columns markers must equal `sarbench columns` (generated from
# result_format/columns.def). Regenerate the block with `sarbench columns`.
set -u
sarbench="$1"
readme="$2"
want="$(mktemp)"
have="$(mktemp)"
trap 'rm -f "$want" "$have"' EXIT
"$sarbench" columns >"$want" || { echo "FAIL: sarbench columns exited $?"; exit 1; }
sed -n '/^<!-- columns:begin -->$/,/^<!-- columns:end -->$/p' "$readme" | sed '1d;$d' >"$have"
[ -s "$have" ] || { echo "FAIL: no columns block in $readme"; exit 1; }
if diff -u "$have" "$want"; then
  echo "$(basename "$readme") column table matches the code ($(($(wc -l <"$want") - 2)) columns)"
else
  echo "FAIL: $readme column table differs from \`sarbench columns\` (diff above: - $(basename "$readme"), + code)"
  exit 1
fi
