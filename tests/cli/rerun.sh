#!/usr/bin/env bash
# Idempotent reruns (what a requeued or rerun cluster task does):
# `run --resume` on a complete run exits 0, says so and touches nothing;
# `merge --force` into an existing identical output exits 0 with the same
# rows; merging into one of the input shards is refused and loses nothing.
set -uo pipefail
sarbench="$1"
scenario="$2"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
failures=0
check() {  # DESCRIPTION EXPECTED_RC ACTUAL_RC
  if [ "$2" -ne "$3" ]; then
    echo "FAIL: $1: exit code $3, expected $2: $(head -c 300 "$work/err")"
    failures=$((failures + 1))
  fi
}
sum() { md5sum "$@" | cut -d' ' -f1 | tr '\n' ' '; }

"$sarbench" run "$scenario" --out "$work/a" --jobs 2 -q >/dev/null 2>"$work/err"
check "first run" 0 $?
before="$(sum "$work/a/results.csv" "$work/a/manifest.json")"
"$sarbench" run "$scenario" --out "$work/a" --jobs 2 -q --resume >"$work/out" 2>"$work/err"
check "--resume on a complete run" 0 $?
grep -q "^sarbench: the run in $work/a is already complete; nothing to do$" "$work/err" ||
  { echo "FAIL: --resume on a complete run did not say so: $(cat "$work/err")"; failures=$((failures + 1)); }
[ "$(sum "$work/a/results.csv" "$work/a/manifest.json")" = "$before" ] ||
  { echo "FAIL: --resume on a complete run changed results.csv or manifest.json"; failures=$((failures + 1)); }
[ ! -e "$work/a/results.csv.partial" ] || { echo "FAIL: --resume left a partial file"; failures=$((failures + 1)); }

# Still refused: a different scenario (overrides) or shard.
"$sarbench" run "$scenario" --out "$work/a" --seeds 2 -q --resume >/dev/null 2>"$work/err"
check "--resume of a complete run with other --seeds" 2 $?
"$sarbench" run "$scenario" --out "$work/a" --shard 1/2 -q --resume >/dev/null 2>"$work/err"
check "--resume of a complete run as another shard" 2 $?
# Stopped after results.csv was renamed but before the manifest said
# complete: resume validates the rows and completes the run, unchanged.
cp -r "$work/a" "$work/c"
sed -i 's/"status": "complete"/"status": "running"/' "$work/c/manifest.json"
"$sarbench" run "$scenario" --out "$work/c" -q --resume >/dev/null 2>"$work/err"
check "--resume with results.csv but a manifest that is not complete" 0 $?
grep -q '"status": "complete"' "$work/c/manifest.json" || { echo "FAIL: manifest not completed"; failures=$((failures + 1)); }
cmp -s "$work/a/results.csv" "$work/c/results.csv" || { echo "FAIL: completing the run changed results.csv"; failures=$((failures + 1)); }

# Shards, merged, then merged again.
for k in 1 2; do
  "$sarbench" run "$scenario" --out "$work/s$k" --shard "$k/2" --jobs 1 -q >/dev/null 2>"$work/err"
  check "shard $k/2" 0 $?
  "$sarbench" run "$scenario" --out "$work/s$k" --shard "$k/2" --jobs 1 -q --resume >/dev/null 2>"$work/err"
  check "--resume on complete shard $k/2" 0 $?
done
shards="$(sum "$work"/s1/* "$work"/s2/*)"
"$sarbench" merge "$work/s1" "$work/s2" --out "$work/m" 2>"$work/err"
check "merge" 0 $?
cut -d, -f1-3 "$work/m/results.csv" >"$work/m.keys"
cut -d, -f1-3 "$work/a/results.csv" >"$work/a.keys"
cmp -s "$work/m.keys" "$work/a.keys" || { echo "FAIL: merged rows differ from the single run"; failures=$((failures + 1)); }
merged="$(sum "$work/m/results.csv")"
"$sarbench" merge "$work/s1" "$work/s2" --out "$work/m" 2>"$work/err"
check "merge into an existing output without --force" 2 $?
"$sarbench" merge "$work/s1" "$work/s2" --out "$work/m" --force 2>"$work/err"
check "merge --force into an existing identical output" 0 $?
[ "$(sum "$work/m/results.csv")" = "$merged" ] || { echo "FAIL: merge --force changed the rows"; failures=$((failures + 1)); }
[ ! -e "$work/m/results.csv.partial" ] || { echo "FAIL: merge --force left a partial file"; failures=$((failures + 1)); }
"$sarbench" merge "$work/s1" "$work/s2" --out "$work/s1" --force 2>"$work/err"
check "merge --force into one of its inputs" 2 $?
"$sarbench" merge "$work/s1" "$work/s2" --out "$work/s2/." --force 2>"$work/err"
check "merge --force into one of its inputs, spelt differently" 2 $?
[ "$(sum "$work"/s1/* "$work"/s2/*)" = "$shards" ] || { echo "FAIL: a refused merge changed a shard"; failures=$((failures + 1)); }

if [ "$failures" -ne 0 ]; then echo "$failures check(s) failed"; exit 1; fi
echo "1 passed, 0 failed"
