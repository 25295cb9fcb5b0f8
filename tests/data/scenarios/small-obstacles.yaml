# A 3 x 3 garden for the brute-force cross-check of obstacles: the centre (1, 1) and the cell (0, 2) are
# obstacles, so the bee walks around the centre; a stochastic bee, whose sideways slips into an obstacle or off
# the grid also leave it where it is.
#
#   y=2  #      .      rose
#   y=1  .      #      bird
#   y=0  bee    .      bird*     (# obstacle; * the bird's start)
name: small-obstacles
garden:
  width: 3
  height: 3
  flowers: {rose: [[2, 2]]}
  obstacles: [[1, 1], [0, 2]]
bee: {start: [0, 0], battery: 7, intended: 0.6}
bird: {start: [2, 0], region: [[2, 0], [2, 1]]}
rain: {start: [0.3, 0.6], stop: [0.5]}
