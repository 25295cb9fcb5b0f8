# garden-charger.yaml with wind the planner does not know, for validation studies (docs/validation.md): in one
# decision step in ten a gust of 18 N blows west, as in garden-windy.yaml. The bee's thrust limit is 20 N and it
# ends steps off the commanded cell from about 17 N against it (docs/simulator.md), so the gusts change where the
# bee goes and validation in the physics garden fails; on the model engine it passes. Same abstract MDP and
# product as garden-charger.yaml.
name: garden-charger-windy
garden:
  width: 5
  height: 4
  flowers: {tulip: [[4, 3]], orchid: [[1, 1]], daisy: [[0, 2]]}
  chargers: [[0, 1]]
bee: {start: [0, 0], battery: 6, intended: 1.0, failure: 0.02}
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
    mdp_states: 4918
    mdp_transitions: 133102
    product_states: 18008
    product_transitions: 481904
  policies:
    - weights: [1, 1, 1, 1]
      value: {p1: 0, p2: 0.8625686022194297, p3: 0, p4: 0.9999999999999994}
      outcomes: {p1: 0, p2: 0.8625686022194297, p3: 0, p4: 0.1374313977805698}
  validation:
    - engine: model
      seed: 1
      rollouts: 10000
      weights: [[1, 1, 1, 1], [0.1, 0.1, 0.7, 0.1]]
      verdict: PASS
    - engine: physics
      seed: 1
      rollouts: 10000
      weights: [[1, 1, 1, 1], [0.1, 0.1, 0.7, 0.1]]
      verdict: FAIL
