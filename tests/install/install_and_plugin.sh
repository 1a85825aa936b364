#!/usr/bin/env bash
# Install, CMake package and plugins, end to end:
#   cmake --install BUILD into a temporary prefix (the current build, not a
#   rebuild), checks the installed layout and that the headers a plugin
#   sees include no FCL/OMPL/Boost; runs the thesis scenarios with the
#   installed sarbench from an empty directory; builds
#   share/sarbench/examples/external_planner against the prefix (only the
#   prefix: no source tree, no package registry); runs its scenario and
#   checks the plugin's rows in results.csv, report and OMPL export, the
#   manifest's plugin record, the seeds (built-ins unchanged, the plugin's
#   version enters its own); bad plugins exit 2 with one line naming them.
# Usage: install_and_plugin.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build="$(cd "$1" && pwd)"
src="$(cd "$2" && pwd)"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
step() { echo "-- $* (${SECONDS}s)"; }

P="$tmp/prefix"
step "install into $P"
cmake --install "$build" --prefix "$P" >/dev/null
S="$P/bin/sarbench"
for f in bin/sarbench lib/libsarbench_core.so lib/libsarbench_reach_backend.so include/sarbench/core/plugin/plugin.hpp \
         include/sarbench/core/plugin/version.hpp include/sarbench/core/planners/planner.hpp \
         lib/cmake/sarbench/sarbenchConfig.cmake lib/cmake/sarbench/sarbenchConfigVersion.cmake \
         lib/cmake/sarbench/sarbenchTargets.cmake share/sarbench/scenarios/schema.json \
         share/sarbench/scenarios/thesis_coverage.json share/sarbench/scenarios/thesis_rrt.json \
         share/sarbench/examples/external_planner/CMakeLists.txt share/man/man1/sarbench.1; do
  [ -e "$P/$f" ] || fail "not installed: $f"
done
if grep -rnE '#\s*include\s*[<"](fcl|ompl|boost|Eigen|nlohmann)/' "$P/include"; then
  fail "installed headers include FCL/OMPL/Boost/Eigen/nlohmann"
fi
grep -A8 "INTERFACE_" "$P/lib/cmake/sarbench/sarbenchTargets.cmake" | grep -i "fcl\|ompl\|boost" >/dev/null &&
  fail "the exported target's interface names FCL, OMPL or Boost"
core_lib="$(ldd "$S" | awk '/libsarbench_core/ {print $3}')"
[ "$(dirname "$(readlink -f "$core_lib")")" = "$P/lib" ] || fail "sarbench does not use the library beside it: $core_lib"
man -l "$P/share/man/man1/sarbench.1" >/dev/null 2>&1 || command -v man >/dev/null || true
version="$("$S" --version | awk '{print $1}')"
[ -n "$version" ] || fail "no version"
[ "$("$S" --data-dir)" = "$P/share/sarbench" ] || fail "--data-dir: $("$S" --data-dir)"

step "installed thesis scenarios from an empty directory"
mkdir "$tmp/empty" && cd "$tmp/empty"
for scenario in "$P"/share/sarbench/scenarios/thesis_*.json; do
  name="$(basename "$scenario" .json)"
  "$S" run "$scenario" --quiet >/dev/null
  [ -s "results/$name/results.csv" ] || fail "no results/$name/results.csv"
  "$S" report "results/$name" >/dev/null
done
[ "$(ls "$tmp/empty/results")" = "$(printf 'thesis_coverage\nthesis_rrt')" ] || fail "unexpected results: $(ls results)"

step "build the example against the installed package"
ex="$tmp/example"
cmake -S "$P/share/sarbench/examples/external_planner" -B "$ex" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$P" -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF >/dev/null
grep -q "^sarbench_DIR:PATH=$P/lib/cmake/sarbench$" "$ex/CMakeCache.txt" || fail "the example did not find the installed package: $(grep sarbench_DIR "$ex/CMakeCache.txt")"
cmake --build "$ex" >/dev/null
plugin="$ex/libstraight_line_planner.so"
# The plugin links libsarbench_core only: FCL and OMPL stay inside it.
link="$(cat "$ex"/CMakeFiles/straight_line_planner.dir/link.txt)"
grep -qi "fcl\|ompl" <<<"$link" && fail "the plugin's link line names FCL or OMPL: $link"
ldd "$plugin" | grep "libsarbench_core" >/dev/null || fail "the plugin does not link libsarbench_core"
[ -f "$plugin" ] || fail "no $plugin"

step "list, validate and run the example scenario"
mkdir "$tmp/run" && cd "$tmp/run"
"$S" planners --plugin "$plugin" | grep '^straight_line_rrt (plugin external_planner@1.0.0): ' >/dev/null || fail "planners does not list the plugin's planner"
"$S" planners --plugin "$plugin" | grep '^  goal_bias = 0.05 in \[0, 1\]: probability of sampling the goal' >/dev/null || fail "planners does not list its parameters"
"$S" planners | grep '^rrt: ' >/dev/null || fail "planners does not list rrt"
"$S" patterns | grep '^parallel_line: ' >/dev/null || fail "patterns does not list parallel_line"
"$S" generators | grep '^forest: ' >/dev/null || fail "generators does not list forest"
"$S" validate "$ex/scenario.json" >/dev/null || fail "validate of the plugin scenario"
"$S" run "$ex/scenario.json" --quiet --save-paths --save-trees >/dev/null
csv=results/external_planner/results.csv
python3 - "$csv" results/external_planner/manifest.json "$plugin" <<'PY' || fail "results or manifest"
import csv, hashlib, json, sys
rows = list(csv.DictReader(open(sys.argv[1])))
by = {}
for r in rows:
    by.setdefault(r["algorithm"], []).append(r)
assert sorted(by) == ["ompl_rrt", "rrt", "straight_line_rrt"], sorted(by)
for a, rs in by.items():
    assert len(rs) == 20, (a, len(rs))
ok = [r for r in by["straight_line_rrt"] if r["status"] == "ok"]
assert len(ok) >= 15, len(ok)
assert all(float(r["path_length_m"]) > 0 for r in ok)
m = json.load(open(sys.argv[2]))
assert len(m["plugins"]) == 1, m["plugins"]
p = m["plugins"][0]
assert p["name"] == "external_planner" and p["version"] == "1.0.0", p
assert p["sha256"] == hashlib.sha256(open(sys.argv[3], "rb").read()).hexdigest(), p
assert p["path"] == sys.argv[3], (p["path"], sys.argv[3])
PY
"$S" report results/external_planner | grep straight_line_rrt >/dev/null || fail "report lacks the plugin planner"
"$S" export ompl results/external_planner --out "$tmp/export.log" >/dev/null
grep -q "geometric_straight_line_rrt" "$tmp/export.log" || fail "OMPL export lacks the plugin planner"
# A plot of a plugin trial rebuilds its scene through the recorded plugin.
"$S" plot reach results/external_planner --trial 0 --out "$tmp/plugin_trial.svg" >/dev/null
grep -q "<svg" "$tmp/plugin_trial.svg" || fail "plot reach of a plugin trial"
# --plugin on the command line is the same as the scenario's list.
python3 - "$ex/scenario.json" "$tmp/cli_plugin.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1])); del s["plugins"]; json.dump(s, open(sys.argv[2], "w"))
PY
"$S" run "$tmp/cli_plugin.json" --plugin "$plugin" --quiet --out cli >/dev/null
cmp <(cut -d, -f1-5 "$csv") <(cut -d, -f1-5 cli/results.csv) || fail "--plugin and \"plugins\" give different trials"

step "seeds: built-ins unchanged by the plugin, the plugin's version enters its own"
python3 - "$ex/scenario.json" "$tmp/builtin_only.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
del s["plugins"]
s["experiments"][0]["planners"] = [p for p in s["experiments"][0]["planners"] if p["name"] != "straight_line_rrt"]
json.dump(s, open(sys.argv[2], "w"))
PY
"$S" run "$tmp/builtin_only.json" --quiet --out builtin >/dev/null
seeds() { awk -F, -v a="$2" 'NR > 1 && $5 == a {print $3, $22}' "$1"; }
for a in rrt ompl_rrt; do
  [ "$(seeds "$csv" $a)" = "$(seeds builtin/results.csv $a)" ] || fail "$a seeds changed by loading a plugin"
done
cmake -S "$P/share/sarbench/examples/external_planner" -B "$tmp/example2" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$P" -DSTRAIGHT_LINE_PLANNER_VERSION=1.0.1 >/dev/null
cmake --build "$tmp/example2" >/dev/null
"$S" run "$tmp/example2/scenario.json" --quiet --out v101 >/dev/null
[ "$(seeds "$csv" rrt)" = "$(seeds v101/results.csv rrt)" ] || fail "rrt seeds depend on the plugin version"
# --resume refuses results written with another plugin (same scenario text).
rc=0
"$S" run "$tmp/example2/scenario.json" --quiet --resume --out results/external_planner >/dev/null 2>"$tmp/resume.err" || rc=$?
[ "$rc" = 2 ] && grep -q "written with plugins external_planner@1.0.0 (sha256 .*), now external_planner@1.0.1" "$tmp/resume.err" ||
  fail "resume with another plugin version: exit $rc: $(cat "$tmp/resume.err")"
"$S" run "$ex/scenario.json" --quiet --resume --out results/external_planner >/dev/null 2>&1 || fail "resume with the same plugin"
[ "$(seeds "$csv" straight_line_rrt)" != "$(seeds v101/results.csv straight_line_rrt)" ] || fail "the plugin version does not enter its seeds"
# And a rerun with the same plugin is identical (deterministic).
"$S" run "$ex/scenario.json" --quiet --out again >/dev/null
cmp <(cut -d, -f1-17 "$csv") <(cut -d, -f1-17 again/results.csv) || fail "a rerun with the plugin differs"

step "bad plugins"
bad="$tmp/bad" && mkdir "$bad"
cc -shared -fPIC -o "$bad/libwrong_abi.so" "$src/tests/install/bad_plugins/wrong_abi.c"
cc -shared -fPIC -o "$bad/libnot_a_plugin.so" "$src/tests/install/bad_plugins/not_a_plugin.c"
c++ -std=c++20 -shared -fPIC -o "$bad/libduplicate.so" "$src/tests/install/bad_plugins/duplicate.cpp" \
  -I"$P/include/sarbench" -L"$P/lib" -lsarbench_core
echo "this is not a shared library" >"$bad/libtext.so"
cp "$plugin" "$bad/libcopy.so"
expect_bad() {  # NAME EXPECTED-TEXT COMMAND...
  local name="$1" text="$2"; shift 2
  local rc=0
  "$@" >"$bad/out" 2>"$bad/err" || rc=$?
  [ "$rc" = 2 ] || fail "$name: exit $rc, expected 2: $(cat "$bad/err")"
  [ "$(wc -l <"$bad/err")" = 1 ] || fail "$name: expected one line on stderr, got: $(cat "$bad/err")"
  grep -q "$text" "$bad/err" || fail "$name: '$text' not in: $(cat "$bad/err")"
  [ -s "$bad/out" ] && fail "$name: wrote to stdout: $(cat "$bad/out")"
  [ -e "results/fail" ] && fail "$name: wrote results"
  echo "   $name: $(cat "$bad/err")"
}
expect_bad missing "nope.so: plugin: no such file" "$S" run "$tmp/cli_plugin.json" --plugin "$bad/nope.so" --out results/fail
expect_bad text "libtext.so: plugin: cannot load it as a shared library" "$S" run "$tmp/cli_plugin.json" --plugin "$bad/libtext.so" --out results/fail
expect_bad not_a_plugin "libnot_a_plugin.so: plugin: not a sarbench plugin" "$S" planners --plugin "$bad/libnot_a_plugin.so"
expect_bad wrong_abi "libwrong_abi.so: plugin: built against sarbench 0.0.1/1, this is sarbench $version/" "$S" run "$tmp/cli_plugin.json" --plugin "$bad/libwrong_abi.so" --out results/fail
expect_bad duplicate "libduplicate.so: plugin: registration of duplicate@0.1 failed: planner 'rrt' is already registered (built in)" "$S" planners --plugin "$bad/libduplicate.so"
expect_bad twice "libcopy.so: plugin: a plugin named \"external_planner\" is already loaded" "$S" planners --plugin "$plugin" --plugin "$bad/libcopy.so"
python3 - "$ex/scenario.json" "$bad/missing_in_scenario.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1])); s["plugins"] = ["libmissing.so"]; json.dump(s, open(sys.argv[2], "w"))
PY
expect_bad scenario_missing "libmissing.so: plugin: no such file" "$S" validate "$bad/missing_in_scenario.json"
expect_bad unknown_planner 'unknown planner \|straight_line_rrt' "$S" validate "$tmp/cli_plugin.json"
# The same plugin twice (same file) is loaded once, not refused.
"$S" run "$ex/scenario.json" --plugin "$plugin" --quiet --out twice >/dev/null || fail "the scenario's plugin given again with --plugin"
step "ok"
