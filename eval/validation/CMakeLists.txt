# poplar::validation: rollout tallies against the planner's predictions, and the reports.
poplar_module(validation
    PUBLIC_DEPS poplar::product poplar::stats poplar::rollout nlohmann_json::nlohmann_json
    PRIVATE_DEPS poplar::base)
