#!/usr/bin/env bash
# `poplar compare` on tests/data/scenarios/compare-row.yaml, whose policies are solved by hand in its comments:
# the printed relations under the three orders, the --fronts verdicts, and the refusals (exit code 2).
# Usage: compare.sh POPLAR_BINARY SOURCE_DIR
set -u
poplar=$1
scenario=$2/tests/data/scenarios/compare-row.yaml
out=$(mktemp)
trap 'rm -f "$out"' EXIT
failures=0
fail() {
    echo "FAIL: $*"
    failures=$((failures + 1))
}
# expect PATTERN: the last run's output has a line matching the extended regular expression.
expect() { grep -qE -- "$1" "$out" || fail "no line matching '$1' in: $(cat "$out")"; }

# #1 and #3 end in p3, #2 in p2.
"$poplar" -q compare "$scenario" --weights 1,1,1,1 --weights 0,1,0,0 --weights 0,0,1,0 --fronts >"$out" 2>&1 ||
    fail "compare exited with $?"
expect '^planned under the weak order: 3 policies'
expect '^2 +weights 2 +0\.0000 +1\.0000 +0\.0000 +0\.0000$'
expect '^#1 vs #2 +incomparable +incomparable +incomparable *$'
expect '^#1 vs #3 +equal +equal +equal *$'
expect '^#2 vs #3 +incomparable +incomparable +incomparable *$'
expect '^  strong: 6 objectives \(3 free\), front of 2 vertices$'
[ "$(grep -c ' nondominated$' "$out")" -eq 9 ] || fail "expected 9 nondominated verdicts: $(cat "$out")"

# Planned under the strong order: its weights are one per up-set (p2's up-set is objective 2).
"$poplar" -q compare "$scenario" --order strong --weights 0,1,0,0,0,0 --weights 0,0,1,0,0,0 >"$out" 2>&1 ||
    fail "compare --order strong exited with $?"
expect '^planned under the strong order: 2 policies'
expect '^#1 vs #2 +incomparable +incomparable +incomparable *$'

# --policy picks from the one kind planned.
"$poplar" -q compare "$scenario" --random 4 --policy 1 --policy 2 >"$out" 2>&1 || fail "compare --policy exited with $?"
expect '^1 +random 1 '
expect '^#1 vs #2 '

# Refusals: one policy, --policy across kinds, out of range.
refuse() {
    local message=$1
    shift
    local code=0
    "$poplar" -q compare "$scenario" "$@" >"$out" 2>&1 || code=$?
    [ "$code" -eq 2 ] || fail "compare $*: exit code $code, expected 2"
    grep -qF -- "$message" "$out" || fail "compare $*: no '$message' in: $(cat "$out")"
}
refuse "compare needs two or more policies, got 1" --weights 1,1,1,1
refuse "--policy K indexes one kind of policy" --weights 1,1,1,1 --random 2 --policy 1
refuse "--policy 5: the plan has only 2 weights policies" --weights 1,1,1,1 --weights 0,1,0,0 --policy 5
refuse "has 4 weights but there are 6 objectives" --order strong --weights 1,1,1,1 --weights 0,1,0,0

[ "$failures" -eq 0 ] && echo "compare: all checks passed"
exit $((failures > 0))
