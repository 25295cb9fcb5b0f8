# A one-row choice for `poplar compare`, solved by hand. Deterministic bee, battery 2, no rain; the bird sits
# on (3, 1) for good, away from every flower.
#
#   y=1  .       .       .       bird
#   y=0  orchid  daisy   bee     tulip        The bee starts on (2, 0), where nothing grows.
#        x=0     x=1     x=2     x=3
#
# Two moves at most. E reaches the tulip (q1: only tulips, class p3); nothing else can follow in one move (the
# daisy is two cells west of the tulip), so E ends in p3. W reaches the daisy (q3) and a second W the orchid
# (q4: two kinds, the first a daisy, class p2). Every other policy ends in p4. So the deterministic outcomes are
# p3, p2 and p4 with certainty, and p4 is worse than both under every order.
#   weights 1,1,1,1 (weak): class rewards p1 1, p2 1/2, p3 1/2, p4 1/4; the tulip and the daisy-orchid tie at
#     1/2. S leaves the grid (the bee stays) and E then still reaches the tulip, and S is the earliest row (N S E
#     W T stop): S, E: p3.
#   weights 0,1,0,0 (weak): only P(p1 or p2) counts: W, W: p2.
#   weights 0,0,1,0 (weak): only P(p1 or p3) counts: S, E again: p3.
# p2 and p3 are incomparable, so p2 against p3 is incomparable under weak, weak-star and strong, and p3 against
# p3 is equal. Each order's front is {p2, p3}: every one of these policies is nondominated under every order.
name: compare-row
garden:
  width: 4
  height: 2
  flowers: {orchid: [[0, 0]], daisy: [[1, 0]], tulip: [[3, 0]]}
bee: {start: [2, 0], battery: 2, intended: 1.0}
bird: {start: [3, 1], region: [[3, 1]]}
rain: {start: [0], stop: [1]}
preferences: ../../../scenarios/garden.pdfa.yaml
