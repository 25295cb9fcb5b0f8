# A 2 x 2 garden for the brute-force cross-check: a flower kind on two cells, a flower inside the bird's
# region (so hiding hides a flower), a stochastic bee, and rain arrays longer than 5 whose last entries are
# below 1 (the counters then stay at their last index) with zero entries (no change at that count).
name: small-2x2
garden:
  width: 2
  height: 2
  flowers:
    rose: [[0, 1], [1, 0]]
    lily: [[1, 1]]
bee: {start: [0, 0], battery: 6, intended: 0.55}
bird: {start: [1, 1], region: [[1, 0], [1, 1]]}
rain:
  start: [0.0, 0.3, 0.5, 0.25, 0.1, 0.9, 0.6]
  stop: [0.1, 0.0, 0.35]
