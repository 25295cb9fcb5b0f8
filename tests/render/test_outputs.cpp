// Videos, PNG folders, frame schedules and contact sheets: the files are read back with OpenCV.

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <string>
#include <vector>

#include "poplar/base/errors.h"
#include "poplar/render/contact_sheet.h"
#include "poplar/render/frame_renderer.h"
#include "poplar/render/rollout_movie.h"
#include "poplar/render/video_writer.h"
#include "render_fixtures.h"

using namespace poplar;
using poplar::draw::Image;
using poplar::draw::Rgb;

namespace {

std::filesystem::path scratch(const std::string& name) {
    const auto dir = std::filesystem::temp_directory_path() / "poplar-test-render";
    std::filesystem::create_directories(dir);
    const auto path = dir / name;
    std::filesystem::remove_all(path);
    return path;
}

struct Decoded {
    int frames = 0;
    int width = 0;
    int height = 0;
};

/// Opens a video with OpenCV and counts the frames it decodes.
Decoded decode(const std::filesystem::path& path) {
    cv::VideoCapture capture(path.string(), cv::CAP_FFMPEG);
    REQUIRE(capture.isOpened());
    Decoded d;
    cv::Mat frame;
    while (capture.read(frame)) {
        ++d.frames;
        d.width = frame.cols;
        d.height = frame.rows;
    }
    return d;
}

/// 2 s of a bee flying east at the physics rate of 30 Hz: 61 snapshots, t = k / 30.
std::vector<sim::Snapshot> flight(const sim::Scenario& scenario) {
    std::vector<sim::Snapshot> out;
    for (int k = 0; k <= 60; ++k) {
        sim::Snapshot s = test::snapshotAt(scenario, scenario.beeStart, scenario.birds[0].start, k / 30);
        s.bee = {0.5 + k / 30.0, 0.5};
        s.beeVelocity = {1.0, 0};
        s.time = k / 30.0;
        out.push_back(s);
    }
    return out;
}

render::RenderOptions smallFrames() {
    render::RenderOptions o;
    o.width = 320;
    o.height = 180;
    o.classNames = {"p1", "p2", "p3", "p4"};
    return o;
}

}  // namespace

TEST_CASE("videos open with OpenCV with the frames and size written", "[render][video]") {
    const sim::Scenario scenario = test::gardenScenario();
    const render::FrameRenderer renderer(scenario, smallFrames());
    const std::vector<sim::Snapshot> snaps = flight(scenario);
    for (const std::string name : {"clip.mp4", "clip.avi", "clip.webm"}) {
        INFO(name);
        const auto path = scratch(name);
        {
            render::VideoWriter video(path, 320, 180, {30, ""});
            CHECK(video.warning().empty());
            CHECK(video.path() == path);
            for (int k = 0; k < 12; ++k) video.write(renderer.draw(std::span(snaps).first(5 * k + 1)));
            CHECK(video.frames() == 12);
            CHECK_FALSE(std::filesystem::exists(path));  // written to a temporary file until closed
            video.close();
        }
        const Decoded d = decode(path);
        CHECK(d.frames == 12);
        CHECK(d.width == 320);
        CHECK(d.height == 180);
    }
}

TEST_CASE("an unavailable codec falls back to Motion JPEG .avi and says so", "[render][video]") {
    const auto path = scratch("fallback.mp4");
    const auto avi = scratch("fallback.avi");
    {
        render::VideoWriter video(path, 320, 180, {25, "ZZZZ"});
        CHECK_FALSE(video.warning().empty());
        CHECK(video.codec() == "MJPG");
        CHECK(video.path() == avi);
        for (int k = 0; k < 7; ++k) video.write(Image(320, 180, {static_cast<std::uint8_t>(30 * k), 90, 160}));
        video.close();
    }
    CHECK_FALSE(std::filesystem::exists(path));
    const Decoded d = decode(avi);
    CHECK(d.frames == 7);
    CHECK(d.width == 320);

    CHECK_THROWS_AS(render::VideoWriter(scratch("bad.gif"), 320, 180), base::InputError);
    CHECK_THROWS_AS(render::VideoWriter(scratch("odd.mp4"), 321, 180), base::InputError);
    {
        render::VideoWriter sized(scratch("sized.avi"), 320, 180);
        CHECK_THROWS_AS(sized.write(Image(322, 180)), base::InputError);
    }
    // Destroyed without close(): no video and no temporary file remain.
    CHECK_FALSE(std::filesystem::exists(scratch("sized.avi")));
    for (const auto& entry : std::filesystem::directory_iterator(scratch("sized.avi").parent_path()))
        CHECK(entry.path().filename().string().rfind(".sized.tmp.", 0) == std::string::npos);
}

TEST_CASE("frame schedules resample physics-rate snapshots", "[render][video]") {
    const sim::Scenario scenario = test::gardenScenario();
    const std::vector<sim::Snapshot> snaps = flight(scenario);  // t = 0, 1/30, ..., 2
    const auto every = render::frameSchedule(snaps, 0);
    REQUIRE(every.size() == 61);
    CHECK(every[17] == 17);
    // 10 fps over 2 s: frames at t = 0, 0.1, ..., 2.0 show snapshots 0, 3, ..., 60.
    const auto ten = render::frameSchedule(snaps, 10);
    REQUIRE(ten.size() == 21);
    for (std::size_t k = 0; k < ten.size(); ++k) CHECK(ten[k] == 3 * k);
    // 60 fps: each snapshot twice (121 frames), the last one last.
    const auto sixty = render::frameSchedule(snaps, 60);
    REQUIRE(sixty.size() == 121);
    CHECK(sixty[1] == 0);
    CHECK(sixty[2] == 1);
    CHECK(sixty.back() == 60);
}

TEST_CASE("a rollout movie writes its frames and the summary card to a PNG folder", "[render][video]") {
    const sim::Scenario scenario = test::gardenScenario();
    const render::FrameRenderer renderer(scenario, smallFrames());
    const std::vector<sim::Snapshot> snaps = flight(scenario);
    const auto dir = scratch("frames");
    render::PngFolderWriter folder(dir);
    const render::OutcomeCard summary{"p4", 0.25, 2, {}};
    const render::MovieOptions options{10, 0.5, 30};  // 21 frames, then 15 copies of the card
    CHECK(render::writeRolloutMovie(renderer, snaps, &summary, options, folder) == 36);
    std::size_t files = 0;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) files += entry.path().extension() == ".png";
    CHECK(files == 36);
    const cv::Mat last = cv::imread(folder.pathOf(35).string());
    CHECK(last.cols == 320);
    CHECK(last.rows == 180);
    // The first frame on disk is frame 0 as drawn (PNG is lossless), read back in RGB order both by OpenCV and
    // by readImage.
    const cv::Mat first = cv::imread(folder.pathOf(0).string());
    const Image drawn = renderer.draw(std::span(snaps).first(1));
    const cv::Vec3b probe = first.at<cv::Vec3b>(90, 100);
    const Rgb expected = drawn.at(100, 90);
    CHECK(probe[2] == expected.r);
    CHECK(probe[1] == expected.g);
    CHECK(probe[0] == expected.b);
    CHECK(draw::readImage(folder.pathOf(0)).pixels == drawn.pixels);
    CHECK_THROWS_AS(draw::readImage(dir / "missing.png"), base::InputError);
}

TEST_CASE("a contact sheet lays K tiles out in a grid", "[render][sheet]") {
    const std::vector<Rgb> colours{{200, 30, 30}, {30, 200, 30}, {30, 30, 200}, {200, 200, 30}, {30, 200, 200}};
    std::vector<Image> images;
    for (const Rgb& c : colours) images.emplace_back(320, 180, c);
    render::ContactSheetOptions options;
    options.tileWidth = 200;
    options.gap = 10;
    const Image sheet = render::contactSheet(images, {"#1", "", "#3"}, options);
    // ceil(sqrt(5)) = 3 columns, 2 rows; tiles 200 x round(200 * 180 / 320) = 200 x 113.
    CHECK(sheet.width == 3 * 200 + 4 * 10);
    CHECK(sheet.height == 2 * 113 + 3 * 10);
    for (int k = 0; k < 5; ++k) {
        const int x = 10 + (k % 3) * 210 + 150, y = 10 + (k / 3) * 123 + 80;  // lower right of each tile
        INFO("tile " << k);
        CHECK(sheet.at(x, y) == colours[k]);
    }
    CHECK(sheet.at(5, 5) == options.background);
    CHECK(sheet.at(sheet.width - 100, sheet.height - 40) == options.background);  // the empty sixth slot
    options.columns = 5;
    const Image row = render::contactSheet(images, {}, options);
    CHECK(row.width == 5 * 200 + 6 * 10);
    CHECK(row.height == 113 + 2 * 10);
    images.emplace_back(100, 100);
    CHECK_THROWS_AS(render::contactSheet(images, {}, options), base::InputError);
    CHECK_THROWS_AS(render::contactSheet({}, {}, options), base::InputError);
}
