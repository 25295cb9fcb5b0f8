#pragma once
// The CLI's drawing jobs (plan --plot, validate's charts, render's videos, frames and contact sheets) behind a
// narrow interface. The drawing module (tools/drawing, a shared library that links poplar::render, poplar::plot
// and OpenCV) implements it, and the CLI loads it the first time a command draws: the poplar executable itself
// links no OpenCV, whose ~240 shared libraries would cost every command 0.15 s to start (docs/architecture.md,
// "The drawing module").

#include <cstddef>
#include <filesystem>
#include <functional>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "poplar/garden/scenario.h"
#include "poplar/garden/snapshot.h"
#include "poplar/solve/plan.h"
#include "poplar/validation/validation.h"

namespace poplar::cli {

/// What every frame of a garden rollout shows besides the rollout itself.
struct FrameSetup {
    const sim::Scenario* scenario = nullptr;
    std::vector<std::string> classNames;  ///< the automaton's classes in order
    std::string title;                    ///< the HUD heading
    int width = 1280;
    int height = 720;
};

/// One rollout to draw: its snapshots (oldest first; one per physics step) and the subtitle of its frames.
struct RolloutPoses {
    std::span<const sim::Snapshot> poses;
    std::string subtitle;
};

/// render's video and/or PNG frames of one rollout, ending with a summary card.
struct MovieJob {
    FrameSetup frame;
    RolloutPoses rollout;
    // The summary card: the class reached, its predicted probability, the steps taken, further lines.
    std::string className;
    double predicted = -1;
    int steps = 0;
    std::vector<std::string> details;
    double fps = 0;                                ///< output frame rate; 0: one frame per snapshot
    double holdSeconds = 2;                        ///< how long the summary card stays
    double videoFps = 30;                          ///< the video's frame rate
    std::filesystem::path video;                   ///< the video file ("" for none)
    std::filesystem::path frames;                  ///< the folder of PNG frames ("" for none)
    std::function<void(const std::string&)> warn;  ///< told before the frames when the video's codec is replaced
};

/// What writeMovie wrote.
struct MovieWritten {
    std::size_t frames = 0;
    std::filesystem::path video;  ///< the video actually written (another extension after a codec fallback)
    std::string codec;            ///< e.g. "avc1"
};

/// render --grid: the final frames of several rollouts as one PNG.
struct SheetJob {
    FrameSetup frame;
    std::vector<RolloutPoses> rollouts;
    std::vector<std::string> captions;  ///< one per rollout
    int tileWidth = 640;
    std::filesystem::path file;
};

/// The drawing jobs. Every file is written atomically; bad options throw base::InputError.
class Drawing {
  public:
    virtual ~Drawing() = default;
    /// Throws InputError when a video of that file's extension, size and frame rate cannot be written.
    virtual void checkVideo(const std::filesystem::path& file, int width, int height, double fps) const = 0;
    virtual MovieWritten writeMovie(const MovieJob& job) const = 0;
    virtual void writeContactSheet(const SheetJob& job) const = 0;
    /// The plan's front vertices, random-weight and given-weight policies as a scatter-plot matrix over the
    /// non-constant objectives, the first --weights policy highlighted.
    virtual void writeFrontPlot(const std::filesystem::path& file, const planner::Plan& plan,
                                const std::string& title) const = 0;
    /// Per class the predicted probability with its acceptance band at `level` and the empirical frequency with
    /// its confidence interval, as a bar chart.
    virtual void writeValidationChart(const std::filesystem::path& file, const eval::PolicyValidation& validation,
                                      double level, const std::string& scenario) const = 0;
};

/// The module's factory, `extern "C"` so that dlsym finds it by this name.
using DrawingFactory = Drawing* (*)();
inline constexpr const char* kDrawingFactory = "poplarCreateDrawing";

/// The drawing module cannot be loaded (missing or broken installation): exit code 3, naming its path and
/// dlerror()'s reason.
class DrawingUnavailable : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

/// The drawing module, loaded on the first get(): the file named POPLAR_DRAWING_MODULE in the folder of the
/// running executable (/proc/self/exe). A command holds one and calls get() only when it draws.
class DrawingModule {
  public:
    /// Loads the module when not loaded yet; throws DrawingUnavailable when that fails.
    const Drawing& get();

  private:
    std::unique_ptr<Drawing> drawing_;
};

}  // namespace poplar::cli
