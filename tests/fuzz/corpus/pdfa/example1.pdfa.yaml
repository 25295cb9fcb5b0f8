# Example 1 of the paper (Section II-B): outcomes U = {a, b, c, d} with a > b, b > d, c > d, a > c, a > d.
# One absorbing state per outcome; no propositions, so the only label is the empty one.
propositions: []
states: [qa, qb, qc, qd]
initial: qa
transitions:
  - {from: qa, guard: "true", to: qa}
  - {from: qb, guard: "true", to: qb}
  - {from: qc, guard: "true", to: qc}
  - {from: qd, guard: "true", to: qd}
classes: {a: [qa], b: [qb], c: [qc], d: [qd]}
better:
  - [a, b]
  - [b, d]
  - [c, d]
  - [a, c]
  - [a, d]
