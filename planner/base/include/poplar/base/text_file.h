#pragma once
/// \file
/// Reading a whole input file, with the errors every file format reports the same way.

#include <filesystem>
#include <string>

namespace poplar::base {

/// The bytes of the file at `path`. Throws InputError naming the path when it is a folder ("is a folder, not a
/// <what>"), cannot be opened ("cannot open the <what>: <reason>") or cannot be read; `what` names the file's kind
/// ("scenario file", "PDFA file", ...).
std::string readTextFile(const std::filesystem::path& path, const std::string& what = "file");

}  // namespace poplar::base
