# poplar::regression: the scenarios' expect: sections, the regression runner and its reports.
poplar_module(regression
    PUBLIC_DEPS poplar::validation poplar::garden poplar::automata poplar::product nlohmann_json::nlohmann_json
    PRIVATE_DEPS poplar::base poplar::io poplar::solve poplar::rollout yaml-cpp)
