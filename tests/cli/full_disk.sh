#!/usr/bin/env bash
# Every writer against a full disk (a small tmpfs, filled): exit 1, one
# error line with the errno text, and no file left at the target (nor its
# temporary). And a run whose CSV header meets ENOSPC is completed by
# --resume once there is space again. Needs root (mount); skips otherwise.
set -u
sarbench="$1"
scenario="$2"  # a small coverage scenario with a geographic origin
work="$(mktemp -d)"
disk="$work/disk"
mkdir -p "$disk"
cleanup() { mountpoint -q "$disk" && umount "$disk"; rm -rf "$work"; }
trap cleanup EXIT
if ! mount -t tmpfs -o size=64k tmpfs "$disk" 2>/dev/null; then
  if [ -n "${CI:-}" ]; then echo "FAIL: cannot mount a tmpfs in CI (run as root)"; exit 1; fi
  echo "SKIP: cannot mount a tmpfs here (needs root): the full-disk writers are not checked"
  exit 0
fi
fail=0
fill() { dd if=/dev/zero of="$disk/fill" bs=4k >/dev/null 2>&1; sync; }

"$sarbench" run "$scenario" --out "$work/res" --save-paths -q >/dev/null 2>"$work/err" || { echo "FAIL reference run: $(cat "$work/err")"; exit 1; }
fill
check() {  # name target command...
  local name="$1" target="$2"; shift 2
  "$@" >/dev/null 2>"$work/err"
  local rc=$?
  local left
  left=$(cd "$disk" && ls -A | grep -v '^fill$' | tr '\n' ' ')
  if [ "$rc" -ne 1 ]; then echo "FAIL $name: exit $rc, expected 1: $(cat "$work/err")"; fail=1
  elif [ -n "$left" ]; then echo "FAIL $name: left $left"; fail=1
  elif ! grep -q "No space left on device" "$work/err"; then echo "FAIL $name: no errno text: $(cat "$work/err")"; fail=1
  else echo "ok $name: exit 1, nothing left: $(tail -1 "$work/err")"; fi
  rm -rf "${target:?}"*
}
check "export mission geojson" "$disk/m" "$sarbench" export mission "$work/res" --trial 0 --format geojson --out "$disk/m.geojson"
check "export mission kml" "$disk/m" "$sarbench" export mission "$work/res" --trial 0 --format kml --out "$disk/m.kml"
check "export mission plan" "$disk/m" "$sarbench" export mission "$work/res" --trial 0 --format plan --out "$disk/m.plan"
check "plot coverage" "$disk/p" "$sarbench" plot coverage "$work/res" --trial 0 --out "$disk/p.svg"
check "report --output" "$disk/r" "$sarbench" report "$work/res" --output "$disk/r.md"
check "export ompl" "$disk/o" "$sarbench" export ompl "$work/res" --out "$disk/o.log"

# The CSV header on a full disk: the run fails (exit 1) with the rows file
# empty or a piece of the header; --resume, with space again, completes it.
rm -f "$disk/fill"
"$sarbench" run "$scenario" --out "$disk/probe" -q >/dev/null 2>&1
manifest_bytes=$(stat -c %s "$disk/probe/manifest.json")
rm -rf "$disk/probe"
# Leave room for the manifest (and its temporary) but not for the header.
pages=$(( (manifest_bytes + 4095) / 4096 ))
dd if=/dev/zero of="$disk/fill" bs=4k count=$(( 16 - pages )) >/dev/null 2>&1
"$sarbench" run "$scenario" --out "$disk/run" -q >/dev/null 2>"$work/err"
rc=$?
if [ "$rc" -ne 1 ] || ! grep -q "results.csv.partial" "$work/err"; then
  echo "FAIL header on a full disk: exit $rc: $(cat "$work/err") ($(ls -l "$disk/run" 2>&1 | tr '\n' ' '))"; fail=1
else
  rm -f "$disk/fill"
  if "$sarbench" run "$scenario" --out "$disk/run" -q --resume >/dev/null 2>"$work/err" &&
     cmp -s <(cut -d, -f1-3 "$work/res/results.csv") <(cut -d, -f1-3 "$disk/run/results.csv"); then
    echo "ok CSV header on ENOSPC: exit 1, then --resume completes the run"
  else
    echo "FAIL --resume after ENOSPC on the header: $(cat "$work/err")"; fail=1
  fi
fi
[ "$fail" -eq 0 ] && echo "1 passed, 0 failed"
exit $fail
