# The shipped scenarios are gardens (poplar::garden), checked against an expectimax written in the test.
poplar_test(regression DEPS poplar::regression poplar::garden poplar::io)
