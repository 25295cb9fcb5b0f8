# A 3 x 2 garden for the brute-force cross-check of chargers and failures: chargers at (0, 0), the bee's start,
# and at (2, 1), under the bird's region, so the bee may charge while hiding; a battery of 3, a stochastic bee,
# steps that fail with probability 0.1, and an obstacle at (1, 1).
#
#   y=1  daisy  #      charger+bird*
#   y=0  bee+charger   tulip   orchid+bird     (# obstacle; * the bird's start)
name: small-charger
garden:
  width: 3
  height: 2
  flowers: {tulip: [[1, 0]], daisy: [[0, 1]], orchid: [[2, 0]]}
  obstacles: [[1, 1]]
  chargers: [[0, 0], [2, 1]]
bee: {start: [0, 0], battery: 3, intended: 0.8, failure: 0.1}
bird: {start: [2, 1], region: [[2, 1], [2, 0]]}
rain: {start: [0.4], stop: [0.6]}
preferences: ../../../scenarios/garden.pdfa.yaml
