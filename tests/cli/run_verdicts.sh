#!/usr/bin/env bash
# What a run says about itself: a run with no ok trial exits 1 and says so;
# --dry-run is `plan`; a speed above the profile's maximum is a one-line
# warning naming the value and the likely slip (km/h typed as m/s).
set -u
sarbench="$1"
data="$2"  # tests/data
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fail=0

# 1. Every trial crashes (debug_fault, SIGSEGV in its worker): exit 1.
SARBENCH_DEBUG_PLANNERS=1 "$sarbench" run "$data/all_fail.json" --out "$work/all_fail" -q >/dev/null 2>"$work/err"
rc=$?
if [ "$rc" -ne 1 ] || ! grep -q "no trial ended ok" "$work/err" || [ ! -f "$work/all_fail/results.csv" ]; then
  echo "FAIL all-error run: exit $rc: $(cat "$work/err")"; fail=1
else echo "ok all-error run: exit 1: $(tail -1 "$work/err")"; fi

# 2. --dry-run prints the plan and runs nothing.
"$sarbench" plan "$data/full_disk.json" >"$work/plan" 2>&1
"$sarbench" run --dry-run "$data/full_disk.json" --out "$work/dry" >"$work/dry_out" 2>&1
rc=$?
if [ "$rc" -ne 0 ] || ! cmp -s "$work/plan" "$work/dry_out" || [ -e "$work/dry" ]; then
  echo "FAIL --dry-run: exit $rc: $(head -3 "$work/dry_out")"; fail=1
else echo "ok --dry-run: the plan, nothing run"; fi

# 3. 36 "m/s" (km/h meant) over the profile's 12 m/s: one warning line.
"$sarbench" plan "$data/full_disk.json" --set /experiments/0/speed_m_s=36 >/dev/null 2>"$work/err"
rc=$?
if [ "$rc" -ne 0 ] || [ "$(wc -l <"$work/err")" -ne 1 ] ||
   ! grep -q "/experiments/0/speed_m_s: speed_m_s 36 is above the vehicle's maximum 12 m/s.*km/h typed as m/s" "$work/err"; then
  echo "FAIL speed warning: exit $rc: $(cat "$work/err")"; fail=1
else echo "ok speed warning: $(cat "$work/err")"; fi
[ "$fail" -eq 0 ] && echo "1 passed, 0 failed"
exit $fail
