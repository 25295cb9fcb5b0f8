# Bob's garden, the case study of the paper (exact semantics: docs/scenario-format.md).
# Deterministic bee: its abstract MDP has 10,460 states and 280,643 transitions.
name: garden
garden:
  width: 5
  height: 4
  flowers: {tulip: [[4, 3]], orchid: [[1, 1]], daisy: [[0, 2]]}
bee: {start: [0, 0], battery: 12, intended: 1.0}
bird:
  start: [3, 1]
  region: [[2, 0], [3, 0], [4, 0], [2, 1], [3, 1], [4, 1]]
rain: {start: [0.2, 0.4, 0.6, 0.8, 1.0], stop: [0.2, 0.4, 0.6, 0.8, 1.0]}
preferences: garden.pdfa.yaml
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
    - weights: [0.4, 0.3, 0.2, 0.1]
      value: {p1: 0.24062985801718517, p2: 0.4273506289042377, p3: 0.7985706421352524, p4: 0.9999999999999998}
      outcomes: {p1: 0.24062985801718517, p2: 0.18672077088705252, p3: 0.5579407841180672, p4: 0.014708586977694862}
    - weights: [1, 1, 1, 1, 1, 1]
      order: strong
      value: {up(p1): 0.2406298580171853, up(p2): 0.2932843409897468, up(p3): 0.9392676090176564, up(p4): 0.9999999999999993, "up{p2,p3}": 0.9919220919902179, "up{}": 0}
      outcomes: {p1: 0.2406298580171853, p2: 0.05265448297256152, p3: 0.6986377510004711, p4: 0.008077908009781433}
    - weights: [1, 1, 1, 1]
      order: weak-star
      value: {not-down(p1): 0, not-down(p2): 0.9392676090176564, not-down(p3): 0.2932843409897468, not-down(p4): 0.9919220919902179}
      outcomes: {p1: 0.2406298580171853, p2: 0.05265448297256152, p3: 0.6986377510004711, p4: 0.008077908009781433}
  front:
    epsilon: 1e-3
    vertices: 18
  validation:
    - engine: physics
      seed: 1
      rollouts: 2000
      verdict: PASS
