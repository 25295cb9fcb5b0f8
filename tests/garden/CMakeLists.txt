# Physics rollouts through the rollout engine, and their agreement with the garden MDP (a G-test: poplar::stats Eigen3::Eigen).
poplar_test(garden DEPS poplar::garden poplar::io poplar::stats Eigen3::Eigen)
