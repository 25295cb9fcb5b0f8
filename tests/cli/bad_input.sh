#!/usr/bin/env bash
# The CLI on bad input (docs/robustness.md): runs the built poplar binary on each kind of bad input and checks the
# exit code (2), the message on stderr, and that nothing was written: every case runs in a fresh empty working
# folder, which must still be empty afterwards, and no folder named by --out may appear. A few good runs check
# the output folder rules and the verbose memory estimate. Usage: bad_input.sh POPLAR_BINARY SOURCE_DIR [sanitized]
set -u
poplar=$(realpath "$1")
src=$(realpath "$2")
sanitized=${3:-}  # "sanitized" for a sanitizer build: no address-space limits then
work=$(mktemp -d "${TMPDIR:-/tmp}/poplar-cli-XXXXXX")
trap 'rm -rf "$work"' EXIT
inputs="$work/inputs"
mkdir -p "$inputs"
cases=0
failures=0

fail() {
    echo "FAIL [$cases] $*"
    failures=$((failures + 1))
}

# run EXPECTED_CODE MESSAGE ARGS...: poplar -q ARGS in a fresh working folder; checks the exit code, that stderr
# contains MESSAGE (fixed text; "" for any) and that the working folder stays empty. The folder is left in $run.
run() {
    local expected=$1 message=$2
    shift 2
    cases=$((cases + 1))
    run="$work/run-$cases"
    mkdir -p "$run"
    local code=0
    (cd "$run" && timeout 300 "$poplar" -q "$@" >"$work/stdout-$cases" 2>"$work/stderr-$cases") || code=$?
    if [ "$code" -ne "$expected" ]; then
        fail "poplar $*: exit code $code, expected $expected; stderr: $(head -c 400 "$work/stderr-$cases")"
    elif [ -n "$message" ] && ! grep -qF -- "$message" "$work/stderr-$cases"; then
        fail "poplar $*: stderr lacks '$message': $(head -c 400 "$work/stderr-$cases")"
    fi
}

# bad ARGS...: like run, expecting exit code 2 and MESSAGE, and an untouched working folder.
bad() {
    run 2 "$@"
    if [ -n "$(ls -A "$run")" ]; then
        fail "poplar ${*:2}: left $(ls -A "$run" | head -3 | tr '\n' ' ')behind"
    fi
}

# early ARGS...: like bad, and the error comes before any work: nothing was printed on stdout.
early() {
    bad "$@"
    if [ -s "$work/stdout-$cases" ]; then
        fail "poplar ${*:2}: worked before failing: $(head -c 200 "$work/stdout-$cases")"
    fi
}

garden="$src/scenarios/garden.yaml"
pdfa="$src/scenarios/garden.pdfa.yaml"
prism="$src/tests/data/prism"
example="$src/tests/data/pdfa/example1.pdfa.yaml"
out="--out=$work/never"  # a folder no failing case may create

# Scenario variants: the garden with one line replaced (sed expression), next to a copy of its PDFA.
cp "$pdfa" "$inputs/garden.pdfa.yaml"
variant() {
    sed "$2" "$garden" >"$inputs/$1.yaml"
    echo "$inputs/$1.yaml"
}
syntax=$(variant syntax 's/^  width: 5/  width: [5/')
wide=$(variant wide 's/^  width: 5/  width: 65/')
unknown=$(variant unknown 's/^  height: 4/  height: 4\n  depth: 2/')
escape=$(variant escape 's/^name: garden/name: ..\/escaped/')
nopref=$(variant nopref '/^preferences:/d')
small=$(variant small 's/battery: 12/battery: 3/')  # a small MDP for the cases that get as far as building it
# A charger and no failures: the bee can charge forever (Assumption 1).
forever=$(variant forever 's/battery: 12/battery: 3/; s/^  flowers: \(.*\)$/  flowers: \1\n  chargers: [[0, 1]]/')
python3 - "$inputs" <<'PY'
import sys
d = sys.argv[1]
props = lambda n: ", ".join("p%d" % i for i in range(n))
def pdfa(name, n, guard, extra="classes: {c: [q]}"):
    open("%s/%s.pdfa.yaml" % (d, name), "w").write(
        "propositions: [%s]\nstates: [q]\ninitial: q\ntransitions: [{from: q, guard: \"%s\", to: q}]\n%s\n"
        % (props(n), guard, extra))
pdfa("props21", 21, "true")
pdfa("unknown-key", 2, "true", "classes: {c: [q]}\ncolours: [red]")
pdfa("slow", 20, " | ".join(["true"] * 201))  # 401 guard nodes on 2^20 labels
open(d + "/deep.yaml", "w").write("name: " + "[" * 100000 + "\n")
open(d + "/huge.tra", "w").write("4000000000 1 1\n0 0 0 1\n")
open(d + "/many.lab", "w").write(" ".join('%d="l%d"' % (i, i) for i in range(1, 70)) + ' 0="init"\n0: 0\n')
PY
mkdir -p "$work/foreign"
echo "someone's notes" >"$work/foreign/notes.txt"
echo "a file" >"$work/afile"

# Usage: unknown command, flag, missing command or value; CLI11's errors in poplar's format, before any work.
early "unknown command 'frobnicate' (the commands are plan, export" frobnicate
early "poplar: error: A subcommand is required (poplar --help lists the options)"
early "poplar: error: The following argument was not expected: --bogus (poplar plan --help lists the options)" plan --bogus "$small" "$out"
early "poplar: error: --seed: 1 required UINT missing" simulate "$small" "$out" --seed
early "poplar: error: --random: Value x not in range 0 to 100000 (poplar validate --help" validate "$small" --random x "$out"
# Ranges and choices.
bad "--epsilon: Value 2 not in range" plan "$small" --epsilon 2 "$out"
bad "--random: Value 100001 not in range 0 to 100000" plan "$small" --random 100001 "$out"
bad "--random: Value -1 not in range" plan "$small" --random -1 "$out"
bad "--max-states: Value 0 not in range 1 to 4294967296" plan "$small" --max-states 0 "$out"
bad "--format: svg not in {prism,drn,dot}" export "$small" --format svg "$out"
bad "--what: mdp2 not in {mdp,product}" export "$small" --what mdp2 "$out"
# Conflicting or incomplete model sources.
bad "give either a scenario or --tra/--lab, not both" plan "$small" --tra "$prism/small.tra" --lab "$prism/small.lab" "$out"
bad "no model: give a scenario file, or --tra and --lab with --pdfa" plan --tra "$prism/small.tra" "$out"
bad "--tra/--lab need --pdfa" plan --tra "$prism/small.tra" --lab "$prism/small.lab" "$out"
bad "preferences: the scenario names no preference automaton; add the key or give --pdfa" plan "$nopref" "$out"
# Memory: the garden MDP is counted before it is allocated and refused above --max-memory (MiB); the same for the
# product's index, and for the index of the garden generated on demand (plan's default). Without sanitizers (which reserve terabytes of address space), the issue's case: a 64x64 garden
# with battery 44 under a 3 GB address-space limit is refused with exit 2 instead of std::bad_alloc (the stored
# product's index; the implicit product, which --product auto takes, plans it within the limit).
bad "garden.yaml:5: garden: the garden MDP would have 10460 states" plan "$garden" --product stored --max-memory 1 "$out"
bad "garden.yaml:5: garden: the garden MDP would have 10460 states" validate "$garden" --max-memory 1 "$out"
bad "--max-memory: Value 0 not in range" plan "$garden" --max-memory 0 "$out"
big=$(variant big 's/^  width: 5/  width: 64/; s/^  height: 4/  height: 64/; s/battery: 12/battery: 44/; s/^  region: .*/  region: [[2, 0], [3, 0], [2, 1], [3, 1]]/')
bad "big.yaml:5: garden: indexing the garden's 7372800 abstract states needs up to" plan "$big" --max-memory 10 "$out"
# The solver's arrays, counted beside the MDP and the product before they are allocated, on both paths: under a
# limit that the stochastic garden's MDP and product fit (implicit: under 1 MiB; stored: 42 MiB) but not the
# solver's set-up, exit 2 naming what the solver would allocate, and no output.
stochastic="$src/scenarios/garden-stochastic.yaml"
bad "garden-stochastic.yaml:6: garden: the solver's" plan "$stochastic" --max-memory 4 "$out"
bad "garden-stochastic.yaml:6: garden: the solver's" plan "$stochastic" --product stored --max-memory 60 "$out"
if [ "$sanitized" != sanitized ]; then
    real_poplar=$poplar
    poplar="$inputs/limited-poplar"
    printf '#!/usr/bin/env bash\nulimit -v 3000000\nexec "%s" "$@"\n' "$real_poplar" >"$poplar"
    chmod +x "$poplar"
    bad "big.yaml:5: garden: " plan "$big" --product stored "$out"
    poplar=$real_poplar
fi
# A PDFA proposition the model lacks (a typo: tulp for tulip) would never be true.
sed 's/tulip/tulp/g' "$pdfa" >"$inputs/typo.pdfa.yaml"
bad "typo.pdfa.yaml:4: propositions: proposition 'tulp' does not occur in the model, whose propositions are tulip, orchid, daisy" plan "$small" --pdfa "$inputs/typo.pdfa.yaml" "$out"
# Weights: checked against the PDFA before any work.
early "--weights: '1,2' has 2 weights but there are 4 objectives" plan "$small" --weights 1,2 "$out"
early "--weights: the weights '0,0,0,0' do not sum to a positive number" plan "$small" --weights 0,0,0,0 "$out"
early "--weights: 'x' in '1,x,1,1' is not a number" plan "$small" --weights 1,x,1,1 "$out"
early "--weights: 'inf' in '1,inf,1,1' is not a number" plan "$small" --weights 1,inf,1,1 "$out"
early "--weights: weight -1 is negative" plan "$small" --weights 1,-1,1,1 "$out"
early "--weights: '1,1,1,1' has 4 weights but there are 6 objectives" plan "$small" --order strong --weights 1,1,1,1 "$out"
# Options that the PDFA alone refutes fail before the MDP is built: on a garden whose MDP --max-memory 1 refuses,
# the error is about the option, not the memory.
refused=("$garden" --max-memory 1)
early "--weights: '1,2' has 2 weights but there are 4 objectives" plan "${refused[@]}" --weights 1,2 "$out"
early "--weights: '1,2' has 2 weights" simulate "${refused[@]}" --weights 1,2 "$out"
early "--weights: '1,2' has 2 weights" validate "${refused[@]}" --weights 1,2 "$out"
early "--weights: '1,2' has 2 weights" render "${refused[@]}" --weights 1,2 --out "$work/never/a.mp4"
early "--weights: '1,2' has 2 weights" compare "${refused[@]}" --weights 1,2 --weights 1,1,1,1
early "--policy 3: the plan has only 2 random policies" simulate "${refused[@]}" --random 2 --policy 3 "$out"
early "--policy 3: the plan has only 2 random policies" validate "${refused[@]}" --random 2 --policy 3 "$out"
early "--policy 2: the plan has only 1 weights policies" render "${refused[@]}" --policy 2 --out "$work/never/a.mp4"
early "--policy 3: the plan has only 2 random policies" compare "${refused[@]}" --random 2 --policy 1 --policy 3
early "--policy K indexes one kind of policy: give exactly one of --weights, --random, --front (the plan has 1 weights, the front's vertex)" simulate "${refused[@]}" --weights 1,1,1,1 --front --policy 1 "$out"
early "the plan has 3 policies (1 weights, 2 random): choose one with --policy K" simulate "${refused[@]}" --weights 1,1,1,1 --random 2 "$out"
early "the plan has several policies (2 random, the front's vertex): choose one" render "${refused[@]}" --random 2 --front --out "$work/never/a.mp4"
early "--mixture: '0.5,0.5' has 2 values but there are 4 objectives" validate "${refused[@]}" --mixture 0.5,0.5 "$out"
early "--mixture: target value 1.5 is not a probability in [0, 1]" simulate "${refused[@]}" --mixture 1.5,0,0,0 "$out"
early "compare needs two or more policies, got 1" compare "${refused[@]}" --random 3 --policy 2
early "--epsilon and --delta go together" validate "${refused[@]}" --epsilon 0.05 "$out"
# Files: missing, a folder, malformed, out of range, too large.
bad "missing.yaml: cannot open the scenario file" plan "$inputs/missing.yaml" "$out"
bad "$inputs: is a folder, not a scenario file" plan "$inputs" "$out"
bad "$syntax:6: YAML syntax error" plan "$syntax" "$out"
bad "$wide:5: garden.width: must be between 1 and 64, got 65" plan "$wide" "$out"
bad "$unknown:7: garden.depth: unknown key" plan "$unknown" "$out"
bad "$inputs/deep.yaml:2: YAML nested too deeply" plan "$inputs/deep.yaml" "$out"
bad "props21.pdfa.yaml:1: propositions: 21 propositions; at most 20 are supported" plan "$small" --pdfa "$inputs/props21.pdfa.yaml" "$out"
bad "unknown-key.pdfa.yaml:6: colours: unknown key" plan "$small" --pdfa "$inputs/unknown-key.pdfa.yaml" "$out"
bad "slow.pdfa.yaml:1: propositions: 20 propositions (1048576 labels) and guards of 401" plan "$small" --pdfa "$inputs/slow.pdfa.yaml" "$out"
bad "huge.tra:1: the header declares 4000000000 states but the file has only 1 transitions" plan --tra "$inputs/huge.tra" --lab "$prism/small.lab" --pdfa "$example" "$out"
bad "many.lab:1: more than 66 labels declared" plan --tra "$prism/small.tra" --lab "$inputs/many.lab" --pdfa "$example" "$out"
bad "missing.tra: cannot open the file" plan --tra "$inputs/missing.tra" --lab "$prism/small.lab" --pdfa "$example" "$out"
# Limits.
bad "the product exceeds --max-states = 100 states" plan "$small" --max-states 100 "$out"
bad "Assumption 1 violated: some policy never reaches a goal state" plan "$forever" "$out"
bad "give bee.failure a positive probability (the chance that a step ends the run, e.g. 0.01) in $forever" plan "$forever" "$out"
bad "an end component that avoids the goal states holds the product states (bee(" simulate "$forever" "$out"
bad "the product exceeds --max-states = 100 states" export "$small" --max-states 100 "$out"
# simulate, validate, render, regress: ranges, choices, policy selection, conflicting options.
bad "--rollouts: Value 0 not in range" simulate "$small" --rollouts 0 "$out"
bad "--engine: warp not in {physics,model}" simulate "$small" --engine warp "$out"
bad "--threads: Value 0 not in range" simulate "$small" --threads 0 "$out"
bad "--policy 3: the plan has only 2 random policies" simulate "$small" --random 2 --policy 3 "$out"
bad "--policy K indexes one kind of policy" simulate "$small" --random 2 --weights 1,1,1,1 --policy 1 "$out"
bad "--mixture: '0.5,0.5' has 2 values but there are 4 objectives" simulate "$small" --mixture 0.5,0.5 "$out"
bad "--mixture: target value 1.5 is not a probability in [0, 1]" simulate "$small" --mixture 1.5,0,0,0 "$out"
bad "give either --policy or --mixture, not both" simulate "$small" --policy 1 --mixture 1,1,1,1 "$out"
bad "--memoryless needs --mixture" simulate "$small" --memoryless "$out"
bad "--engine physics needs a garden scenario" simulate --engine physics --tra "$prism/small.tra" --lab "$prism/small.lab" --pdfa "$example" "$out"
bad "--epsilon and --delta go together" validate "$small" --epsilon 0.05 "$out"
bad "give either --rollouts or --epsilon/--delta, not both" validate "$small" --rollouts 10 --epsilon 0.05 --delta 0.05 "$out"
bad "--alpha: Value 0 not in range" validate "$small" --alpha 0 "$out"
bad "--interval: exact not in {wilson,clopper-pearson}" validate "$small" --interval exact "$out"
bad "--engine physics needs a garden scenario" validate --engine physics --tra "$prism/small.tra" --lab "$prism/small.lab" --pdfa "$example" "$out"
bad "--size: expected WIDTHxHEIGHT, e.g. 1280x720, not '640'" render "$small" --size 640 --out "$work/never/a.mp4"
bad "unknown video extension '.gif'" render "$small" --out "$work/never/a.gif"
bad "video frames need an even, positive width and height, not 641 x 360" render "$small" --size 641x360
bad "a contact sheet (--grid) is written as .png" render "$small" --grid 2 --out "$work/never/a.mp4"
bad "--grid: Value 401 not in range" render "$small" --grid 401 --out "$work/never/a.png"
bad "render needs a garden scenario" render --tra "$prism/small.tra" --lab "$prism/small.lab" --pdfa "$example" --out "$work/never/a.mp4"
bad "missing.yaml: no such file or folder" regress "$inputs/missing.yaml"
bad "$syntax:6: YAML syntax error" regress "$syntax"
# Output folders: a file, someone else's folder, a default folder the scenario's name cannot make.
bad "$work/afile: output folder: it exists and is not a folder" plan "$small" --out "$work/afile"
bad "$work/foreign: output folder: it is not empty and is not a poplar output folder" plan "$small" --out "$work/foreign"
bad "$work/foreign: output folder: it is not empty" export "$small" --what mdp --out "$work/foreign"
bad "the model name '../escaped' cannot name the default output folder" plan "$escape"
# Output folders and files that cannot be created or written fail before the work, for every command.
early "/dev/null/x: output folder: cannot create it: '/dev/null' is not a folder" plan "$small" --out /dev/null/x
early "/proc/x: output folder: cannot create it: No such file or directory" validate "$small" --out /proc/x --rollouts 10
early "/proc/x/y: output folder: cannot create '/proc/x'" simulate "$small" --out /proc/x/y --rollouts 10
early "/dev/null/x: output folder: cannot create it: '/dev/null' is not a folder" export "$small" --out /dev/null/x
early "/proc/x: output folder: cannot create it" export "$small" --format dot --out /proc/x
early "/proc/x: output folder: cannot create it" plan "$small" --plot /proc/x/front.png "$out"
early "/proc/x: output folder: cannot create it" render "$small" --out /proc/x/a.mp4
early "/proc/x: output folder: cannot create it" render "$small" --grid 2 --out /proc/x/a.png
early "/proc/x: output folder: cannot create it" render "$small" --frames /proc/x
early "/proc/x: output folder: cannot create it" regress "$src/scenarios/garden-tiny.yaml" --junit /proc/x/junit.xml
early "/dev/null/x: output folder: cannot create it" regress "$src/scenarios/garden-tiny.yaml" --json /dev/null/x/r.json
[ "$(ls -A "$work/foreign")" = "notes.txt" ] || fail "the foreign folder was changed: $(ls -A "$work/foreign")"
[ "$(cat "$work/afile")" = "a file" ] || fail "the file given as --out was changed"
[ ! -e "$work/never" ] || fail "a failing run created the --out folder"

# Policy files: a policy saved by plan --write-policies plays as the planned one (the same predictions, the same
# rollouts, the same pictures); a policy of another model, a wrong extension or contradicting options are refused.
tiny="$src/scenarios/garden-tiny.yaml"
run 0 "" plan "$small" --weights 1,2,3,4 --write-policies --out "$work/policies"
run 0 "" plan "$tiny" --write-policies --out "$work/tiny-policies"
saved="$work/policies/policy-weights-1"
run 0 "" simulate "$small" --weights 1,2,3,4 --rollouts 300 --out "$work/sim-planned"
run 0 "" simulate "$small" --policy-file "$saved.json" --rollouts 300 --out "$work/sim-json"
run 0 "" simulate "$small" --policy-file "$saved.csv" --rollouts 300 --out "$work/sim-csv"
run 0 "" simulate "$small" --policy-file "$saved.csv" --engine model --rollouts 2000 --out "$work/sim-csv-model"
run 0 "" simulate "$small" --weights 1,2,3,4 --engine model --rollouts 2000 --out "$work/sim-planned-model"
cases=$((cases + 1))
python3 - "$work" <<'PY' || fail "simulate --policy-file differs from the planned policy"
import json, sys
w = sys.argv[1]
def load(name):
    return json.load(open("%s/%s/simulate.json" % (w, name)))
for planned, saved in [("sim-planned", "sim-json"), ("sim-planned", "sim-csv"), ("sim-planned-model", "sim-csv-model")]:
    a, b = load(planned), load(saved)
    assert b["policy"]["source"] == "file", b["policy"]
    for key in ("predicted_outcomes", "predicted_value"):
        for name, value in a["policy"][key].items():
            assert abs(b["policy"][key][name] - value) <= 1e-12, (saved, key, name, value, b["policy"][key][name])
    assert a["counts"] == b["counts"], (saved, a["counts"], b["counts"])
PY
run 0 "" validate "$small" --policy-file "$saved.json" --rollouts 300 --out "$work/val-json"
grep -q '"name": "file policy-weights-1.json"' "$work/val-json/report.json" || fail "validate --policy-file: no such policy in the report"
run 0 "" render "$small" --weights 1,2,3,4 --grid 3 --size 320x180 --out "$work/render/planned.png"
grep '^rollout' "$work/stdout-$cases" >"$work/render-planned.txt"
run 0 "" render "$small" --policy-file "$saved.json" --grid 3 --size 320x180 --out "$work/render/saved.png"
grep '^rollout' "$work/stdout-$cases" >"$work/render-saved.txt"
[ -s "$work/render-saved.txt" ] && cmp -s "$work/render-planned.txt" "$work/render-saved.txt" ||
    fail "render --policy-file replays other rollouts: $(cat "$work/render-saved.txt")"
bad "policy-weights-1.json: num_states: the policy is for a model with" simulate "$small" --policy-file "$work/tiny-policies/policy-weights-1.json" "$out"
bad "(a policy for another model" validate "$small" --policy-file "$work/tiny-policies/policy-weights-1.json" "$out"
bad "policy-weights-1.csv:2: name: state 0 is named" render "$small" --policy-file "$work/tiny-policies/policy-weights-1.csv" --out "$work/never/a.mp4"
bad "policy-weights-1.csv:2: name: state 0 is named" simulate "$tiny" --policy-file "$saved.csv" "$out"
bad "--policy-file: File does not exist" simulate "$small" --policy-file "$inputs/missing.json" "$out"
cp "$saved.json" "$inputs/policy.txt"
early "policy.txt: --policy-file: expected a policy file written by plan --write-policies (.json or .csv)" simulate "$small" --policy-file "$inputs/policy.txt" "$out"
early "--policy-file runs a saved policy: give it without --weights" validate "$small" --policy-file "$saved.json" --front "$out"
early "--policy-file runs a saved policy" simulate "$small" --policy-file "$saved.json" --policy 2 "$out"

# prefs: bad specifications, options and traces (exit 2, file:line, nothing written); specifications as --pdfa and
# as a scenario's preferences.
gspec="$src/scenarios/garden.prefs.yaml"
printf 'propositions: [a, b]\nformulas:\n  fa: "F (a &"\n' >"$inputs/syntax.prefs.yaml"
printf 'propositions: [a, b]\nformulas:\n  fa: "F rose"\n' >"$inputs/unknown-prop.prefs.yaml"
printf 'propositions: [a, b]\nformulas:\n  fa: "F a"\n  fb: "F b"\npreferences: ["fa > fb", "fb > fa"]\n' >"$inputs/cycle.prefs.yaml"
printf 'propositions: [a, b]\nformulas:\n  fa: "F a"\ncomplete: none\n' >"$inputs/incomplete.prefs.yaml"
printf 'prefltlf 2\nF a\n>, 0, 1\n' >"$inputs/short.prefltlf"
sed 's/^preferences: garden.pdfa.yaml/preferences: '"$(echo "$inputs" | sed 's/\//\\\//g')"'\/cycle.prefs.yaml/' "$garden" >"$inputs/spec-scenario.yaml"
bad "syntax.prefs.yaml:3: formulas.fa: " prefs "$inputs/syntax.prefs.yaml" "$out"
bad "unknown-prop.prefs.yaml:3: formulas.fa: " prefs "$inputs/unknown-prop.prefs.yaml" "$out"
bad "cycle.prefs.yaml:5: " prefs "$inputs/cycle.prefs.yaml" "$out"
bad "incomplete.prefs.yaml:4: complete: the formulas do not cover every trace" prefs "$inputs/incomplete.prefs.yaml" "$out"
incomplete="$work/stderr-$cases"
bad "short.prefltlf:" prefs "$inputs/short.prefltlf" "$out"
bad "--semantics: unknown semantics 'maxae'" prefs "$gspec" --semantics maxae "$out"
bad "--complete: " prefs "$gspec" --complete all "$out"
bad "--alphabet: unknown alphabet 'singleton'" prefs "$gspec" --alphabet singleton "$out"
bad "--trace \"tulip;rose\": label 2: unknown proposition 'rose'" prefs "$gspec" --trace "tulip;rose" "$out"
bad "--trace \"tulip,daisy\": label 1 {tulip, daisy} is not in the alphabet" prefs "$gspec" --trace "tulip,daisy" "$out"
bad "give --out DIR (where to write the PDFA) or --trace T" prefs "$gspec"
bad "--json prints the --trace verdicts" prefs "$gspec" --json "$out"
bad "$work/foreign: output folder: it is not empty" prefs "$gspec" --out "$work/foreign"
bad "cycle.prefs.yaml:5: " plan "$small" --pdfa "$inputs/cycle.prefs.yaml" "$out"
bad "cycle.prefs.yaml:5: " plan "$inputs/spec-scenario.yaml" "$out"
bad "--semantics, --complete and --alphabet apply to preference specifications" plan "$small" --semantics AE "$out"
# The counterexample of complete: none satisfies no formula: with the completion formula it is the completion's.
cases=$((cases + 1))
trace=$(sed -n 's/.*(--trace "\([^"]*\)").*/\1/p' "$incomplete")
line=$("$poplar" -q prefs "$inputs/incomplete.prefs.yaml" --complete incomparable --trace "$trace" --json 2>&1)
[ "$line" = "{\"trace\":\"$trace\",\"formulas\":[\"completion\"],\"class\":\"completion\"}" ] ||
    fail "the counterexample '$trace' of complete: none: $line"
# A compiled specification plans as the hand-written PDFA; its pdfa.yaml reads back; the output is deterministic.
run 0 "" prefs "$gspec" --out "$work/prefs"
for f in .poplar-output pdfa.yaml pdfa.dot preferences.dot prefs.json; do
    [ -f "$work/prefs/$f" ] || fail "prefs did not write $f"
done
run 0 "" prefs "$gspec" --out "$work/prefs-again"
cmp -s "$work/prefs/pdfa.yaml" "$work/prefs-again/pdfa.yaml" || fail "prefs: pdfa.yaml differs between two runs"
run 0 "" plan "$small" --out "$work/plan-pdfa"
run 0 "" plan "$small" --pdfa "$gspec" --out "$work/plan-spec"
run 0 "" plan "$small" --pdfa "$work/prefs/pdfa.yaml" --out "$work/plan-compiled"
cases=$((cases + 1))
python3 - "$work" <<'PY' || fail "planning with the compiled specification differs from the hand-written PDFA"
import json, sys
w = sys.argv[1]
outcomes = lambda name: json.load(open("%s/%s/plan.json" % (w, name)))["policies"][0]["outcomes"]
a = outcomes("plan-pdfa")
for other in ("plan-spec", "plan-compiled"):
    b = outcomes(other)
    assert sorted(a) == sorted(b), (other, a, b)
    for k in a:
        assert abs(a[k] - b[k]) <= 1e-12, (other, k, a[k], b[k])
PY

# Good runs: a new folder gets the outputs and the marker; it can be reused; no temporary file stays behind.
run 0 "" plan "$small" --out "$work/result"
for f in .poplar-output plan.json; do [ -f "$work/result/$f" ] || fail "plan did not write $f"; done
run 0 "" export "$small" --what mdp --out "$work/result"
for f in mdp.tra mdp.lab mdp.sta; do [ -f "$work/result/$f" ] || fail "export did not write $f"; done
ls -A "$work/result" | grep -q '\.tmp\.\|probe' && fail "temporary files left in $work/result"
mkdir -p "$work/empty"
run 0 "" export "$small" --format dot --out "$work/empty"
[ -f "$work/empty/.poplar-output" ] && [ -f "$work/empty/pdfa.dot" ] || fail "an empty folder was not used"
# Verbose: the memory estimate before the stored product is built (10460 MDP states x 6 PDFA states = 62760 pairs).
cases=$((cases + 1))
(cd "$work" && "$poplar" -v -q plan "$garden" --product stored --out "$work/result" >"$work/verbose" 2>&1) ||
    fail "verbose plan failed"
grep -q "product memory estimate: at most 62760 states, .* (of which the (s, q) index of 62760 pairs: 0.2 MiB)" \
    "$work/verbose" || fail "no memory estimate in verbose mode: $(grep -i estimate "$work/verbose")"
# Verbose plan: the ledger's peak (the MDP, the product and the solver's arrays, printed to 0.1 MiB); a
# --max-memory one MiB below it is refused, one MiB above it runs.
cases=$((cases + 1))
(cd "$work" && "$poplar" -v -q plan "$stochastic" --weights 1,1,1,1 --out "$work/peak" >"$work/peak.txt" 2>&1) ||
    fail "verbose plan of $stochastic failed"
peak=$(sed -n 's/^memory estimate: at most \([0-9]*\)\.[0-9] MiB at once.*/\1/p' "$work/peak.txt")
if [ -z "$peak" ]; then
    fail "no memory peak in verbose mode: $(grep -i memory "$work/peak.txt")"
else
    bad "the limit of $((peak - 1)).0 MiB (--max-memory" plan "$stochastic" --weights 1,1,1,1 \
        --max-memory $((peak - 1)) "$out"
    run 0 "" plan "$stochastic" --weights 1,1,1,1 --max-memory $((peak + 1)) --out "$work/peak-run"
fi

echo "$cases cases, $failures failures"
[ "$failures" -eq 0 ]
