# The 32 x 32 garden of issue 17 (docs/benchmarks.md, "Scale"): garden-16 (and garden.yaml) scaled up, battery 64,
# one bird roaming a 4 x 4 block in the middle, two flowers of each kind spread over the grid. 5.6 M MDP states,
# 22.0 M product states and 2.55 G product transitions: planned on the implicit product of the garden generated on
# demand (GardenRows); the stored product would need about 50 GB. It is marked slow (`expect.slow`), so that the
# default regression run (`poplar regress scenarios`, ctest "regress: scenarios/") leaves it out: about 1.5 minutes
# and 5 GB. `poplar regress --slow only scenarios` (or naming this file) runs it; ctest does when configured with
# -DPOPLAR_SLOW_TESTS=ON (`ctest -L slow`).
name: garden-32
garden:
  width: 32
  height: 32
  flowers:
    tulip: [[16, 18], [31, 31]]
    orchid: [[2, 2], [26, 8]]
    daisy: [[0, 16], [20, 28]]
bee: {start: [0, 0], battery: 64, intended: 0.7}
bird:
  start: [16, 10]
  region: [[15, 9], [16, 9], [17, 9], [18, 9],
           [15, 10], [16, 10], [17, 10], [18, 10],
           [15, 11], [16, 11], [17, 11], [18, 11],
           [15, 12], [16, 12], [17, 12], [18, 12]]
rain: {start: [0.2, 0.4, 0.6, 0.8, 1.0], stop: [0.2, 0.4, 0.6, 0.8, 1.0]}
preferences: garden.pdfa.yaml
expect:
  slow: true
  model:
    mdp_states: 5567740
    mdp_transitions: 651825989
    product_states: 22041121
    product_transitions: 2554465861
  policies:
    - weights: [1, 1, 1, 1]
      value: {p1: 0.24234135712443955, p2: 0.28306670981730525, p3: 0.9507274476740488, p4: 0.9999999999998639}
      outcomes: {p1: 0.24234135712443955, p2: 0.04072535269286568, p3: 0.7083860905496093, p4: 0.008547199632949323}
