# Bob's garden (scenarios/garden.yaml) with his preferences written as LTLf formulas (scenarios/garden.prefs.yaml,
# docs/preferences.md) instead of the hand-written PDFA: compiled, they give a PDFA isomorphic to
# scenarios/garden.pdfa.yaml, hence the same product and the same policies.
name: garden-ltlf
garden:
  width: 5
  height: 4
  flowers: {tulip: [[4, 3]], orchid: [[1, 1]], daisy: [[0, 2]]}
bee: {start: [0, 0], battery: 12, intended: 1.0}
bird:
  start: [3, 1]
  region: [[2, 0], [3, 0], [4, 0], [2, 1], [3, 1], [4, 1]]
rain: {start: [0.2, 0.4, 0.6, 0.8, 1.0], stop: [0.2, 0.4, 0.6, 0.8, 1.0]}
preferences: garden.prefs.yaml
sim: {cell_size: 1.0, step_seconds: 1.0, physics_hz: 30}
expect:
  model:
    mdp_states: 10460
    mdp_transitions: 280643
    product_states: 36649
    product_transitions: 946467
  policies:
    - weights: [1, 1, 1, 1]
      value: {p1: 0.24062985801718517, p2: 0.29328434098974665, p3: 0.939267609017657, p4: 1}
      outcomes: {p1: 0.24062985801718517, p2: 0.052654482972561485, p3: 0.6986377510004719, p4: 0.008077908009781434}
  front:
    epsilon: 1e-3
    vertices: 18
