# The stochastic garden (intended move 0.7) with wind the planner does not know, for validation studies
# (docs/validation.md): in one decision step in ten a gust of 18 N blows west. The bee's thrust limit is 20 N and
# it ends steps off the commanded cell from about 17 N against it (docs/simulator.md), so the gusts change where
# the bee goes; a steady wind below that threshold would only offset it within its cell. Same abstract MDP and
# product as garden-stochastic.yaml.
name: garden-windy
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
sim:
  cell_size: 1.0
  step_seconds: 1.0
  physics_hz: 30
  wind: {direction_deg: 180, strength: 0, gust_probability: 0.1, gust_strength: 18}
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
