#!/usr/bin/env bash
# The Debian package: cpack -G DEB from the current build into a temporary
# directory, checks its Depends (Debian runtime packages from
# dpkg-shlibdeps), unpacks it with dpkg -x into a temporary root and runs
# the unpacked sarbench (--version, a shipped scenario from an empty
# directory, the example plugin's planner list against the packaged headers).
# Usage: deb_package.sh BUILD_DIR
set -euo pipefail
build="$(cd "$1" && pwd)"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
for tool in cpack dpkg-deb dpkg-shlibdeps file; do
  command -v "$tool" >/dev/null || { echo "SKIP: $tool missing (apt-get install dpkg-dev file)"; exit 77; }
done

start=$SECONDS
(cd "$build" && cpack -G DEB -B "$tmp/pkg" >"$tmp/cpack.log" 2>&1) || { cat "$tmp/cpack.log"; fail "cpack"; }
deb="$(ls "$tmp"/pkg/*.deb)"
echo "-- built $(basename "$deb"): $(stat -c %s "$deb") bytes in $((SECONDS - start)) s"
depends="$(dpkg-deb -f "$deb" Depends)"
echo "-- Depends: $depends"
for d in libompl16 libfcl0.7 libstdc++6 libc6; do
  grep -q "\b$d\b" <<<"$depends" || fail "Depends lacks $d"
done
grep -q "sarbench" <<<"$depends" && fail "Depends names sarbench itself"
contents="$(dpkg-deb -c "$deb")"
for f in usr/bin/sarbench usr/lib/libsarbench_core.so.0.1 usr/lib/libsarbench_reach_backend.so usr/share/man/man1/sarbench.1 \
         usr/share/sarbench/scenarios/thesis_rrt.json usr/lib/cmake/sarbench/sarbenchConfig.cmake; do
  grep -q " \./$f\( \|$\)" <<<"$contents" || fail "no $f in the package"
done

root="$tmp/root"
dpkg -x "$deb" "$root"
S="$root/usr/bin/sarbench"
"$S" --version || fail "--version"
core_lib="$(ldd "$S" | awk '/libsarbench_core/ {print $3}')"
[ "$(dirname "$(readlink -f "$core_lib")")" = "$root/usr/lib" ] || fail "sarbench does not use the library beside it: $core_lib"
[ "$("$S" --data-dir)" = "$root/usr/share/sarbench" ] || fail "--data-dir: $("$S" --data-dir)"
mkdir "$tmp/empty" && cd "$tmp/empty"
"$S" run "$root/usr/share/sarbench/scenarios/thesis_coverage.json" --quiet >/dev/null
rows=$(($(wc -l <results/thesis_coverage/results.csv) - 1))
[ "$rows" -ge 4 ] || fail "thesis_coverage: $rows rows"
"$S" report results/thesis_coverage | grep parallel_line >/dev/null || fail "report"
# Reach trials load FCL and OMPL from beside the packaged core library.
"$S" run "$root/usr/share/sarbench/scenarios/thesis_rrt.json" --seeds 1 --quiet >/dev/null || fail "thesis_rrt"
rows=$(($(wc -l <results/thesis_rrt/results.csv) - 1))
[ "$rows" -ge 8 ] || fail "thesis_rrt: $rows rows"
"$S" planners | grep '^ompl_rrt: ' >/dev/null || fail "planners"
echo "-- ok: $rows rows from the unpacked package"
