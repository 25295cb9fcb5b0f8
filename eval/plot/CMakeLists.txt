# poplar::plot: charts as PNG (Pareto-front scatter-plot matrix, predicted-vs-empirical bar chart).
# OpenCV types appear in no public header of this target.
find_package(OpenCV REQUIRED COMPONENTS core imgproc)
poplar_module(plot PUBLIC_DEPS poplar::draw poplar::product poplar::solve PRIVATE_DEPS poplar::base opencv_core opencv_imgproc)
