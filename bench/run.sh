#!/usr/bin/env bash
# Regenerates docs/BENCHMARKS.md and docs/validation.md: every block
#   <!-- bench NAME: COMMAND -->
#   ...
#   <!-- end NAME -->
# is replaced by the Markdown table lines (those starting with '|') that COMMAND prints on stdout, followed by
# the command, the machine, the commit and the load it ran at. Run from the repository root after a build:
#   bash bench/run.sh              every benchmark (about an hour on 2 cores)
#   bash bench/run.sh NAME ...     only those
#   bash bench/run.sh --list       the names and commands
set -euo pipefail
cd "$(dirname "$0")/.."
docs=(docs/BENCHMARKS.md docs/validation.md)
blocks=()
for doc in "${docs[@]}"; do
  [[ -f $doc ]] || continue
  mapfile -t found < <(sed -n 's/^<!-- bench \([A-Za-z0-9_-]*\): \(.*\) -->$/\1\t\2/p' "$doc")
  for f in "${found[@]}"; do blocks+=("$f"$'\t'"$doc"); done
done
if [[ ${1:-} == --list ]]; then printf '%s\n' "${blocks[@]}"; exit 0; fi
declare -A wanted=()
for name in "$@"; do wanted[$name]=1; done
for name in "$@"; do
  printf '%s\n' "${blocks[@]}" | cut -f1 | grep -qx -- "$name" || { echo "bench/run.sh: no benchmark '$name' in ${docs[*]}" >&2; exit 2; }
done

commit=$(git rev-parse --short HEAD 2>/dev/null || echo unknown)
[[ -z $(git status --porcelain --untracked-files=no 2>/dev/null) ]] || commit="$commit+changes"
cpu=$(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -1)
machine="$(nproc) cores ($cpu), $(free -g | awk '/^Mem:/ {print $2}') GiB"

for entry in "${blocks[@]}"; do
  IFS=$'\t' read -r name command doc <<< "$entry"
  if (( $# > 0 )) && [[ -z ${wanted[$name]:-} ]]; then continue; fi
  echo "bench/run.sh: $name: $command" >&2
  out=$(mktemp)
  start=$(date +%s)
  load=$(cut -d' ' -f1 /proc/loadavg)
  if ! bash -c "$command" > "$out"; then
    echo "bench/run.sh: $name failed; $doc left unchanged for it" >&2
    rm -f "$out"
    continue
  fi
  seconds=$(( $(date +%s) - start ))
  table=$(mktemp)
  grep '^|' "$out" > "$table" || true
  printf '\nCommand: `%s` (%d s). Machine: %s, load %s at the start. Commit %s, %s.\n' \
    "$command" "$seconds" "$machine" "$load" "$commit" "$(date -u +%Y-%m-%d)" >> "$table"
  next=$(mktemp)
  awk -v name="$name" -v table="$table" '
    $0 ~ "^<!-- bench " name ": " { print; while ((getline line < table) > 0) print line; skip = 1; next }
    $0 == "<!-- end " name " -->" { skip = 0 }
    !skip { print }' "$doc" > "$next"
  mv "$next" "$doc"
  rm -f "$out" "$table"
  echo "bench/run.sh: $name: done in ${seconds} s" >&2
done
