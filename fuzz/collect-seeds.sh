#!/usr/bin/env bash
# Collects the fuzz targets' seed corpora from fixtures/ and domains/ into a folder (default
# build/fuzz/seeds/<target>/), one file per seed, named by the hash of its content. Targets that
# read a leading options byte (fuzz/fuzz_*.cpp) get it prepended, cycling through the modes.
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-build/fuzz/seeds}"
rm -rf "$out"

# Tracked files, without the regression inputs (fixtures/fuzz/, replayed as they are).
files() { git ls-files "$@" | grep -v '^fixtures/fuzz/' || true; }

# seed TARGET MODE FILE...: copies each FILE into TARGET's seeds, after byte MODE unless MODE
# is "-"; MODE "cycle:N" gives the files modes 0..N-1 in turn.
seed() {
  local target="$1" mode="$2"
  shift 2
  mkdir -p "$out/$target"
  local i=0 m tmp
  tmp="$(mktemp)"
  for f in "$@"; do
    [ -f "$f" ] || continue
    case "$mode" in
      -) cp "$f" "$tmp" ;;
      cycle:*) m=$((i % ${mode#cycle:})); { printf "\\$(printf '%03o' "$m")"; cat "$f"; } >"$tmp" ;;
      *) { printf "\\$(printf '%03o' "$mode")"; cat "$f"; } >"$tmp" ;;
    esac
    cp "$tmp" "$out/$target/$(sha1sum "$tmp" | cut -c1-16)"
    i=$((i + 1))
  done
  rm -f "$tmp"
}

mapfile -t xml < <(files 'fixtures/*.xml' 'domains/*.xml')
seed tree_xml cycle:8 "${xml[@]}"

mapfile -t json < <(files 'fixtures/*.json' 'domains/*.json')
seed domain_json cycle:4 "${json[@]}"

mapfile -t pddl < <(files 'fixtures/*.pddl' 'domains/*.pddl')
seed pddl - "${pddl[@]}"
# Domain and problem pairs (a domain, the separator line, a problem of the same folder).
mkdir -p "$out/pddl"
for d in "${pddl[@]}"; do
  grep -qi '(domain' "$d" || continue
  for p in $(dirname "$d")/*.pddl; do
    [ "$p" != "$d" ] && grep -qi '(problem' "$p" || continue
    tmp="$(mktemp)"
    { cat "$d"; printf '\n;;;; problem\n'; cat "$p"; } >"$tmp"
    mv "$tmp" "$out/pddl/$(sha1sum "$tmp" | cut -c1-16)"
  done
done

mapfile -t bddl < <(files 'fixtures/*.bddl' 'domains/*.bddl')
seed bddl cycle:2 "${bddl[@]}"

mapfile -t besim < <(files 'fixtures/besim/*.json')
seed besim_task - "${besim[@]}"

mapfile -t answers < <(files 'fixtures/codebt/*.json' 'fixtures/score/*.json')
mapfile -t code < <(files 'fixtures/*.py' 'domains/*.py')
seed llm_answer cycle:4 "${answers[@]}" "${code[@]}"

seed codebt_rules cycle:8 "${code[@]}"
mapfile -t responses < <(files 'fixtures/codebt/responses/*.json' 'fixtures/codebt/encoding/*.json')
seed codebt_rules 1 "${responses[@]}"
seed codebt_rules 3 "${responses[@]}"

mapfile -t rows < <(files 'fixtures/*.jsonl' 'domains/*.jsonl' 'fixtures/score/*.json' \
  'domains/*/benchmark.json')
seed score_rows - "${rows[@]}"

mapfile -t plans < <(files 'fixtures/*.plan')
seed plan_file - "${plans[@]}"

# Scripts: every code, if and pre/post-condition attribute of the fixtures' trees.
mkdir -p "$out/script"
for f in "${xml[@]}"; do
  grep -oE '(code|if|_[a-zA-Z]+(If|while|Success|Failure|Halted|post))="[^"]*"' "$f" 2>/dev/null |
    sed -E 's/^[^=]*="//; s/"$//; s/&gt;/>/g; s/&lt;/</g; s/&amp;/\&/g; s/&quot;/"/g' |
    while IFS= read -r script; do
      printf '%s' "$script" >"$out/script/$(printf '%s' "$script" | sha1sum | cut -c1-16)"
    done || true
done

for d in "$out"/*/; do echo "$(basename "$d"): $(ls "$d" | wc -l) seeds"; done
