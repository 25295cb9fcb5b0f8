# A larger garden: 7 x 5 cells with several flowers of each kind, a bird roaming a 2 x 3 block in the middle,
# a slightly unreliable bee (intended move 0.85) and a battery of 10. The expectations below were recorded by
# `poplar regress --update` and are cross-checked once by an independent expectimax over the garden semantics
# (tests/eval/test_regression.cpp). The front is computed at epsilon 1e-3 to keep the suite fast.
#
#   y=4  tulip  .      .      .      .      .      tulip
#   y=3  .      .      orchid .      .      .      .
#   y=2  daisy  .      .      bird   bird   tulip  .
#   y=1  .      orchid .      bird*  bird   .      daisy
#   y=0  bee    .      .      bird   bird   .      .        (* the bird's start; the bee starts at (0, 0))
name: garden-large
garden:
  width: 7
  height: 5
  flowers:
    tulip: [[0, 4], [6, 4], [5, 2]]
    daisy: [[0, 2], [6, 1]]
    orchid: [[1, 1], [2, 3]]
bee: {start: [0, 0], battery: 10, intended: 0.85}
bird:
  start: [3, 1]
  region: [[3, 0], [4, 0], [3, 1], [4, 1], [3, 2], [4, 2]]
rain: {start: [0.2, 0.4, 0.6, 0.8, 1.0], stop: [0.2, 0.4, 0.6, 0.8, 1.0]}
preferences: garden.pdfa.yaml
sim: {cell_size: 1.0, step_seconds: 1.0, physics_hz: 30}
expect:
  model:
    mdp_states: 11630
    mdp_transitions: 854981
    product_states: 43393
    product_transitions: 2965260
  policies:
    - weights: [1, 1, 1, 1]
      value: {p1: 0.4345771401150681, p2: 0.7699499650711656, p3: 0.6405899456075191, p4: 1.0000000000000002}
      outcomes: {p1: 0.4345771401150681, p2: 0.33537282495609755, p3: 0.20601280549245107, p4: 0.02403722943638343}
    - weights: [0.4, 0.3, 0.2, 0.1]
      value: {p1: 0.4340232942099042, p2: 0.7768215050528449, p3: 0.6335795009325508, p4: 1.0000000000000002}
      outcomes: {p1: 0.4340232942099042, p2: 0.3427982108429407, p3: 0.19955620672264657, p4: 0.023622288224508722}
    - weights: [0.1, 0.6, 0.1, 0.2]
      value: {p1: 0.33570464349440116, p2: 0.9054310543060158, p3: 0.41392868105259567, p4: 1}
      outcomes: {p1: 0.33570464349440116, p2: 0.5697264108116146, p3: 0.07822403755819453, p4: 0.01634490813578979}
  front:
    epsilon: 1e-3
    vertices: 13
  validation:
    - engine: physics
      seed: 1
      rollouts: 2000
      verdict: PASS
