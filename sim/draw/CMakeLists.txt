# poplar::draw: images, colours, text and drawing primitives shared by render and plot. opencv_core is PUBLIC
# because cv_image.h and primitives.h take cv::Mat: they are the drawing API of render's and plot's private code
# (image.h, the API their own public headers use, is free of OpenCV).
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
poplar_module(draw PUBLIC_DEPS opencv_core PRIVATE_DEPS poplar::base opencv_imgproc opencv_imgcodecs)
