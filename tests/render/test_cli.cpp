// `poplar render` end to end: the rollouts it draws are the rollouts `poplar simulate` reports for the same seed,
// its contact sheet and video have the documented sizes and frame counts.

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <regex>
#include <string>

namespace {

const std::string kPolicy = " --weights 0.25,0.25,0.25,0.25 --seed 3";

std::string scenario() { return std::string(POPLAR_SOURCE_DIR) + "/scenarios/garden-stochastic.yaml"; }

/// Runs the CLI, returns its standard output; the exit code must be 0.
std::string poplar(const std::string& arguments) {
    const std::string command = std::string(POPLAR_CLI) + " -q " + arguments + " 2>/dev/null";
    FILE* pipe = popen(command.c_str(), "r");
    REQUIRE(pipe != nullptr);
    std::string out;
    char buffer[4096];
    while (std::fgets(buffer, sizeof buffer, pipe)) out += buffer;
    const int status = pclose(pipe);
    INFO(command << "\n" << out);
    REQUIRE(status == 0);
    return out;
}

std::filesystem::path scratch(const std::string& name) {
    const auto path = std::filesystem::temp_directory_path() / "poplar-test-render-cli" / name;
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path.parent_path());
    return path;
}

/// Rollout index -> (class, steps) from render's report lines "rollout I (seed S): CLASS after N steps; ...".
std::map<int, std::pair<std::string, int>> renderedRollouts(const std::string& out) {
    std::map<int, std::pair<std::string, int>> rollouts;
    const std::regex line(R"(rollout (\d+) \(seed 3\): (\S+) after (\d+) steps)");
    for (auto it = std::sregex_iterator(out.begin(), out.end(), line); it != std::sregex_iterator(); ++it)
        rollouts[std::stoi((*it)[1])] = {(*it)[2], std::stoi((*it)[3])};
    return rollouts;
}

}  // namespace

TEST_CASE("poplar render draws the rollouts that poplar simulate reports", "[render][cli]") {
    const auto simDir = scratch("simulate");
    poplar("simulate " + scenario() + kPolicy + " --rollouts 6 --per-rollout --out " + simDir.string());
    std::ifstream csv(simDir / "rollouts.csv");
    std::string header, row;
    std::getline(csv, header);
    REQUIRE(header == "index,class,steps,off_model");
    std::map<int, std::pair<std::string, int>> simulated;
    while (std::getline(csv, row)) {
        std::smatch m;
        REQUIRE(std::regex_match(row, m, std::regex(R"((\d+),(\w+),(\d+),(\d))")));
        simulated[std::stoi(m[1])] = {m[2], std::stoi(m[3])};
    }
    REQUIRE(simulated.size() == 6);

    // A contact sheet of rollouts 0..5: the same classes and step counts, 3 x 2 tiles of 640 x 360.
    const auto sheet = scratch("sheet.png");
    const std::string out =
        poplar("render " + scenario() + kPolicy + " --grid 6 --size 640x360 --out " + sheet.string());
    CHECK(renderedRollouts(out) == simulated);
    const cv::Mat image = cv::imread(sheet.string());
    CHECK(image.cols == 3 * 640 + 4 * 16);
    CHECK(image.rows == 2 * 360 + 3 * 16);

    // Rollout 4 alone as a video at 5 fps with a 1 s summary card: frames at t = 0, 0.2, ... up to the landing
    // (steps - 1 flights of one second, the final stop takes no time), then 5 card frames.
    const auto video = scratch("rollout.avi");
    const std::string movie = poplar("render " + scenario() + kPolicy + " --rollout 4 --fps 5 --hold 1 --size " +
                                     "640x360 --out " + video.string());
    const auto one = renderedRollouts(movie);
    REQUIRE(one.size() == 1);
    CHECK(one.at(4) == simulated.at(4));
    cv::VideoCapture capture(video.string(), cv::CAP_FFMPEG);
    REQUIRE(capture.isOpened());
    int frames = 0;
    cv::Mat frame;
    while (capture.read(frame)) {
        ++frames;
        CHECK(frame.cols == 640);
        CHECK(frame.rows == 360);
    }
    const int flights = simulated.at(4).second - 1;
    CHECK(frames == flights * 5 + 1 + 5);
}
