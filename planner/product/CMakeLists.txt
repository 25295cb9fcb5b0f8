# poplar::product: the product MDP x PDFA, its reachability objectives and the stochastic orders behind them.
poplar_module(product PUBLIC_DEPS poplar::model poplar::automata poplar::base)
