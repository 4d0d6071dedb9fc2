#!/usr/bin/env bash
# doc_commands_test.sh can fail: on tests/docs/data/broken.md it must report each defect there
# (a failing command, a wrong exit status, a skip without reason, an unknown marker, a block
# without a language, links outside the repository or to nothing), run the good commands
# (a written file, block args passed to horde) and exit 1.
#   doc_commands_failures_test.sh SOURCE_DIR HORDE HORDE_SOCCER_MATCH
set -uo pipefail
here=$(dirname "$0")
out=$(bash "$here/doc_commands_test.sh" "$1" "$2" "$3" tests/docs/data/broken.md 2>&1)
code=$?
echo "$out"
status=0
expect() {
  if ! grep -qF -- "$1" <<<"$out"; then
    echo "MISSING: $1"
    status=1
  fi
}
expect "FAIL: tests/docs/data/broken.md:3: exit 1 (expected 0): false"
expect "FAIL: tests/docs/data/broken.md:8: exit 0 (expected 1): true"
expect "FAIL: tests/docs/data/broken.md:13: 'doc-test: skip' needs a reason"
expect "FAIL: tests/docs/data/broken.md:18: unknown marker 'doc-test: sometimes'"
expect "FAIL: tests/docs/data/broken.md:22: a block without a language"
expect "FAIL: tests/docs/data/broken.md:26: the link '../../../../README.md' points outside the repository or at nothing"
expect "FAIL: tests/docs/data/broken.md:26: the link 'nothing.md' points outside the repository or at nothing"
expect "ok   tests/docs/data/broken.md:34"
expect "ok   tests/docs/data/broken.md:39"
expect "doc_commands_test: 7 failure(s)"
if grep -q "doc_commands_test.sh' points" <<<"$out" || grep -q "example.org" <<<"$out"; then
  echo "UNEXPECTED: a good link was reported"
  status=1
fi
if grep -q "FAIL: tests/docs/data/broken.md:3[4-9]" <<<"$out"; then
  echo "UNEXPECTED: a good command failed"
  status=1
fi
((code == 1)) || { echo "UNEXPECTED: exit $code, expected 1"; status=1; }
exit $status
