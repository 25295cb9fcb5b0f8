# poplar::io: the file formats (PRISM, DRN, DOT, PDFA YAML, policy JSON/CSV, preference specifications), apart
# from the algorithms.
poplar_module(io
    PUBLIC_DEPS poplar::model poplar::automata poplar::product poplar::solve poplar::prefs nlohmann_json::nlohmann_json
    PRIVATE_DEPS poplar::base yaml-cpp)
