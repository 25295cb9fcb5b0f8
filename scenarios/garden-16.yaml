name: garden-16
garden:
  width: 16
  height: 16
  flowers:
    tulip: [[8, 9], [15, 15]]
    orchid: [[1, 1], [13, 4]]
    daisy: [[0, 8], [10, 14]]
bee: {start: [0, 0], battery: 32, intended: 0.7}
bird:
  start: [8, 5]
  region: [[7, 4], [8, 4], [9, 4], [7, 5], [8, 5], [9, 5], [7, 6], [8, 6], [9, 6]]
rain: {start: [0.2, 0.4, 0.6, 0.8, 1.0], stop: [0.2, 0.4, 0.6, 0.8, 1.0]}
preferences: garden.pdfa.yaml
# The 16 x 16 garden of issue 17 (docs/benchmarks.md, "Scale"): 1,628,839 product states and 162.7 M product
# transitions, planned on the implicit product. The outcomes are the stored product's.
expect:
  model:
    mdp_states: 413249
    mdp_transitions: 42124542
    product_states: 1628839
    product_transitions: 162727203
  policies:
    - weights: [1, 1, 1, 1]
      value: {p1: 0.24349466883167364, p2: 0.35203314727249296, p3: 0.8472974595086027, p4: 1.0000000000000018}
      outcomes: {p1: 0.2434946688316743, p2: 0.1085384784408194, p3: 0.6038027906769264, p4: 0.044164062050579767}
