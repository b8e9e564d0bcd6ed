#!/usr/bin/env bash
# The lab's exercises run, and docs/lab/answers.md holds what pipediff prints today:
# usage: check_lab.sh PIPEDIFF. Remake the answers with scripts/lab_answers.py when this fails
# on purpose (and read them: the words around the figures may need to change too).
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
fresh=$(mktemp)
trap 'rm -f "$fresh"' EXIT
python3 "$here/scripts/lab_answers.py" "$1" "$fresh"
if diff -u "$here/docs/lab/answers.md" "$fresh"; then
  echo "ok: every figure in docs/lab/answers.md is what pipediff prints"
else
  echo "FAIL: docs/lab/answers.md no longer matches pipediff's output (diff above);"
  echo "      remake it: python3 scripts/lab_answers.py build/pipediff docs/lab/answers.md"
  exit 1
fi
