# Every key of the format, with non-default simulator settings and an `expect:` section.
name: all-keys
garden: {width: 5, height: 4, flowers: {tulip: [[4, 3]], orchid: [[1, 1]], daisy: [[0, 2]]}}
bee: {start: [0, 0], battery: 12, intended: 1.0}
bird: {start: [3, 1], region: [[2, 0], [3, 0], [4, 0], [2, 1], [3, 1], [4, 1]]}
rain: {start: [0.2, 0.4, 0.6, 0.8, 1.0], stop: [0.2, 0.4, 0.6, 0.8, 1.0]}
preferences: ../prefs/some.pdfa.yaml
order: strong
sim: {cell_size: 0.5, step_seconds: 2.0, physics_hz: 60, intended: 0.6,
      wind: {direction_deg: 90, strength: 0.5, gust_probability: 0.1, gust_strength: 1.0}}
expect:
  mdp: {states: 10460, transitions: 280643}
  anything: [goes, here]
