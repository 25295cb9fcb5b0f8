# poplar::regression: the scenarios' expect: sections, the regression runner and its reports. It knows worlds only
# through poplar::rollout's World and WorldFormat (the CLI hands it the garden's), never the garden itself.
poplar_module(regression
    PUBLIC_DEPS poplar::validation poplar::rollout poplar::automata poplar::product nlohmann_json::nlohmann_json
    PRIVATE_DEPS poplar::base poplar::io poplar::model poplar::solve yaml-cpp)
