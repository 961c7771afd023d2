#!/usr/bin/env bash
# The outputs embedded in a document (README.md, docs/*.md): every block after a comment
# `<!-- output: ARGS -->` must be what `p5sim ARGS` prints (stdout, then stderr), run from
# the source tree. A block after `<!-- excerpt: ARGS -->` shows part of it: its lines must
# be output lines in the same order, a line `...` standing for any number of lines, and a
# first line `$ build/p5sim ARGS` showing the command. P5SIM_UPDATE_DOCS=1 rewrites the
# `output` blocks in place (review the diff); excerpts are edited by hand.
# Usage: doc_outputs_test.sh P5SIM SOURCE_DIR DOC (DOC relative to SOURCE_DIR)
set -u
p5sim="$1"
root="$2"
doc="$3"
cd "$root" || exit 2
mkdir -p out  # where the examples write their pictures, as tools/run does
mapfile -t lines <"$doc"

# excerpt_mismatch ARGS OUTPUT BLOCK-LINES...: succeeds when the block is an excerpt of
# the output; otherwise prints the first block line that is not where it should be.
excerpt_mismatch() {
  local args="$1" output="$2"
  shift 2
  local shown=("$@") real
  mapfile -t real <<<"$output"
  if [ "${#shown[@]}" -gt 0 ] && [[ "${shown[0]}" == '$ '* ]]; then
    [ "${shown[0]}" = "\$ build/p5sim $args" ] || { echo "command line '${shown[0]}' is not 'build/p5sim $args'"; return 1; }
    shown=("${shown[@]:1}")
  fi
  local at=0 gap=0 want
  for want in "${shown[@]}"; do
    if [ "$want" = "..." ]; then gap=1; continue; fi
    while [ "$at" -lt "${#real[@]}" ] && [ "${real[$at]}" != "$want" ] && [ "$gap" = 1 ]; do
      at=$((at + 1))
    done
    if [ "$at" -ge "${#real[@]}" ] || [ "${real[$at]}" != "$want" ]; then
      echo "line '$want' is not in the output where the excerpt shows it"
      return 1
    fi
    at=$((at + 1))
    gap=0
  done
  [ "$gap" = 1 ] || [ "$at" -eq "${#real[@]}" ] || { echo "the output goes on after the excerpt's last line (end it with ...)"; return 1; }
}
fence='```'
diffs=$(mktemp)
errors=$(mktemp)
out_lines=()
passed=0
failed=0
i=0
n=${#lines[@]}
while [ "$i" -lt "$n" ]; do
  line="${lines[$i]}"
  out_lines+=("$line")
  i=$((i + 1))
  [[ "$line" =~ ^\<!--\ (output|excerpt):\ (.*)\ --\>$ ]] || continue
  kind="${BASH_REMATCH[1]}"
  args="${BASH_REMATCH[2]}"
  if [ "$i" -ge "$n" ] || [ "${lines[$i]}" != "$fence" ]; then
    echo "FAIL $doc:$i: no $fence block after '$line'"
    failed=$((failed + 1))
    continue
  fi
  out_lines+=("$fence")
  i=$((i + 1))
  block=()
  while [ "$i" -lt "$n" ] && [ "${lines[$i]}" != "$fence" ]; do
    block+=("${lines[$i]}")
    i=$((i + 1))
  done
  # ARGS are words as a shell reads them, quotes included ("..." keeps blanks).
  eval "words=($args)"
  # stdout, then stderr: a fixed order, as a terminal shows a run that flushes at exit.
  actual=$("$p5sim" "${words[@]}" 2>"$errors"; cat "$errors")
  if [ "$kind" = excerpt ]; then
    out_lines+=("${block[@]}")
    if why=$(excerpt_mismatch "$args" "$actual" "${block[@]}"); then
      passed=$((passed + 1))
    else
      failed=$((failed + 1))
      echo "FAIL excerpt '<!-- excerpt: $args -->' in $doc: $why"
    fi
    continue
  fi
  if [ "${P5SIM_UPDATE_DOCS:-0}" = 1 ]; then
    mapfile -t block <<<"$actual"
    out_lines+=("${block[@]}")
  else
    out_lines+=("${block[@]}")
  fi
  if diff -u --label "$doc: $args" --label "p5sim $args" <(printf '%s\n' "${block[@]}") \
       <(printf '%s\n' "$actual") >"$diffs"; then
    passed=$((passed + 1))
  else
    failed=$((failed + 1))
    echo "FAIL block '<!-- output: $args -->' in $doc differs from p5sim's output:"
    head -40 "$diffs"
  fi
done
rm -f "$diffs" "$errors"
if [ "${P5SIM_UPDATE_DOCS:-0}" = 1 ]; then
  printf '%s\n' "${out_lines[@]}" >"$doc"
  echo "rewrote the output blocks of $doc"
fi
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ] && [ "$passed" -gt 0 ]
