#!/usr/bin/env bash
# The outputs embedded in a document (docs/pairing.md, docs/json.md): every block after a
# comment `<!-- output: ARGS -->` must be what `p5sim ARGS` prints, run from the source
# tree. P5SIM_UPDATE_DOCS=1 rewrites the blocks in place (review the diff).
# Usage: doc_outputs_test.sh P5SIM SOURCE_DIR DOC (DOC relative to SOURCE_DIR)
set -u
p5sim="$1"
root="$2"
doc="$3"
cd "$root" || exit 2
mapfile -t lines <"$doc"
fence='```'
diffs=$(mktemp)
out_lines=()
passed=0
failed=0
i=0
n=${#lines[@]}
while [ "$i" -lt "$n" ]; do
  line="${lines[$i]}"
  out_lines+=("$line")
  i=$((i + 1))
  [[ "$line" =~ ^\<!--\ output:\ (.*)\ --\>$ ]] || continue
  args="${BASH_REMATCH[1]}"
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
  # shellcheck disable=SC2086  # ARGS are words, as written in the doc
  actual=$("$p5sim" $args 2>&1)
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
rm -f "$diffs"
if [ "${P5SIM_UPDATE_DOCS:-0}" = 1 ]; then
  printf '%s\n' "${out_lines[@]}" >"$doc"
  echo "rewrote the output blocks of $doc"
fi
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ] && [ "$passed" -gt 0 ]
