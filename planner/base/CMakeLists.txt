# poplar::base: errors, counter-based randomness, atomic files, number formatting, text files and the strict YAML
# reader of every file format (its public header takes yaml-cpp nodes, hence PUBLIC).
poplar_module(base PUBLIC_DEPS yaml-cpp)
