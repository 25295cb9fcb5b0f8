// Loads the drawing module (drawing.h) with dlopen, next to the running executable.

#include "drawing.h"

#include <dlfcn.h>

#include <system_error>

namespace poplar::cli {

namespace {

/// The module's path: POPLAR_DRAWING_MODULE in the folder of /proc/self/exe (symbolic links resolved, so a
/// link to the executable finds the module beside the real file).
std::filesystem::path modulePath() {
    std::error_code error;
    const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", error);
    if (error) throw DrawingUnavailable("cannot find the poplar executable (/proc/self/exe): " + error.message());
    return exe.parent_path() / POPLAR_DRAWING_MODULE;
}

std::string lastDlError() {
    const char* reason = dlerror();
    return reason ? reason : "unknown reason";
}

}  // namespace

const Drawing& DrawingModule::get() {
    if (drawing_) return *drawing_;
    const std::filesystem::path path = modulePath();
    const std::string failed = "cannot load the drawing module " + path.string() +
                               " (plan --plot, validate and "
                               "render need it; building the poplar target builds it): ";
    // Never unloaded: OpenCV and the codecs it loads may keep threads and exit handlers until the process ends.
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) throw DrawingUnavailable(failed + lastDlError());
    const auto factory = reinterpret_cast<DrawingFactory>(dlsym(handle, kDrawingFactory));
    if (!factory) throw DrawingUnavailable(failed + lastDlError());
    drawing_.reset(factory());
    return *drawing_;
}

}  // namespace poplar::cli
