#!/usr/bin/env bash
# What `poplar plan` and `poplar validate` print about their policies (README "The CLI"): by default a short
# summary, whose best policy per objective is checked against plan.json (the first front vertex of highest value,
# found here independently); with --table all one row per policy of plan.json or report.json, in its order; the
# files do not depend on --table. Usage: plan_table.sh POPLAR_BINARY SOURCE_DIR
set -u
poplar=$1
. "$(dirname "$0")/script_lib.sh"
scenario=$work/small.yaml
sed 's/battery: 12/battery: 4/' "$2/scenarios/garden.yaml" >"$scenario"
cp "$2/scenarios/garden.pdfa.yaml" "$work/"
args=(plan "$scenario" --weights 1,1,1,1 --weights 1,0,0,0 --random 30 --seed 3 --front)
"$poplar" -q "${args[@]}" --out "$work/summary" >"$work/summary.txt" 2>&1 || fail "plan exited with $?"
"$poplar" -q "${args[@]}" --out "$work/all" --table all >"$work/all.txt" 2>&1 || fail "plan --table all exited with $?"
python3 - "$work" <<'PY' || fail "the printed policies disagree with plan.json"
import json, re, sys
w = sys.argv[1]
plan = json.load(open(w + "/summary/plan.json"))
other = json.load(open(w + "/all/plan.json"))
for p in (plan, other):
    del p["timings_seconds"]
assert plan == other, "plan.json depends on --table"
names = [o["name"] for o in plan["objectives"]]
vertices = plan["front"]["vertices"]
weighted = [p for p in plan["policies"] if p["source"] == "weights"]
random = [p for p in plan["policies"] if p["source"] == "random"]
summary = open(w + "/summary.txt").read().splitlines()
assert len(summary) <= 30, "the summary has %d lines" % len(summary)
text = "\n".join(summary)
assert "policies: 2 for --weights, 30 for random weights" in text, text
assert "exact front: %d vertices" % len(vertices) in text, text
rows = [l.split() for l in summary if re.match(r"^weights [0-9]+ ", l)]
assert [r[1] for r in rows] == ["1", "2"], rows
# For each objective, the first vertex of highest value.
best = {}
for line in summary:
    m = re.match(r"^(\S+) +vertex ([0-9]+) ", line)
    if m and m.group(1) in names:
        best[m.group(1)] = int(m.group(2))
constant = plan["front"]["constant_objectives"]
for name in constant:
    assert re.search(r"^%s +\(the same value [0-9.]+ for every policy\)$" % re.escape(name), text, re.M), text
assert sorted(best) == sorted(n for n in names if n not in constant), (best, names)
for i, name in enumerate(names):
    if name in constant:
        continue
    values = [v["value"][i] for v in vertices]
    expected = values.index(max(values)) + 1
    assert best[name] == expected, (name, best[name], expected)
# --table all: one row per policy, weights, then random, then vertices.
printed = [" ".join(l.split()[:2]) for l in open(w + "/all.txt") if re.match(r"^(weights|random|vertex) [0-9]+ ", l)]
listed = (["weights %d" % (k + 1) for k in range(len(weighted))] + ["random %d" % (k + 1) for k in range(len(random))]
          + ["vertex %d" % (k + 1) for k in range(len(vertices))])
assert printed == listed, (printed[:5], listed[:5], len(printed), len(listed))
PY
# validate: the summary shows the --weights policy and the failed ones; --table all every policy of report.json.
vargs=(validate "$scenario" --weights 1,1,1,1 --random 30 --seed 3 --engine model --rollouts 300)
"$poplar" -q "${vargs[@]}" --out "$work/vsummary" >"$work/vsummary.txt" 2>&1
code=$?
"$poplar" -q "${vargs[@]}" --out "$work/vall" --table all >"$work/vall.txt" 2>&1
[ $? -eq $code ] || fail "validate --table all exited otherwise"
python3 - "$work" <<'PY' || fail "validate's printed policies disagree with report.json"
import json, re, sys
w = sys.argv[1]
report = json.load(open(w + "/vsummary/report.json"))
policies = [(p["name"], p["verdict"]) for p in report["policies"]]
assert len(policies) == 31, len(policies)
assert policies == [(p["name"], p["verdict"]) for p in json.load(open(w + "/vall/report.json"))["policies"]]
def rows(name):
    return [" ".join(l.split()[1:3]) for l in open(w + "/" + name) if re.match(r"^[0-9]+ +(weights|random) [0-9]+ ", l)]
shown = [n for n, v in policies if v == "FAIL" or n.startswith("weights ")]
assert rows("vsummary.txt") == shown, (rows("vsummary.txt"), shown)
text = open(w + "/vsummary.txt").read()
assert "(%d more passed; every policy: --table all" % (len(policies) - len(shown)) in text, text
assert rows("vall.txt") == [n for n, v in policies], rows("vall.txt")
PY
echo "$failures failures"
[ "$failures" -eq 0 ]
