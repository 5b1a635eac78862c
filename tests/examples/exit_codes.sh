#!/usr/bin/env bash
# Every program parses its command line through one front end (examples/common/command_line.h):
# an unknown flag or a malformed value gives one line on stderr naming it and exit code 2, and
# --help exits 0.
#   exit_codes.sh PROGRAM...
set -u
fail() { echo "FAIL: $*"; exit 1; }
for bin in "$@"; do
  name=$(basename "$bin")
  # (a program with a required argument names that one first)
  err=$("$bin" --no-such-flag 2>&1 >/dev/null); rc=$?
  [ "$rc" -eq 2 ] || fail "$name --no-such-flag exited $rc, expected 2 ($err)"
  [ "$(printf '%s\n' "$err" | wc -l)" -eq 1 ] || fail "$name --no-such-flag: expected one line, got: $err"
  printf '%s\n' "$err" | grep -q -e "no-such-flag" -e "is required" || fail "$name: '$err' names nothing"
  "$bin" --help >/dev/null 2>&1 || fail "$name --help exited $?"
done
echo "exit codes: $# programs"
