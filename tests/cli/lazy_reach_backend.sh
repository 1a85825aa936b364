#!/usr/bin/env bash
# FCL and OMPL are loaded only by a process that plans a reach trial:
# `--version`, `plan` of a coverage scenario and a coverage run leave libsarbench_reach_backend.so
# (and libfcl, libompl) unloaded; a reach run loads it, and its results are
# those of a run in worker processes (which load it themselves).
#   lazy_reach_backend.sh SARBENCH SOURCE_DIR
set -uo pipefail
sarbench="$1"
src="$2"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
# The dynamic loader names every object it loads (LD_DEBUG=files, on stderr).
loaded() { grep -oE 'file=[^ ]*(libsarbench_reach_backend|libfcl|libompl)[^ ]*' "$1" | sort -u | tr '\n' ' '; }

LD_DEBUG=files "$sarbench" --version >/dev/null 2>"$work/version.log" || fail "--version failed"
[ -z "$(loaded "$work/version.log")" ] || fail "--version loaded $(loaded "$work/version.log")"
LD_DEBUG=files "$sarbench" plan "$src/scenarios/coverage_sweep.json" >/dev/null 2>"$work/plan.log" || fail "plan failed"
[ -z "$(loaded "$work/plan.log")" ] || fail "plan loaded $(loaded "$work/plan.log")"
LD_DEBUG=files "$sarbench" run "$src/scenarios/thesis_coverage.json" --out "$work/cov" -q >/dev/null 2>"$work/cov.log" ||
  fail "coverage run failed"
[ -z "$(loaded "$work/cov.log")" ] || fail "a coverage run loaded $(loaded "$work/cov.log")"

# The thesis reach scenario, two seeds: its own planners run in this
# process, OMPL's in worker processes (which inherit LD_DEBUG).
LD_DEBUG=files "$sarbench" run "$src/scenarios/thesis_rrt.json" --seeds 2 --out "$work/reach" -q >/dev/null \
  2>"$work/reach.log" || fail "reach run failed: $(grep -v '^ *[0-9]*:' "$work/reach.log" | head -3)"
for lib in libsarbench_reach_backend libfcl libompl; do
  grep -q "file=[^ ]*$lib" "$work/reach.log" || fail "a reach run did not load $lib"
done
rows=$(($(wc -l <"$work/reach/results.csv") - 1))
[ "$rows" -ge 8 ] || fail "reach run: $rows rows"
# Every trial in this process (no workers): the same rows, plan times aside.
SARBENCH_WORKERS=0 "$sarbench" run "$src/scenarios/thesis_rrt.json" --seeds 2 --out "$work/threads" -q >/dev/null \
  2>"$work/err" || fail "reach run in threads failed: $(head -3 "$work/err")"
cmp -s <(cut -d, -f1-20,22- "$work/reach/results.csv") <(cut -d, -f1-20,22- "$work/threads/results.csv") ||
  fail "reach rows differ between worker processes and threads"

[ "$failures" -eq 0 ] && echo "lazy reach backend: all checks passed"
exit $((failures > 0))
