# Sourced by the CLI test scripts (tests/cli, tests/render): after `neatfx=...; dir=...`, gives
#   fail MESSAGE         counts a failure in $failures (the script ends with [ "$failures" = 0 ])
#   expect CODE CMD...   runs CMD with its output in $dir/out, checks its exit code
#   contains TEXT        the last command's output contains TEXT
# and empties the scratch folder $dir.
rm -rf "$dir" && mkdir -p "$dir" || exit 1
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
expect() {
    want=$1; shift
    "$@" >"$dir/out" 2>&1
    got=$?
    [ "$got" = "$want" ] || { fail "$* exited $got, expected $want"; cat "$dir/out"; }
}
contains() { grep -qF -- "$1" "$dir/out" || { fail "output lacks '$1'"; cat "$dir/out"; }; }
