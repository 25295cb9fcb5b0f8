# A 4 x 4 garden where the bird's region covers a flower: the orchid at (3, 3) is labelled only while the bird is
# elsewhere, and a bee that meets the bird there must hide. Longer rain arrays than the paper's, with a zero entry
# (no rain after two dry steps) and last entries below 1 (the counters then stay at their last index). Stochastic
# bee (intended move 0.75), battery 9. The expectations below were recorded by `poplar regress --update` and are
# cross-checked once by an independent expectimax over the garden semantics (tests/eval/test_regression.cpp).
# The front is computed at epsilon 1e-4 to keep the suite fast.
#
#   y=3  tulip  .      bird   orchid+bird
#   y=2  .      .      bird*  bird          (* the bird's start)
#   y=1  .      .      .      .
#   y=0  bee    .      .      daisy
name: garden-bird-flower
garden:
  width: 4
  height: 4
  flowers: {tulip: [[0, 3]], daisy: [[3, 0]], orchid: [[3, 3]]}
bee: {start: [0, 0], battery: 9, intended: 0.75}
bird:
  start: [2, 2]
  region: [[2, 2], [3, 2], [2, 3], [3, 3]]
rain:
  start: [0.1, 0.3, 0.0, 0.5, 0.7, 0.9, 0.6]
  stop: [0.3, 0.5, 0.2, 0.8]
preferences: garden.pdfa.yaml
sim: {cell_size: 1.0, step_seconds: 1.0, physics_hz: 30}
expect:
  model:
    mdp_states: 4064
    mdp_transitions: 261091
    product_states: 10391
    product_transitions: 564185
  policies:
    - weights: [1, 1, 1, 1]
      value: {p1: 0.3406890566417884, p2: 0.3411464691976215, p3: 0.9548877614756334, p4: 0.9999999999999998}
      outcomes: {p1: 0.3406890566417884, p2: 0.0004574125558331122, p3: 0.614198704833845, p4: 0.044654825968533325}
    - weights: [0.1, 0.5, 0.3, 0.1]
      value: {p1: 0.3406890566417884, p2: 0.3444573190633298, p3: 0.9507759734111493, p4: 0.9999999999999999}
      outcomes: {p1: 0.3406890566417884, p2: 0.003768262421541454, p3: 0.6100869167693609, p4: 0.04545576416730911}
  front:
    epsilon: 1e-4
    vertices: 15
  validation:
    - engine: physics
      seed: 1
      rollouts: 2000
      verdict: PASS
