#!/usr/bin/env bash
# Every scenario in the bad corpus must be refused with exit code 2, exactly
# one line on stderr naming the file and the expected JSON pointer/problem,
# and no results written.
set -u
sarbench="$1"
corpus="$2"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fail=0
count=0
while IFS=$'\t' read -r file expected; do
  [ -z "$file" ] && continue
  count=$((count + 1))
  for mode in validate run; do
    out="$work/out_$count"
    if [ "$mode" = run ]; then
      "$sarbench" run "$corpus/$file" --out "$out" >"$work/stdout" 2>"$work/stderr"
    else
      "$sarbench" validate "$corpus/$file" >"$work/stdout" 2>"$work/stderr"
    fi
    rc=$?
    lines=$(wc -l <"$work/stderr")
    msg=$(cat "$work/stderr")
    if [ "$rc" -ne 2 ]; then echo "FAIL $file ($mode): exit $rc, expected 2: $msg"; fail=1; continue; fi
    if [ "$lines" -ne 1 ]; then echo "FAIL $file ($mode): $lines stderr lines: $msg"; fail=1; continue; fi
    case "$msg" in *"$file"*) ;; *) echo "FAIL $file ($mode): message does not name the file: $msg"; fail=1; continue;; esac
    case "$msg" in *"$expected"*) ;; *) echo "FAIL $file ($mode): expected '$expected' in: $msg"; fail=1; continue;; esac
    if [ -e "$out" ]; then echo "FAIL $file ($mode): output directory was created"; fail=1; fi
  done
done <"$corpus/expected.tsv"
# A missing file is bad input too.
"$sarbench" run "$corpus/does_not_exist.json" --out "$work/missing" 2>"$work/stderr"
rc=$?
if [ "$rc" -ne 2 ] || ! grep -q "does_not_exist.json" "$work/stderr" || [ -e "$work/missing" ]; then
  echo "FAIL missing file: exit $rc: $(cat "$work/stderr")"; fail=1
fi
echo "$count bad scenarios checked"
[ "$count" -ge 30 ] || { echo "FAIL corpus too small"; fail=1; }
exit $fail
