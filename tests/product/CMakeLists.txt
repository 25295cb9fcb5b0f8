poplar_test(product DEPS poplar::product poplar::io)
