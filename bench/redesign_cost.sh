#!/usr/bin/env bash
# What the redesign (issue 9) costs the runner, on the same work.
#
# Three builds of `sarbench` on bench/sweeps/distinct_5e4_one_battery.json
# (5 x 10^4 distinct coverage configurations, every mission on one battery,
# so every trial is one that 0.1.0 flies too):
#   release   0.1.0 as it was before the redesign (commit ad51dae);
#   same-work this tree with bench/redesign_cost.patch applied: the metric
#             sets 0.1.0 does not compute (the exact coverage figures, the
#             energy integration and the battery check) taken out, for this
#             measurement only; their columns stay, empty or zero;
#   now       this tree as it is.
# "same-work" against "release" is the redesign's own cost; "now" against
# "same-work" is what the new metrics cost.
#
# Prints callgrind's instruction count of each (whole process, --jobs 1;
# deterministic, so it settles what noisy wall times cannot) when valgrind
# is installed, then medians (and quartiles) of process CPU time and wall
# time over RUNS alternated runs at --jobs 2 (runs alternate so that a busy
# machine slows all three alike). Builds in a temporary directory (about
# 10 minutes on 2 cores; ccache helps), which it removes.
#   bench/redesign_cost.sh [RUNS]      (default 15)
set -euo pipefail
runs="${1:-15}"
here="$(cd "$(dirname "$0")" && pwd)"
repo="$(cd "$here/.." && pwd)"
release=ad51dae
sweep="$repo/bench/sweeps/distinct_5e4_one_battery.json"
work="$(mktemp -d)"
cleanup() {
  git -C "$repo" worktree remove --force "$work/release" >/dev/null 2>&1 || true
  git -C "$repo" worktree remove --force "$work/same-work" >/dev/null 2>&1 || true
  rm -rf "$work"
}
trap cleanup EXIT

git -C "$repo" cat-file -e "$release^{commit}" 2>/dev/null ||
  { echo "redesign_cost: commit $release (0.1.0) is not in this clone's history" >&2; exit 2; }
git -C "$repo" worktree add --detach -q "$work/release" "$release"
git -C "$repo" worktree add --detach -q "$work/same-work" HEAD
# The working tree's own changes go into the measured trees too.
git -C "$repo" diff HEAD | git -C "$work/same-work" apply --allow-empty
git -C "$work/same-work" apply --check "$repo/bench/redesign_cost.patch" ||
  { echo "redesign_cost: bench/redesign_cost.patch no longer applies; update it to this tree" >&2; exit 2; }
git -C "$work/same-work" apply "$repo/bench/redesign_cost.patch"

build() {  # build SOURCE_DIR: the Release sarbench executable (its log shown if it fails)
  { cmake -S "$1" -B "$1/build" -DCMAKE_BUILD_TYPE=Release && cmake --build "$1/build" -j "$(nproc)" --target sarbench; } \
    >"$1/build.log" 2>&1 || { tail -30 "$1/build.log" >&2; exit 1; }
}
echo "building 0.1.0 ($release) and the same-work tree in $work" >&2
export CCACHE_BASEDIR="$work"
build "$work/release"
build "$work/same-work"
declare -A bin=([release]="$work/release/build/sarbench" [same-work]="$work/same-work/build/sarbench"
                [now]="$repo/build/sarbench")
[ -x "${bin[now]}" ] || { echo "redesign_cost: build this tree first (.ci/setup build)" >&2; exit 2; }
labels=(release same-work now)

if command -v valgrind >/dev/null; then
  for l in "${labels[@]}"; do
    rm -rf "$work/out"
    valgrind --tool=callgrind --callgrind-out-file=/dev/null "${bin[$l]}" run "$sweep" --jobs 1 --out "$work/out" \
      2>&1 >/dev/null | awk -v l="$l" '/refs:/ {gsub(",", "", $NF); printf "%-10s %.3f G instructions (--jobs 1)\n", l, $NF / 1e9}'
  done
fi

declare -A cpu wall
TIMEFORMAT='%R %U %S'
for ((i = 0; i < runs; i++)); do
  for l in "${labels[@]}"; do
    rm -rf "$work/out"
    t=$( { time "${bin[$l]}" run "$sweep" --jobs 2 --out "$work/out" >/dev/null 2>&1; } 2>&1 )
    read -r real user sys <<<"$t"
    wall[$l]+="$(echo "$real * 1000" | bc) "
    cpu[$l]+="$(echo "($user + $sys) * 1000" | bc) "
  done
done
median() {
  tr ' ' '\n' | grep . | sort -n |
    awk '{a[NR] = $1} END {printf "%.0f ms (quartiles %.0f, %.0f)", a[int((NR + 1) / 2)], a[int((NR + 3) / 4)], a[int((3 * NR + 1) / 4)]}'
}
for l in "${labels[@]}"; do
  printf '%-10s --jobs 2, %d runs: CPU %s, wall %s\n' "$l" "$runs" "$(median <<<"${cpu[$l]}")" "$(median <<<"${wall[$l]}")"
done
