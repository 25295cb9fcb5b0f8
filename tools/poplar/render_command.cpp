// poplar render: replays rollouts of one planned policy in the Box2D garden and draws them off-screen: rollout I
// of seed S as a video (.mp4, .avi, .webm) and/or a folder of PNG frames, or the final frames of K rollouts as a
// contact sheet. Rollout I is exactly rollout I of `poplar simulate` with the same seed (docs/rendering.md).

#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "command.h"
#include "drawing.h"
#include "model_source.h"
#include "output_dir.h"
#include "policy_selection.h"
#include "poplar/base/errors.h"
#include "poplar/base/format.h"
#include "poplar/garden/garden_trace.h"
#include "poplar/garden/physics_executor.h"
#include "progress_bar.h"

namespace poplar::cli {

namespace {

struct RenderCommandOptions {
    ModelOptions model;
    PolicySelectionOptions selection;
    std::optional<std::uint64_t> rolloutSeed;
    std::uint64_t rollout = 0;
    std::string out;
    std::string frames;
    double fps = 0;  // 0: one frame per physics step
    std::string size = "1280x720";
    int grid = 0;
    double hold = 2.0;
};

/// "WxH" as two positive integers.
std::pair<int, int> parseSize(const std::string& text) {
    int width = 0, height = 0;
    char x = 0, extra = 0;
    if (std::sscanf(text.c_str(), "%d%c%d%c", &width, &x, &height, &extra) != 3 || (x != 'x' && x != 'X') ||
        width <= 0 || height <= 0 || width > 7680 || height > 4320)
        throw base::InputError(base::SourceLocation{"", 0, "--size"},
                               "expected WIDTHxHEIGHT, e.g. 1280x720, not '" + text + "'");
    return {width, height};
}

/// Everything a rendering needs besides the rollout index.
struct Scene {
    const LoadedModel& model;
    const SelectedPolicy& selected;
    const sim::PhysicsExecutor& executor;
    std::uint64_t seed;
    int width, height;

    FrameSetup frame() const { return {&*model.scenario, model.pdfa->classNames(), model.name(), width, height}; }

    /// "weights 1 [0.25, 0.25, 0.25, 0.25], seed 1, rollout 3"
    std::string subtitle(std::uint64_t index) const {
        return policyName() + ", seed " + std::to_string(seed) + ", rollout " + std::to_string(index);
    }

    sim::ReplayedRollout replay(std::uint64_t index) const {
        sim::ReplayedRollout r = executor.replay(seed, index, true);
        const sim::GardenTrace* trace = sim::gardenTrace(r.trajectory);
        POPLAR_ASSERT(trace && !trace->poses.empty(), "a replay with poses has at least the start snapshot");
        return r;
    }

    /// "weights 1 [0.25, 0.25, 0.25, 0.25]", "mixture", ...
    std::string policyName() const {
        return selected.weights.empty() ? selected.name : selected.name + " " + base::formatVector(selected.weights, 2);
    }

    const std::string& className(const sim::RolloutRecord& r) const { return model.pdfa->classNames()[r.finalClass]; }

    /// "rollout 3 (seed 1): p2 after 9 steps; predicted P(p2) = 0.4200"
    void report(const sim::RolloutRecord& r) const {
        std::printf("rollout %llu (seed %llu): %s after %u steps; predicted P(%s) = %.4f%s\n",
                    static_cast<unsigned long long>(r.index), static_cast<unsigned long long>(seed),
                    className(r).c_str(), r.steps, className(r).c_str(), selected.outcomes[r.finalClass],
                    r.offModel ? " (left the model: class of the last automaton state)" : "");
    }
};

/// Where a rendering goes: the video or contact sheet file (empty for PNG frames only). Checked before any work.
struct Target {
    std::filesystem::path file;
    bool defaultFolder = false;  // file is in out/<model name>, which follows the folder rules of output_dir.h

    /// Creates the file's folder (the default one with its marker).
    void prepare() const {
        if (defaultFolder)
            prepareOutputDir(file.parent_path());
        else if (file.has_parent_path())
            std::filesystem::create_directories(file.parent_path());
    }
};

/// The frame rate of the video: --fps, or one frame per physics step (real time).
double videoFps(const RenderCommandOptions& o, const sim::Scenario& scenario) {
    return o.fps > 0 ? o.fps : static_cast<double>(scenario.sim.physicsHz);
}

/// --out, or the default file in out/<model name>; refuses a bad extension, size or folder (also --frames')
/// without side effects.
Target targetOf(const RenderCommandOptions& o, const LoadedModel& model, std::uint64_t seed, int width, int height,
                const Drawing& drawing) {
    if (!o.frames.empty() && o.grid == 0) probeWritableFolder(o.frames);
    if (o.grid == 0 && o.out.empty() && !o.frames.empty()) return {};  // PNG frames only
    Target t;
    const std::string range = std::to_string(seed) + "-" + std::to_string(o.rollout);
    if (o.out.empty()) {
        const std::filesystem::path dir = defaultOutputDir(model.name());
        checkOutputDir(dir);
        t.file = dir / (o.grid > 0 ? "sheet-" + range + "-" + std::to_string(o.rollout + o.grid - 1) + ".png"
                                   : "rollout-" + range + ".mp4");
        t.defaultFolder = true;
    } else {
        t.file = o.out;
        probeWritableFolder(t.file.parent_path());
    }
    if (o.grid > 0 && t.file.extension() != ".png")
        throw base::InputError(base::SourceLocation{t.file.string(), 0, "--out"},
                               "a contact sheet (--grid) is written as .png");
    if (o.grid == 0) drawing.checkVideo(t.file, width, height, videoFps(o, *model.scenario));
    return t;
}

void renderSheet(const Scene& scene, const RenderCommandOptions& o, const Target& target, const Drawing& drawing) {
    std::vector<sim::ReplayedRollout> replays;
    SheetJob sheet{scene.frame(), {}, {}, std::min(640, scene.width), target.file};
    for (std::uint64_t i = o.rollout; i < o.rollout + static_cast<std::uint64_t>(o.grid); ++i) {
        replays.push_back(scene.replay(i));
        scene.report(replays.back().record);
        sheet.captions.push_back("rollout " + std::to_string(i) + ": " + scene.className(replays.back().record));
    }
    for (std::size_t k = 0; k < replays.size(); ++k)
        sheet.rollouts.push_back({sim::gardenTrace(replays[k].trajectory)->poses, scene.subtitle(o.rollout + k)});
    target.prepare();
    drawing.writeContactSheet(sheet);
    std::printf("wrote %s (%d rollouts)\n", target.file.string().c_str(), o.grid);
}

void renderMovie(const Scene& scene, const RenderCommandOptions& o, const Target& target, const Drawing& drawing) {
    const sim::ReplayedRollout r = scene.replay(o.rollout);
    scene.report(r.record);
    const std::span<const sim::Snapshot> poses = sim::gardenTrace(r.trajectory)->poses;
    MovieJob job;
    job.frame = scene.frame();
    job.rollout = {poses, scene.subtitle(o.rollout)};
    job.className = scene.className(r.record);
    job.predicted = scene.selected.outcomes[r.record.finalClass];
    job.steps = static_cast<int>(r.record.steps);
    job.details = {job.rollout.subtitle};
    if (poses.back().failed) job.details.push_back("the last step failed (bee.failure): the run ended there");
    job.fps = o.fps;
    job.holdSeconds = o.hold;
    // Snapshots come one per physics step: physics_hz per simulated second plays in real time.
    job.videoFps = videoFps(o, *scene.model.scenario);
    job.video = target.file;
    job.frames = o.frames;
    job.warn = [](const std::string& warning) { std::fprintf(stderr, "poplar: warning: %s\n", warning.c_str()); };
    if (!target.file.empty()) target.prepare();
    const MovieWritten written = drawing.writeMovie(job);
    if (!written.video.empty())
        std::printf("wrote %s (%zu frames at %g fps, %s)\n", written.video.string().c_str(), written.frames,
                    job.videoFps, written.codec.c_str());
    if (!o.frames.empty()) std::printf("wrote %zu frames to %s\n", written.frames, o.frames.c_str());
}

void run(const RenderCommandOptions& o, const GlobalOptions& global) {
    const auto [width, height] = parseSize(o.size);
    const std::uint64_t seed = o.rolloutSeed.value_or(o.selection.plan.seed);
    Target target;
    DrawingModule drawing;  // loaded while the options are checked: without it, render fails before the work
    const LoadedModel model = loadModel(o.model, [&](const LoadedModel& m) {  // bad options fail before the work
        if (!m.scenario) throw base::InputError("render needs a garden scenario (PRISM models have no garden to draw)");
        checkSelection(o.selection, m, true);
        target = targetOf(o, m, seed, width, height, drawing.get());
    });
    std::optional<SelectedPolicy> selected;
    {
        ProgressBar bar("plan", global.quiet);
        selected.emplace(selectPolicy(model, o.selection, bar.callback()));
    }
    const sim::RolloutPolicy policy = selected->rolloutPolicy();
    const sim::PhysicsExecutor executor(*model.scenario, *model.garden, selected->plan.product, *model.pdfa, policy,
                                        sim::ExecutorOptions{.slots = 1, .flight = {}});
    std::printf("policy: %s\n", selected->name.c_str());
    const Scene scene{model, *selected, executor, seed, width, height};
    if (o.grid > 0)
        renderSheet(scene, o, target, drawing.get());
    else
        renderMovie(scene, o, target, drawing.get());
}

}  // namespace

void registerRender(CLI::App& app, const GlobalOptions& global) {
    auto options = std::make_shared<RenderCommandOptions>();
    CLI::App* cmd =
        app.add_subcommand("render", "Draw rollouts of one planned policy: video, PNG frames, contact sheet");
    addModelOptions(*cmd, options->model);
    addPolicySelectionOptions(*cmd, options->selection);
    cmd->add_option("--rollout-seed", options->rolloutSeed, "Seed of the rollouts (default: --seed), as for simulate");
    cmd->add_option("--rollout", options->rollout, "Index I of the rollout to replay (with --grid: the first)");
    cmd->add_option("--out", options->out,
                    "Video file: .mp4 (H.264, default), .avi (Motion JPEG) or .webm (VP9); with --grid a .png "
                    "(default out/<scenario name>/rollout-S-I.mp4 or sheet-S-I-J.png)");
    cmd->add_option("--frames", options->frames,
                    "Also (without --out: only) write every frame as DIR/frame_NNNNNN.png");
    cmd->add_option("--fps", options->fps, "Frames per second (default: one per physics step, in real time)")
        ->check(CLI::Range(0.0, 240.0));
    cmd->add_option("--size", options->size, "Frame size WIDTHxHEIGHT (even numbers for video)");
    cmd->add_option("--grid", options->grid, "Contact sheet of the final frames of rollouts I .. I+K-1")
        ->check(CLI::Range(0, 400));
    cmd->add_option("--hold", options->hold, "Seconds the summary card stays at the end of the video")
        ->check(CLI::Range(0.0, 60.0));
    cmd->callback([options, &global] { run(*options, global); });
}

}  // namespace poplar::cli
