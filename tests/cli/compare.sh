#!/usr/bin/env bash
# `poplar compare` on tests/data/scenarios/compare-row.yaml and compare-orders.yaml, whose policies are solved by
# hand in their comments: the printed relations under the three orders, the --fronts verdicts, policy files
# (--policy-file), the JSON document (--json), and the refusals (exit code 2).
# Usage: compare.sh POPLAR_BINARY SOURCE_DIR
set -u
poplar=$1
scenario=$2/tests/data/scenarios/compare-row.yaml
orders=$2/tests/data/scenarios/compare-orders.yaml
. "$(dirname "$0")/script_lib.sh"
out=$work/output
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

# Policy files (compare-orders.yaml): the sure-p1 policy as saved by plan, and the stochastic A and B made from it.
"$poplar" -q plan "$orders" --weights 1,0,0,0 --write-policies --out "$work/plan" >"$out" 2>&1 || fail "plan exited with $?"
python3 - "$work" <<'PY' || fail "could not write the policies A and B"
import csv, sys
w = sys.argv[1]
rows = list(csv.reader(open(w + "/plan/policy-weights-1.csv")))
start, tulip = "(bee(2,0) bird(4,1) D0 b2, q0)", "(bee(1,0) bird(4,1) D0 b1, q1)"
# A: W or stop at the start; B: E or W at the start, stop at the tulip (rows: N S E W T stop).
for name, changes in [("A", {start: ["W;stop", "3;5", "0.5;0.5"]}),
                      ("B", {start: ["E;W", "2;3", "0.5;0.5"], tulip: ["stop", "5", "1"]})]:
    assert all(any(r[1] == state for r in rows) for state in changes), changes
    with open("%s/%s.csv" % (w, name), "w", newline="") as f:
        csv.writer(f, lineterminator="\n").writerows(r[:2] + changes.get(r[1], r[2:]) for r in rows)
PY
"$poplar" -q compare "$orders" --policy-file "$work/plan/policy-weights-1.json" --policy-file "$work/A.csv" \
    --policy-file "$work/B.csv" --fronts >"$out" 2>&1 || fail "compare --policy-file exited with $?"
expect '^1 +file policy-weights-1\.json +1\.0000 +0\.0000 +0\.0000 +0\.0000$'
expect '^2 +file A\.csv +0\.5000 +0\.0000 +0\.0000 +0\.5000$'
expect '^3 +file B\.csv +0\.0000 +0\.5000 +0\.5000 +0\.0000$'
expect '^#1 vs #2 +#1 dominates +#1 dominates +#1 dominates *$'
expect '^#1 vs #3 +#1 dominates +#1 dominates +#1 dominates *$'
expect '^#2 vs #3 +#2 dominates +#3 dominates +incomparable *$'
[ "$(grep -c ' nondominated$' "$out")" -eq 3 ] || fail "expected 3 nondominated verdicts: $(cat "$out")"

# --json: the same comparison (a planned policy first, then the files) as one document.
"$poplar" -q compare "$orders" --weights 1,0,0,0 --policy-file "$work/A.csv" --policy-file "$work/B.csv" --fronts \
    --json >"$out" 2>&1 || fail "compare --json exited with $?"
python3 - "$out" "$work" <<'PY' || fail "compare --json: $(cat "$out")"
import json, sys
doc = json.load(open(sys.argv[1]))
w = sys.argv[2]
assert doc["order"] == "weak" and doc["classes"] == ["p1", "p2", "p3", "p4"], doc
expected = [("weights", 1, None, [1, 0, 0, 0]), ("file", 1, w + "/A.csv", [0.5, 0, 0, 0.5]),
            ("file", 2, w + "/B.csv", [0, 0.5, 0.5, 0])]
assert len(doc["policies"]) == 3, doc["policies"]
for k, (p, (source, index, file, outcomes)) in enumerate(zip(doc["policies"], expected)):
    assert p["number"] == k + 1 and p["source"] == source and p["index"] == index, p
    assert p.get("file") == file, p
    assert all(abs(p["outcomes"][c] - x) <= 1e-12 for c, x in zip(doc["classes"], outcomes)), p
pairs = {(p["a"], p["b"]): (p["weak"], p["weak-star"], p["strong"]) for p in doc["pairs"]}
assert pairs == {(1, 2): ("a dominates b",) * 3, (1, 3): ("a dominates b",) * 3,
                 (2, 3): ("a dominates b", "b dominates a", "incomparable")}, pairs
assert [f["order"] for f in doc["fronts"]] == ["weak", "weak-star", "strong"], doc["fronts"]
for f in doc["fronts"]:
    assert [p["nondominated"] for p in f["policies"]] == [True, False, False], f
# B's shortfall against the sure p1 under weak-star: 1/2 in {p1, p3} and in {p1, p2}, nothing in {p1, p2, p3}.
assert abs(doc["fronts"][1]["policies"][2]["gain"] - 1.0) <= 1e-9, doc["fronts"][1]
PY

# Refusals: one policy, --policy across kinds, out of range.
# refuse [--in SCENARIO] MESSAGE ARGS...: compare (of compare-row.yaml unless --in) exits with 2 and says MESSAGE.
refuse() {
    local on=$scenario
    if [ "$1" = --in ]; then
        on=$2
        shift 2
    fi
    local message=$1
    shift
    local code=0
    "$poplar" -q compare "$on" "$@" >"$out" 2>&1 || code=$?
    [ "$code" -eq 2 ] || fail "compare $*: exit code $code, expected 2"
    grep -qF -- "$message" "$out" || fail "compare $*: no '$message' in: $(cat "$out")"
}
refuse "compare needs two or more policies, got 1" --weights 1,1,1,1
refuse "--policy K indexes one kind of policy" --weights 1,1,1,1 --random 2 --policy 1
refuse "--policy 5: the plan has only 2 weights policies" --weights 1,1,1,1 --weights 0,1,0,0 --policy 5
refuse "has 4 weights but there are 6 objectives" --order strong --weights 1,1,1,1 --weights 0,1,0,0
refuse --in "$orders" "compare needs two or more policies, got 1" --policy-file "$work/A.csv"
refuse --in "$orders" "--policy K picks among planned policies" --policy 1 --policy-file "$work/A.csv" --policy-file "$work/B.csv"
refuse "expected a policy file written by plan --write-policies" --weights 1,1,1,1 --policy-file "$orders"
refuse "(a policy for another model" --weights 1,1,1,1 --policy-file "$work/A.csv"

[ "$failures" -eq 0 ] && echo "compare: all checks passed"
exit $((failures > 0))
