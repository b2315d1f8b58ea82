#!/usr/bin/env bash
# The reference check must fail on each kind of dead reference: a copy of the tree with one at a
# time, each of which doc_references.py must report (and the clean copy must pass).
# usage: doc_references_fails.sh SOURCE_DIR
set -euo pipefail
src=$1
check=$src/tests/doc_references.py
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fresh() {
  rm -rf "$work/tree" && mkdir "$work/tree"
  (cd "$src" && git ls-files --cached --others --exclude-standard -z | xargs -0 cp --parents -t "$work/tree" 2>/dev/null) || true
  (cd "$work/tree" && git init -q && git add -A)
}
# shellcheck source=expect_caught.sh
source "$src/tests/expect_caught.sh"
fresh
/usr/bin/python3 "$check" "$work/tree" > /dev/null || { /usr/bin/python3 "$check" "$work/tree"; echo "FAIL: the clean copy does not pass"; exit 1; }

fresh; echo 'See `scripts/no_such_script.py`.' >> "$work/tree/docs/NUMERICS.md"
expect_failure "a dead path in a document" "docs/NUMERICS.md:"
fresh; echo '// (docs/ACCURACY.md, "No such section")' >> "$work/tree/host/dynamics/simulation.cpp"
expect_failure "a dead section cited in code" 'no section "No such section" in ACCURACY.md'
fresh; echo '# As NOSUCH.md says.' >> "$work/tree/scripts/convergence.py"
expect_failure "a document that does not exist" "no document NOSUCH.md"
fresh; echo 'MODEL.md section 42 says so.' >> "$work/tree/README.md"
expect_failure "a section of MODEL.md that does not exist" "no section 42 in MODEL.md"
fresh; rm "$work/tree/tests/layers/check_layers.py"
expect_failure "a file that a document names, removed" "no path tests/layers/check_layers.py"
echo "doc_references_fails: every kind caught"
