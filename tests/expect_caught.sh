# Sourced by the scripts that show a source check catching each kind of fault
# (layers/check_layers_fails.sh, doc_references_fails.sh): $check is the check, a Python script
# run on the copy "$work/tree" that each case breaks in one way.
expect_failure() {  # NAME EXPECTED_TEXT
  if out=$(/usr/bin/python3 "$check" "$work/tree"); then
    echo "FAIL: the check passed with $1"; exit 1
  fi
  grep -qF -- "$2" <<<"$out" || { echo "$out"; echo "FAIL: $1 not named ($2)"; exit 1; }
  echo "caught: $1"
}
