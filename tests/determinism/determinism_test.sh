#!/usr/bin/env bash
# The same inputs give byte-identical reports: every asm/ file's `analyze --json` (with its
# timeline) and, for the loops with a `span` routine, `render --json`, each run twice at
# the same time and compared byte for byte.
# Usage: determinism_test.sh P5SIM SOURCE_DIR
set -u
p5sim="$1"
root="$2"
cd "$root" || exit 2
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
passed=0
failed=0

# twice NAME ARGS...: two concurrent runs of p5sim ARGS must print the same bytes.
twice() {
  local name="$1"
  shift
  "$p5sim" "$@" >"$scratch/a" 2>/dev/null &
  "$p5sim" "$@" >"$scratch/b" 2>/dev/null
  wait
  if [ -s "$scratch/a" ] && cmp -s "$scratch/a" "$scratch/b"; then
    passed=$((passed + 1))
  else
    failed=$((failed + 1))
    echo "FAIL $name: two runs of 'p5sim $*' differ (or printed nothing)"
    diff "$scratch/a" "$scratch/b" | head -10
  fi
}

while IFS= read -r f; do
  twice "analyze $f" analyze "$f" --json --timeline
  grep -q '^span:' "$f" && twice "render $f" render --loop "$f" --scene cube --json
done < <(find asm -name '*.asm' | sort)

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ] && [ "$passed" -gt 0 ]
