// The drawing module: the CLI's drawing jobs (tools/poplar/drawing.h) on poplar::render and poplar::plot. A
// shared library that poplar loads with dlopen on first use, so that only the commands that draw load OpenCV.

#include <algorithm>
#include <cstdio>
#include <memory>
#include <optional>
#include <vector>

#include "drawing.h"
#include "poplar/draw/image.h"
#include "poplar/plot/bar_chart.h"
#include "poplar/plot/front_plot.h"
#include "poplar/render/contact_sheet.h"
#include "poplar/render/frame_renderer.h"
#include "poplar/render/rollout_movie.h"
#include "poplar/render/video_writer.h"
#include "poplar/stats/acceptance_band.h"

namespace poplar::cli {

namespace {

render::FrameRenderer rendererOf(const FrameSetup& frame, const std::string& subtitle) {
    render::RenderOptions o;
    o.width = frame.width;
    o.height = frame.height;
    o.classNames = frame.classNames;
    o.title = frame.title;
    o.subtitle = subtitle;
    return render::FrameRenderer(*frame.scenario, o);
}

/// Sends every frame to several sinks (a video and a PNG folder).
class FanOut final : public render::FrameSink {
  public:
    void add(render::FrameSink& sink) { sinks_.push_back(&sink); }
    void write(const draw::Image& frame) override {
        for (render::FrameSink* s : sinks_) s->write(frame);
        ++frames_;
    }
    std::size_t frames() const override { return frames_; }

  private:
    std::vector<render::FrameSink*> sinks_;
    std::size_t frames_ = 0;
};

/// Per class: the predicted probability with the acceptance band of the empirical frequency under the prediction
/// (at the interval's level), and the empirical frequency with its confidence interval.
plot::BarChart chartOf(const eval::PolicyValidation& v, double level, const std::string& scenario) {
    plot::BarChart chart;
    char title[160];
    std::snprintf(title, sizeof title, "%s, %s: %s (p = %.3g)", scenario.c_str(), v.prediction.name.c_str(),
                  eval::toString(v.verdict), v.gof.pValue);
    chart.title = title;
    chart.yLabel = "probability of the class";
    const double n = static_cast<double>(std::max<std::uint64_t>(v.completed, 1));
    for (const eval::ProportionCheck& c : v.classes) {
        const eval::CountBand band =
            eval::binomialAcceptanceBand(v.completed, std::clamp(c.predicted, 0.0, 1.0), level);
        chart.groups.push_back({c.name, c.predicted, c.empirical,
                                plot::Interval{static_cast<double>(band.lo) / n, static_cast<double>(band.hi) / n},
                                plot::Interval{c.interval.lower, c.interval.upper}});
    }
    char legend[64];
    std::snprintf(legend, sizeof legend, "empirical (%g %% interval)", 100 * level);
    chart.empiricalLabel = legend;
    std::snprintf(legend, sizeof legend, "predicted (%g %% band)", 100 * level);
    chart.predictedLabel = legend;
    return chart;
}

class ModuleDrawing final : public Drawing {
  public:
    void checkVideo(const std::filesystem::path& file, int width, int height, double fps) const override {
        render::VideoWriter::check(file, width, height, render::VideoOptions{fps, ""});
    }

    MovieWritten writeMovie(const MovieJob& job) const override {
        const render::FrameRenderer renderer = rendererOf(job.frame, job.rollout.subtitle);
        const render::OutcomeCard card{job.className, job.predicted, job.steps, job.details};
        FanOut sinks;
        std::optional<render::PngFolderWriter> folder;
        if (!job.frames.empty()) sinks.add(folder.emplace(job.frames));
        std::unique_ptr<render::VideoWriter> video;
        if (!job.video.empty()) {
            video = std::make_unique<render::VideoWriter>(job.video, job.frame.width, job.frame.height,
                                                          render::VideoOptions{job.videoFps, ""});
            if (!video->warning().empty() && job.warn) job.warn(video->warning());
            sinks.add(*video);
        }
        MovieWritten written;
        written.frames = render::writeRolloutMovie(renderer, job.rollout.poses, &card,
                                                   render::MovieOptions{job.fps, job.holdSeconds, job.videoFps}, sinks);
        if (video) {
            video->close();
            written.video = video->path();
            written.codec = video->codec();
        }
        return written;
    }

    void writeContactSheet(const SheetJob& job) const override {
        std::vector<draw::Image> finals;
        for (const RolloutPoses& r : job.rollouts) finals.push_back(rendererOf(job.frame, r.subtitle).draw(r.poses));
        render::ContactSheetOptions sheet;
        sheet.tileWidth = job.tileWidth;
        draw::writePng(job.file, render::contactSheet(finals, job.captions, sheet));
    }

    void writeFrontPlot(const std::filesystem::path& file, const planner::Plan& plan,
                        const std::string& title) const override {
        plot::FrontPlotInput input{
            &plan.objectives, plan.front ? &*plan.front : nullptr, &plan.weighted, &plan.random, std::nullopt, title};
        if (!plan.weighted.empty()) input.highlightWeighted = 0;
        draw::writePng(file, plot::drawScatterMatrix(plot::frontScatterMatrix(input)));
    }

    void writeValidationChart(const std::filesystem::path& file, const eval::PolicyValidation& validation, double level,
                              const std::string& scenario) const override {
        draw::writePng(file, plot::drawBarChart(chartOf(validation, level, scenario)));
    }
};

}  // namespace

}  // namespace poplar::cli

/// The factory that poplar finds with dlsym (kDrawingFactory); the only symbol the module exports.
extern "C" __attribute__((visibility("default"))) poplar::cli::Drawing* poplarCreateDrawing() {
    return new poplar::cli::ModuleDrawing();
}
