# poplar::render: off-screen drawing of rollouts (frames, videos, contact sheets) from plain snapshots.
# OpenCV types appear in no public header of this target.
find_package(OpenCV REQUIRED COMPONENTS core imgproc videoio)
poplar_module(render
    PUBLIC_DEPS poplar::draw poplar::garden
    PRIVATE_DEPS poplar::base opencv_core opencv_imgproc opencv_videoio)
