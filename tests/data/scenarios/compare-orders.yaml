# A one-row garden where the three orders disagree, for `poplar compare` with policy files; solved by hand.
# Deterministic bee, battery 2, no rain; the bird sits on (4, 1) for good, away from every flower.
#
#   y=1  .      .      .    .      bird
#   y=0  daisy  tulip  bee  daisy  orchid      The bee starts on (2, 0), where nothing grows.
#        x=0    x=1    x=2  x=3    x=4
#
# W reaches the tulip (q1, class p3) and a second W the daisy (q2: tulips first, then another kind: p1). E
# reaches a daisy (q3, p4) and a second E the orchid (q4: a daisy first, then another kind: p2). `stop` at once
# ends in p4. The weak-order policy for weights 1,0,0,0 plays W, W (p1 for sure); at the tulip it plays W, at
# the first daisy E. From its policy file tests/cli/compare.sh makes two stochastic ones:
#   A: at the start W or stop, 1/2 each: P = (p1 1/2, p4 1/2);
#   B: at the start W or E, 1/2 each, and stop at the tulip: P = (p2 1/2, p3 1/2).
# The garden's classes form a diamond (p1 > p2, p3 > p4). Objective by objective:
#   weak (reach ↑c):              ↑p1 {p1}: A 1/2, B 0; ↑p2, ↑p3: 1/2 each; ↑p4 1 both: A dominates B.
#   weak-star (avoid ↓c):         {p1, p3} and {p1, p2}: 1/2 each; {p1, p2, p3}: A 1/2, B 1: B dominates A.
#   strong (every up-set):        {p1} favours A, {p1, p2, p3} favours B: incomparable.
# The sure p1 policy dominates A and B under every order (every up-set holds p1 or is empty), and is the only
# policy of the three that is nondominated under any order.
name: compare-orders
garden:
  width: 5
  height: 2
  flowers: {daisy: [[0, 0], [3, 0]], tulip: [[1, 0]], orchid: [[4, 0]]}
bee: {start: [2, 0], battery: 2, intended: 1.0}
bird: {start: [4, 1], region: [[4, 1]]}
rain: {start: [0], stop: [1]}
preferences: ../../../scenarios/garden.pdfa.yaml
