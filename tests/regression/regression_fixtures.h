#pragma once
// What the regression tests share: repository paths, the garden's world format, and scratch folders for perturbed
// copies of the shipped scenarios.

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "poplar/garden/garden.h"

namespace poplar::test {

/// A path of the repository, e.g. "scenarios/garden.yaml".
inline std::string repositoryPath(const std::string& relative) {
    return std::string(POPLAR_SOURCE_DIR) + "/" + relative;
}

/// The shipped scenarios are gardens.
inline const sim::WorldFormat kGardenFormat = sim::gardenFormat();

inline std::string readFile(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

/// `text` with its only occurrence of `from` replaced by `to`.
inline std::string replacedOnce(const std::string& text, const std::string& from, const std::string& to) {
    const std::size_t at = text.find(from);
    REQUIRE(at != std::string::npos);
    REQUIRE(text.find(from, at + 1) == std::string::npos);
    return text.substr(0, at) + to + text.substr(at + from.size());
}

/// A fresh folder holding a copy of the garden PDFA, for perturbed scenario copies; removed at the end.
class ScratchFolder {
  public:
    ScratchFolder() {
        std::string pattern = (std::filesystem::temp_directory_path() / "poplar-regress-XXXXXX").string();
        REQUIRE(::mkdtemp(pattern.data()) != nullptr);
        dir_ = pattern;
        std::filesystem::copy_file(repositoryPath("scenarios/garden.pdfa.yaml"), dir_ / "garden.pdfa.yaml");
    }
    ~ScratchFolder() { std::filesystem::remove_all(dir_); }
    ScratchFolder(const ScratchFolder&) = delete;
    ScratchFolder& operator=(const ScratchFolder&) = delete;

    std::string write(const std::string& name, const std::string& text) const {
        std::ofstream(dir_ / name, std::ios::binary) << text;
        return (dir_ / name).string();
    }
    const std::filesystem::path& dir() const { return dir_; }

  private:
    std::filesystem::path dir_;
};

}  // namespace poplar::test
