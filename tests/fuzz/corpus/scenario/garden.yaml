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
