# A 3 x 3 garden for the brute-force cross-check of several birds: two birds with overlapping regions (both may
# be in (1, 1)), the second one's region covering the rose at (1, 0), so either bird can hide the bee.
#
#   y=2  .      bird1  bird1*
#   y=1  .      both   bird1
#   y=0  bee    rose+bird2*     .     (* the birds' starts: (2, 2) and (1, 0))
name: small-two-birds
garden:
  width: 3
  height: 3
  flowers: {rose: [[1, 0]], lily: [[0, 2]]}
bee: {start: [0, 0], battery: 4, intended: 0.7}
birds:
  - {start: [2, 2], region: [[2, 2], [2, 1], [1, 2], [1, 1]]}
  - {start: [1, 0], region: [[1, 0], [1, 1]]}
rain: {start: [0.5, 1.0], stop: [0.5]}
