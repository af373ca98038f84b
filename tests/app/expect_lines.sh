#!/bin/sh
# Runs a command and passes only when it exits 0 and its output (stdout and stderr) has each
# expected line, whole. ctest's PASS_REGULAR_EXPRESSION would ignore the exit code.
#   tests/app/expect_lines.sh LINE [LINE...] -- COMMAND [ARGS...]
set -u
count=0
for arg in "$@"; do
  [ "$arg" = "--" ] && break
  count=$((count + 1))
done
if [ "$count" -eq "$#" ] || [ "$count" -eq 0 ]; then
  echo "usage: expect_lines.sh LINE [LINE...] -- COMMAND [ARGS...]" >&2
  exit 2
fi
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
i=0
while [ "$i" -lt "$count" ]; do
  printf '%s\n' "$1" >>"$dir/expected"
  shift
  i=$((i + 1))
done
shift  # the --
status=0
"$@" >"$dir/output" 2>&1 || status=$?
cat "$dir/output"
failed=0
if [ "$status" -ne 0 ]; then
  echo "expect_lines.sh: the command exited $status, not 0" >&2
  failed=1
fi
while IFS= read -r line; do
  if ! grep -Fxq -- "$line" "$dir/output"; then
    echo "expect_lines.sh: no output line reads: $line" >&2
    failed=1
  fi
done <"$dir/expected"
exit "$failed"
