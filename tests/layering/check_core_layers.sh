#!/usr/bin/env bash
# The floors of core/: every folder of core/ is declared in core/LAYERS, and
# no file in core/<folder>/ includes a header of a folder declared after it
# (a higher floor). A grep over the #include lines, so it needs no build.
# Usage: check_core_layers.sh CORE_DIR [LAYERS_FILE]   (exit 0: layered)
set -u
core="${1:?usage: check_core_layers.sh CORE_DIR [LAYERS_FILE]}"
layers="${2:-$core/LAYERS}"
fail=0
declare -A floor
n=0
while read -r name _; do
  [[ -z "$name" || "$name" == \#* ]] && continue
  if [[ -n "${floor[$name]:-}" ]]; then echo "FAIL: $name is declared twice in $layers"; fail=1; fi
  floor[$name]=$n
  n=$((n + 1))
done <"$layers"
if [[ $n -eq 0 ]]; then echo "FAIL: no floors declared in $layers"; exit 1; fi
for dir in "$core"/*/; do
  dir="${dir%/}"
  name="${dir##*/}"
  if [[ -z "${floor[$name]:-}" ]]; then echo "FAIL: core/$name is not declared in $layers"; fail=1; fi
done
# Every include of a core header, quoted or angled.
re='^[[:space:]]*#[[:space:]]*include[[:space:]]*["<](core/([A-Za-z0-9_]+)/[^">]*)'
while IFS= read -r hit; do
  file="${hit%%:*}"
  rest="${hit#*:}"
  line="${rest%%:*}"
  text="${rest#*:}"
  [[ "$text" =~ $re ]] || continue
  inc="${BASH_REMATCH[1]}"
  to="${BASH_REMATCH[2]}"
  rel="${file#"$core"/}"
  from="${rel%%/*}"
  [[ "$rel" != */* || "$from" == "$to" || -z "${floor[$from]:-}" ]] && continue
  if [[ -z "${floor[$to]:-}" ]]; then
    echo "FAIL: core/$rel:$line includes $inc, of an undeclared folder"; fail=1
  elif (( ${floor[$to]} > ${floor[$from]} )); then
    echo "FAIL: core/$rel:$line includes $inc: $to is above $from in $layers"; fail=1
  fi
done < <(grep -rnE --include='*.hpp' --include='*.cpp' --include='*.h' --include='*.in' \
           '^[[:space:]]*#[[:space:]]*include[[:space:]]*["<]core/' "$core")
[[ $fail -eq 0 ]] && echo "ok: the ${n} floors of $layers are respected"
exit $fail
