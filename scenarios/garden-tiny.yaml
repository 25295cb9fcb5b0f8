# A tiny garden whose expectations below are all solved by hand (the computation follows). Deterministic bee,
# battery 2, one bird that can never move, rain that starts with probability 1/2 and always stops after one step.
#
#   y=1  orchid+bird  daisy         Cells (x, y). The bee starts at (0, 0). The bird's region is the single cell
#   y=0  bee start    tulip         (0, 1), so it stays there: the orchid under it is never labelled, and a bee
#        x=0          x=1           that flies to (0, 1) hides (only T or stop).
#
# Weather: rain.start = [0.5]: from D0 the rain starts (R0) with 1/2, else the counter stays at its last index
# (D0). rain.stop = [1.0]: from R0 it is dry again (D0) after one step. A flower is labelled when the bee is on it
# and it is dry (the bird is never on the tulip or the daisy).
#
# Model sizes. MDP states (bee, weather, battery), the bird fixed at (0, 1):
#   battery 2: the start ((0,0), D0)                                                       1
#   battery 1: bee in (0,0) [S, W, T], (1,0) [E], (0,1) [N] x weather D0 or R0              6
#   battery 0: bee in any of the 4 cells ((1,1) via N from (1,0)) x D0 or R0                 8
#   s_bot                                                                                   1   -> 16 states
# Transitions (per state and action, the distinct successors): the start has 5 moves x 2 weathers + stop = 11;
# at battery 1 a free bee has 11 (from D0) or 5 x 1 + 1 = 6 (from R0, the next weather is D0 for sure), twice;
# the hidden bee has T (2 or 1 successors) + stop: 3 + 2; the 8 battery-0 states only stop: 11 + 2 x (11 + 6) +
# 5 + 8 = 58.
# Product states (s, q): the labels make q a function of the path. Start: q0. Battery 1: one q per MDP state
# (tulip dry -> q1, all else q0): 6. Battery 0: (0,0) D0 {q0, q1}, (0,0) R0 {q0, q1}, (1,0) D0 {q1} (the tulip
# was just labelled), (1,0) R0 {q0, q1}, (0,1) D0 {q0}, (0,1) R0 {q0}, (1,1) D0 {q2 (after the tulip), q3 (daisy
# first)}, (1,1) R0 {q1}: 12. Goal states (s_bot, q) for q in {q0, q1, q2, q3}: 4. Total 1 + 6 + 12 + 4 = 23.
# Product transitions: q' is a function of s', so each (x, a) has as many successors as (s, a):
# 11 + (11 + 6 + 11 + 6 + 3 + 2) + 12 x 1 = 62.
#
# Equal weights. The reward of ending in class c is the sum of the weights of the objectives Z_i containing c:
# p1 (in Z1..Z4) 1, p2 (Z2, Z4) 1/2, p3 (Z3, Z4) 1/2, p4 (Z4) 1/4. Backwards (rows in the order N S E W T stop;
# among equal values the first row wins):
#   at the tulip, dry, q1, battery 1: N to the daisy gives p1 if dry (1/2) else p3: 1/2 + 1/4 = 3/4; anything
#     else keeps p3: 1/2. Choose N: 3/4.
#   at the tulip, raining, q0, battery 1: the next step is dry, so staying (S: off the grid, first of S, E, T)
#     labels the tulip: p3, 1/2; N labels the daisy first: p4, 1/4; W or stop: p4. Choose S: 1/2.
#   at the start: E (tulip): 1/2 x 3/4 + 1/2 x 1/2 = 5/8. Staying one step first and then flying to the tulip:
#     dry at step 2 with 1/2 x 1/2 + 1/2 x 1 = 3/4, so 3/4 x 1/2 + 1/4 x 1/4 = 7/16 < 5/8. N (hide): 1/4.
#     Choose E: 5/8.
#   Outcomes: p1 = 1/2 x 1/2 = 1/4 (dry twice), p3 = 1/2 x 1/2 + 1/2 = 3/4, p2 = p4 = 0.
#   Values V_i = Pr(reach Z_i): Z1 = {p1}: 1/4; Z2 = {p1, p2}: 1/4; Z3 = {p1, p3}: 1; Z4: 1. (Check: the
#   weighted value (1/4 + 1/4 + 1 + 1)/4 = 5/8.)
# Weights [1, 0, 0, 0] (only p1 counts): the same policy. E then N is the only way to p1 (1/4); in the rain the
# bee can no longer reach p1, every row scores 0, and the solver's tie pass (lexicographic by the sum of all
# objectives) picks S (p3, sum 2) over N (p4, sum 1), so again p1 = 1/4, p3 = 3/4. Without the tie pass the
# first row N would give p3 = 1/4, p4 = 1/2: this entry checks the tie pass.
# Front: the equal-weight policy reaches the largest possible value of every objective at once (p1 needs the
# tulip and then the daisy, both dry: at most 1/4; p2 needs the daisy first, two steps away, so never; V3 = 1 is
# the most), so the front is that single point: 1 vertex (at any epsilon).
# Validation: the deterministic bee flies the same paths in the physics garden, so the class frequencies match.
name: garden-tiny
garden:
  width: 2
  height: 2
  flowers: {tulip: [[1, 0]], daisy: [[1, 1]], orchid: [[0, 1]]}
bee: {start: [0, 0], battery: 2, intended: 1.0}
bird: {start: [0, 1], region: [[0, 1]]}
rain: {start: [0.5], stop: [1.0]}
preferences: garden.pdfa.yaml
sim: {cell_size: 1.0, step_seconds: 1.0, physics_hz: 30}
expect:
  model:
    mdp_states: 16
    mdp_transitions: 58
    product_states: 23
    product_transitions: 62
  policies:
    - weights: [1, 1, 1, 1]
      value: {p1: 0.25, p2: 0.25, p3: 1, p4: 1}
      outcomes: {p1: 0.25, p2: 0, p3: 0.75, p4: 0}
    - weights: [1, 0, 0, 0]
      value: {p1: 0.25, p2: 0.25, p3: 1, p4: 1}
      outcomes: {p1: 0.25, p2: 0, p3: 0.75, p4: 0}
  front:
    epsilon: 1e-6
    vertices: 1
  validation:
    - engine: physics
      seed: 1
      rollouts: 2000
      verdict: PASS
