#!/usr/bin/env bash
# The pictures a document shows: each comment `<!-- pictures: ARGS -->` is a p5sim command
# that writes pictures under docs/img/; run from the source tree with those paths moved to
# a scratch directory, every picture it writes must be byte for byte the one in docs/img/.
# P5SIM_UPDATE_DOCS=1 writes them into docs/img/ instead (review them).
# Usage: doc_pictures_test.sh P5SIM SOURCE_DIR DOC (DOC relative to SOURCE_DIR)
set -u
p5sim="$1"
root="$2"
doc="$3"
cd "$root" || exit 2
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
passed=0
failed=0
while IFS= read -r line; do
  [[ "$line" =~ ^\<!--\ pictures:\ (.*)\ --\>$ ]] || continue
  args="${BASH_REMATCH[1]}"
  mapfile -t pictures < <(grep -o 'docs/img/[A-Za-z0-9_.-]*\.png' <<<"$args")
  if [ "${#pictures[@]}" -eq 0 ]; then
    echo "FAIL '$args' in $doc writes no picture under docs/img/"
    failed=$((failed + 1))
    continue
  fi
  if [ "${P5SIM_UPDATE_DOCS:-0}" = 1 ]; then
    # shellcheck disable=SC2086  # ARGS are words, as written in the doc
    "$p5sim" $args >/dev/null || echo "note: '$args' exited $?"
    continue
  fi
  # shellcheck disable=SC2086
  "$p5sim" ${args//docs\/img\//$scratch/} >/dev/null 2>&1
  for picture in "${pictures[@]}"; do
    if cmp -s "$scratch/${picture#docs/img/}" "$picture"; then
      passed=$((passed + 1))
    else
      echo "FAIL $picture is not what '$args' draws (P5SIM_UPDATE_DOCS=1 redraws it)"
      failed=$((failed + 1))
    fi
  done
done <"$doc"
[ "${P5SIM_UPDATE_DOCS:-0}" = 1 ] && echo "redrew the pictures of $doc"
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ] && { [ "$passed" -gt 0 ] || [ "${P5SIM_UPDATE_DOCS:-0}" = 1 ]; }
