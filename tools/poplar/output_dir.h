#pragma once
// Output folders: a command writes only into a folder it created or that already holds poplar's own outputs, so
// that a mistyped --out can never mix results into (or overwrite files of) someone else's folder. Every command
// that writes files uses these (see docs/robustness.md, "Output folders").

#include <filesystem>
#include <string>

namespace poplar::cli {

/// The marker file that makes a folder a poplar output folder.
inline constexpr const char* kOutputMarker = ".poplar-output";

/// The default output folder out/<model name>; throws InputError when the name cannot be a folder name (empty,
/// "." or "..", or containing '/'), asking for --out.
std::filesystem::path defaultOutputDir(const std::string& modelName);

/// `out` when given, else defaultOutputDir(modelName).
std::filesystem::path outputDir(const std::string& out, const std::string& modelName);

/// Throws InputError naming `dir` when files cannot be written into it: creates it (and its missing parents) when
/// absent, creates and removes a probe file in it, then removes the folders it created, so it leaves nothing
/// behind. For outputs outside an output folder (a video, a plot, a JUnit file), pass the file's folder ("" is the
/// working folder).
void probeWritableFolder(const std::filesystem::path& dir);

/// Throws InputError naming `dir` when prepareOutputDir would refuse it (it exists but is not a folder, or it is a
/// non-empty folder without the marker) or when it cannot be created or written (probeWritableFolder). Leaves no
/// trace; every command calls it before its work so that a bad --out fails at once, not after the work.
void checkOutputDir(const std::filesystem::path& dir);

/// Makes `dir` ready for outputs: checkOutputDir, then creates it (and its parents) when missing and writes the
/// marker when absent. Throws InputError naming the folder when it cannot be used or created.
void prepareOutputDir(const std::filesystem::path& dir);

}  // namespace poplar::cli
