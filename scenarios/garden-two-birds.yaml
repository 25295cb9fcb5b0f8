# Bob's garden (deterministic bee, docs/garden.md) with a second bird: it roams the 2 x 2 block (1..2, 1..2)
# around the orchid and starts at (1, 2). The first bird is the paper's, in the south-east. Both move on their
# own, may meet in (2, 1), and either one in the bee's cell makes it hide and hides the flower there: the orchid
# is now seen only when the second bird is elsewhere.
#
#   y=3  .      .      .      .      tulip
#   y=2  daisy  bird2* bird2  .      .
#   y=1  .      orchid+bird2  bird1+bird2   bird1* bird1
#   y=0  bee    .      bird1  bird1  bird1          (* the birds' starts)
name: garden-two-birds
garden:
  width: 5
  height: 4
  flowers: {tulip: [[4, 3]], orchid: [[1, 1]], daisy: [[0, 2]]}
bee: {start: [0, 0], battery: 12, intended: 1.0}
birds:
  - {start: [3, 1], region: [[2, 0], [3, 0], [4, 0], [2, 1], [3, 1], [4, 1]]}
  - {start: [1, 2], region: [[1, 1], [2, 1], [1, 2], [2, 2]]}
rain: {start: [0.2, 0.4, 0.6, 0.8, 1.0], stop: [0.2, 0.4, 0.6, 0.8, 1.0]}
preferences: garden.pdfa.yaml
sim: {cell_size: 1.0, step_seconds: 1.0, physics_hz: 30}
expect:
  model:
    mdp_states: 41810
    mdp_transitions: 3141649
    product_states: 147043
    product_transitions: 10610149
  policies:
    - weights: [1, 1, 1, 1]
      value: {p1: 0.19565938343714687, p2: 0.2046849118770411, p3: 0.9744712963071714, p4: 1.0000000000000022}
      outcomes: {p1: 0.19565938343714687, p2: 0.009025528439894244, p3: 0.7788119128700246, p4: 0.016503175252936566}
    - weights: [0.4, 0.3, 0.2, 0.1]
      value: {p1: 0.19271123339333887, p2: 0.4067521453464835, p3: 0.7421141873514808, p4: 1.000000000000002}
      outcomes: {p1: 0.19271123339333887, p2: 0.21404091195314462, p3: 0.549402953958142, p4: 0.04384490069537658}
  front:
    epsilon: 1e-3
    vertices: 19
  validation:
    - engine: physics
      seed: 1
      rollouts: 2000
      verdict: PASS
