# Bob's garden (deterministic bee, docs/garden.md) with a charger at (0, 1) and a battery of 6: the tulip at
# (4, 3) is 7 steps from the start, so the bee must charge on its way (from the charger it is exactly 6 steps).
# Charging (C) refills the battery, so the model is cyclic; every step but stop fails with probability 0.02 and
# ends the run (Assumption 1 holds). Solved by interval iteration. A bee at the tulip has an empty battery, so no
# flower after it is reachable (p1 = 0); the equal weights prefer the daisy and the orchid beside the charger (p2),
# the weights [0.1, 0.1, 0.7, 0.1] the charging flight to the tulip (p3).
#
#   y=3  .        .      .      .      tulip
#   y=2  daisy    .      .      .      .
#   y=1  charger  orchid bird   bird*  bird
#   y=0  bee      .      bird   bird   bird      (* the bird's start)
name: garden-charger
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
sim: {cell_size: 1.0, step_seconds: 1.0, physics_hz: 30}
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
    - weights: [0.1, 0.1, 0.7, 0.1]
      value: {p1: 0, p2: 0.16230826687559596, p3: 0.2804455184324776, p4: 0.9999999999999994}
      outcomes: {p1: 0, p2: 0.16230826687559596, p3: 0.2804455184324776, p4: 0.5572462146919259}
  front:
    epsilon: 1e-3
    vertices: 7
  validation:
    - engine: physics
      seed: 1
      rollouts: 10000
      weights: [[1, 1, 1, 1], [0.1, 0.1, 0.7, 0.1]]
      verdict: PASS
