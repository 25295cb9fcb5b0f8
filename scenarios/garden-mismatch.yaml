# The stochastic garden with a deliberate model mismatch, for validation studies (docs/validation.md): the planner
# believes the bee's intended move succeeds with 0.7 (bee.intended), the simulator flies it with 0.6
# (sim.intended; each perpendicular move and staying then get 0.4/3 instead of 0.1). Same abstract MDP and
# product as garden-stochastic.yaml: 10,460 states and 779,396 transitions.
name: garden-mismatch
garden:
  width: 5
  height: 4
  flowers: {tulip: [[4, 3]], orchid: [[1, 1]], daisy: [[0, 2]]}
bee: {start: [0, 0], battery: 12, intended: 0.7}
bird:
  start: [3, 1]
  region: [[2, 0], [3, 0], [4, 0], [2, 1], [3, 1], [4, 1]]
rain: {start: [0.2, 0.4, 0.6, 0.8, 1.0], stop: [0.2, 0.4, 0.6, 0.8, 1.0]}
preferences: garden.pdfa.yaml
sim: {cell_size: 1.0, step_seconds: 1.0, physics_hz: 30, intended: 0.6}
expect:
  model:
    mdp_states: 10460
    mdp_transitions: 779396
    product_states: 36649
    product_transitions: 2635596
  policies:
    - weights: [1, 1, 1, 1]
      value: {p1: 0.004982094913727885, p2: 0.8274777854607863, p3: 0.11865948448176525, p4: 1.0000000000000002}
      outcomes: {p1: 0.004982094913727885, p2: 0.8224956905470584, p3: 0.11367738956803736, p4: 0.0588448249711765}
  validation:
    - engine: model
      seed: 1
      rollouts: 5000
      verdict: PASS
    - engine: physics
      seed: 1
      rollouts: 5000
      verdict: FAIL
