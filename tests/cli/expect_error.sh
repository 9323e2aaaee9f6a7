#!/bin/sh
# expect_error.sh REGEX EXE ARGS...: passes when EXE exits non-zero, not by a crash, and its output (stdout and
# stderr) matches the extended regular expression REGEX: bad input must give a clear message and a failing exit
# code. A crash is a signal (exit status above 128) or PETSc's own signal handler ("Caught signal number").
regex="$1"
shift
out="$("$@" 2>&1)"
status=$?
if [ "$status" -eq 0 ]; then
  echo "expected a non-zero exit from: $*"
  echo "$out"
  exit 1
fi
if [ "$status" -gt 128 ] || printf '%s\n' "$out" | grep -Eq "Caught signal number|AddressSanitizer|runtime error:"; then
  echo "crashed (exit $status) instead of a clear error: $*"
  echo "$out"
  exit 1
fi
if ! printf '%s\n' "$out" | grep -Eq -- "$regex"; then
  echo "exit $status but the output does not match /$regex/:"
  echo "$out"
  exit 1
fi
echo "exit $status with the expected message"
