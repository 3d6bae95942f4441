#!/usr/bin/env bash
# Runs `velarium check CASE` and passes when it exits with code 2 and its
# message names what the case's first line ("# expect: TEXT") says.
set -u
velarium="$1"; case_file="$2"
expected=$(sed -n '1s/^# expect: //p' "$case_file")
out=$("$velarium" check "$case_file" 2>&1); code=$?
echo "$out"
if [[ $code -ne 2 ]]; then echo "expected exit code 2, got $code"; exit 1; fi
if [[ $(echo "$out" | wc -l) -ne 1 ]]; then echo "expected one line"; exit 1; fi
if [[ "$out" != *"$expected"* ]]; then echo "message does not name '$expected'"; exit 1; fi
if [[ "$out" != *"$(basename "$case_file")"* ]]; then echo "message does not name the file"; exit 1; fi
