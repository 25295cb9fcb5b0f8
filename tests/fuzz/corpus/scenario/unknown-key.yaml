name: unknown-key
garden: {width: 2, height: 2, flowers: {}}
bee: {start: [0, 0], battery: 3}
bird:
  start: [1, 1]
  region: [[1, 1]]
  speed: 2
rain: {start: [1.0], stop: [1.0]}
