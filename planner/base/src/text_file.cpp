#include "poplar/base/text_file.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>

#include "poplar/base/errors.h"

namespace poplar::base {

std::string readTextFile(const std::filesystem::path& path, const std::string& what) {
    const SourceLocation file{path.string(), 0, ""};
    std::error_code ignored;
    if (std::filesystem::is_directory(path, ignored)) throw InputError(file, "is a folder, not a " + what);
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(file, "cannot open the " + what + ": " + std::strerror(errno));
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (in.bad()) throw InputError(file, "cannot read the " + what);
    return text;
}

}  // namespace poplar::base
