# All of this garden's extensions at once on a larger grid (6 x 4): two birds, a hedge with a gap, a charger and
# failing steps. The tulip at (5, 3) lies behind the hedge of row 2, reachable through its gaps at (0, 2) and
# (3, 2), 7 steps from the charger at (0, 1) and 8 from the start, with a battery of 7: the bee must charge. The
# first bird roams the south-east, the second the two cells of the orchid's column; every step but stop fails
# with probability 0.05. Shorter rain arrays than the paper's keep the (cyclic) model small.
#
#   y=3  daisy    .      .      .      .      tulip
#   y=2  gap      #      #      gap    #      #          (# hedge)
#   y=1  charger  orchid+bird2  .      bird1  bird1* bird1
#   y=0  bee      bird2* .      bird1  bird1  bird1      (* the birds' starts)
name: garden-world
garden:
  width: 6
  height: 4
  flowers: {tulip: [[5, 3]], orchid: [[1, 1]], daisy: [[0, 3]]}
  obstacles: [[1, 2], [2, 2], [4, 2], [5, 2]]
  chargers: [[0, 1]]
bee: {start: [0, 0], battery: 7, intended: 1.0, failure: 0.05}
birds:
  - {start: [4, 1], region: [[3, 0], [4, 0], [5, 0], [3, 1], [4, 1], [5, 1]]}
  - {start: [1, 0], region: [[1, 0], [1, 1]]}
rain: {start: [0.3, 0.6, 1.0], stop: [0.5, 1.0]}
preferences: garden.pdfa.yaml
sim: {cell_size: 1.0, step_seconds: 1.0, physics_hz: 30}
expect:
  model:
    mdp_states: 5754
    mdp_transitions: 252394
    product_states: 21274
    product_transitions: 922514
  policies:
    - weights: [1, 1, 1, 1]
      value: {p1: 0, p2: 0.6018229253214554, p3: 0, p4: 0.999999999999999}
      outcomes: {p1: 0, p2: 0.6018229253214554, p3: 0, p4: 0.3981770746785436}
    - weights: [0.1, 0.1, 0.7, 0.1]
      value: {p1: 0, p2: 0.18223783515105502, p3: 0.2254803562068473, p4: 0.999999999999999}
      outcomes: {p1: 0, p2: 0.18223783515105502, p3: 0.2254803562068473, p4: 0.5922818086420971}
  front:
    epsilon: 1e-3
    vertices: 8
  validation:
    - engine: physics
      seed: 1
      rollouts: 2000
      weights: [[1, 1, 1, 1], [0.1, 0.1, 0.7, 0.1]]
      verdict: PASS
