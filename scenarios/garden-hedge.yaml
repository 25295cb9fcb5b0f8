# Bob's garden (deterministic bee, docs/garden.md) with a hedge across row 2, between the start and the tulip:
# obstacles at (1, 2), (2, 2) and (4, 2). The bee passes north only through the gap at (3, 2) or over the daisy
# at (0, 2); a move into the hedge leaves it where it is (in the physics garden it bumps against the boxes).
#
#   y=3  .      .      .      .      tulip
#   y=2  daisy  #      #      gap    #          (# hedge)
#   y=1  .      orchid bird   bird*  bird
#   y=0  bee    .      bird   bird   bird       (* the bird's start)
name: garden-hedge
garden:
  width: 5
  height: 4
  flowers: {tulip: [[4, 3]], orchid: [[1, 1]], daisy: [[0, 2]]}
  obstacles: [[1, 2], [2, 2], [4, 2]]
bee: {start: [0, 0], battery: 12, intended: 1.0}
bird:
  start: [3, 1]
  region: [[2, 0], [3, 0], [4, 0], [2, 1], [3, 1], [4, 1]]
rain: {start: [0.2, 0.4, 0.6, 0.8, 1.0], stop: [0.2, 0.4, 0.6, 0.8, 1.0]}
preferences: garden.pdfa.yaml
sim: {cell_size: 1.0, step_seconds: 1.0, physics_hz: 30}
expect:
  model:
    mdp_states: 8960
    mdp_transitions: 239143
    product_states: 30145
    product_transitions: 770591
  policies:
    - weights: [1, 1, 1, 1]
      value: {p1: 0.1904024226038519, p2: 0.27965005648181934, p3: 0.8962200554029913, p4: 1.0000000000000002}
      outcomes: {p1: 0.1904024226038519, p2: 0.08924763387796744, p3: 0.7058176327991394, p4: 0.014532310719041415}
    - weights: [0.4, 0.3, 0.2, 0.1]
      value: {p1: 0.1904024226038519, p2: 0.4757868489438658, p3: 0.6704546661958488, p4: 0.9999999999999998}
      outcomes: {p1: 0.1904024226038519, p2: 0.28538442634001393, p3: 0.48005224359199694, p4: 0.04416090746413709}
  front:
    epsilon: 1e-3
    vertices: 18
  validation:
    - engine: physics
      seed: 1
      rollouts: 2000
      verdict: PASS
