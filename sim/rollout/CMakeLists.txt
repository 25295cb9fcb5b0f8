# poplar::rollout: policy execution over any product (engines and the engine factory, rollout policy, model
# sampler, parallel runner, default thread count).
find_package(TBB REQUIRED)
poplar_module(rollout
    PUBLIC_DEPS poplar::model poplar::automata poplar::product poplar::solve poplar::base
    PRIVATE_DEPS TBB::tbb)
