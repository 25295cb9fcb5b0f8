# Shared by the CLI test scripts (sourced): a scratch folder $work removed on exit, and fail MESSAGE, which
# prints the message and counts it in $failures.
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
fail() {
    echo "FAIL: $*"
    failures=$((failures + 1))
}
