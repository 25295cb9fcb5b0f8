# poplar::rollout: policy execution over any product (engines, rollout policy, model sampler, parallel runner).
find_package(TBB REQUIRED)
poplar_module(rollout PUBLIC_DEPS poplar::model poplar::product poplar::solve poplar::base PRIVATE_DEPS TBB::tbb)
