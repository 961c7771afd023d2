# Shared by the CLI test scripts: `source cli_lib.sh P5SIM DIR`. Sets p5sim, dir (this
# folder), asm (the project's asm/), scratch (a temporary folder removed on exit), and
# provides expect, check, bounded, fails and finish (the closing "N passed, N failed" line).
set -u
p5sim="$1"
dir="$2"
passed=0
failed=0
skipped=0
asm="$dir/../../asm"
out=$(mktemp)
err=$(mktemp)
scratch=$(mktemp -d)
trap 'rm -rf "$out" "$err" "$scratch"' EXIT

# expect NAME CODE PATTERN-IN-STDOUT PATTERN-IN-STDERR -- ARGS...
expect() {
  local name="$1" code="$2" want_out="$3" want_err="$4"
  shift 5
  "$p5sim" "$@" >"$out" 2>"$err"
  local rc=$?
  local ok=1
  [ "$rc" -eq "$code" ] || { echo "FAIL $name: exit $rc, expected $code"; ok=0; }
  if [ -n "$want_out" ] && ! grep -qE -- "$want_out" "$out"; then
    echo "FAIL $name: stdout lacks /$want_out/"; ok=0
  fi
  if [ -n "$want_err" ] && ! grep -qE -- "$want_err" "$err"; then
    echo "FAIL $name: stderr lacks /$want_err/"; ok=0
  fi
  if [ $ok -eq 1 ]; then
    passed=$((passed + 1))
  else
    failed=$((failed + 1))
    head -20 "$out" | sed 's/^/  stdout: /'
    head -20 "$err" | sed 's/^/  stderr: /'
  fi
}

# check NAME COMMAND...: the command's exit status is the verdict, its output the reason.
check() {
  local name="$1"
  shift
  if "$@" >"$out" 2>&1; then
    passed=$((passed + 1))
  else
    failed=$((failed + 1))
    echo "FAIL $name"
    head -20 "$out" | sed 's/^/  /'
  fi
}
fails() { ! "$@"; }

# bounded NAME SCRIPT: a check of a memory or time bound (`ulimit -v`, `timeout`) run by
# bash. The sanitizers reserve terabytes of address space and slow the code several times,
# so in the sanitized run (P5SIM_SANITIZED=1) such a check is skipped, and says so; the
# Release run makes it.
bounded() {
  if [ "${P5SIM_SANITIZED:-0}" = 1 ]; then
    echo "skipped under the sanitizers: $1"
    skipped=$((skipped + 1))
    return
  fi
  check "$1" bash -c "$2"
}

finish() {
  echo "$passed passed, $failed failed$([ "$skipped" -eq 0 ] || echo ", $skipped skipped")"
  [ "$failed" -eq 0 ]
}
