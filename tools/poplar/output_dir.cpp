#include "output_dir.h"

#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <system_error>
#include <vector>

#include "poplar/base/atomic_file.h"
#include "poplar/base/errors.h"

namespace poplar::cli {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void refuse(const fs::path& dir, const std::string& problem) {
    throw base::InputError(base::SourceLocation{dir.string(), 0, ""}, "output folder: " + problem);
}

/// Folders created for a probe; the destructor removes them again, deepest first.
class ProbeFolders {
  public:
    ProbeFolders() = default;
    ProbeFolders(const ProbeFolders&) = delete;
    ProbeFolders& operator=(const ProbeFolders&) = delete;
    ~ProbeFolders() {
        std::error_code ignored;
        for (auto it = created_.rbegin(); it != created_.rend(); ++it) fs::remove(*it, ignored);
    }
    void add(const fs::path& dir) { created_.push_back(dir); }

  private:
    std::vector<fs::path> created_;
};

}  // namespace

fs::path defaultOutputDir(const std::string& modelName) {
    if (modelName.empty() || modelName == "." || modelName == ".." || modelName.find('/') != std::string::npos)
        throw base::InputError("the model name '" + modelName + "' cannot name the default output folder out/<name>; " +
                               "give --out");
    return fs::path("out") / modelName;
}

fs::path outputDir(const std::string& out, const std::string& modelName) {
    return out.empty() ? defaultOutputDir(modelName) : fs::path(out);
}

void probeWritableFolder(const fs::path& dir) {
    const fs::path folder = dir.empty() ? fs::path(".") : dir;
    // The folder and its missing ancestors, deepest first, up to the first that exists.
    std::vector<fs::path> missing;
    fs::path existing = folder;
    std::error_code ec;
    fs::file_status status = fs::status(existing, ec);
    while (status.type() == fs::file_type::not_found && existing.parent_path() != existing) {
        missing.push_back(existing);
        existing = existing.has_parent_path() ? existing.parent_path() : fs::path(".");
        status = fs::status(existing, ec);
    }
    if (status.type() == fs::file_type::none)
        refuse(dir, "cannot inspect '" + existing.string() + "': " + ec.message());
    if (!fs::is_directory(status))
        refuse(dir, missing.empty() ? "it is not a folder"
                                    : "cannot create it: '" + existing.string() + "' is not a folder");
    ProbeFolders created;
    for (auto it = missing.rbegin(); it != missing.rend(); ++it) {
        if (fs::create_directory(*it, ec))
            created.add(*it);
        else if (ec)
            refuse(dir, (*it == folder ? std::string("cannot create it: ") : "cannot create '" + it->string() + "': ") +
                            ec.message());
    }
    std::string name = (folder / ".poplar-probe.XXXXXX").string();
    const int fd = ::mkstemp(name.data());
    if (fd < 0) refuse(dir, std::string("cannot write into it: ") + std::strerror(errno));
    ::close(fd);
    fs::remove(name, ec);
}

void checkOutputDir(const fs::path& dir) {
    std::error_code ec;
    const fs::file_status status = fs::status(dir, ec);
    if (status.type() == fs::file_type::not_found) return probeWritableFolder(dir);
    if (ec) refuse(dir, "cannot inspect it: " + ec.message());
    if (!fs::is_directory(status)) refuse(dir, "it exists and is not a folder");
    if (!fs::exists(dir / kOutputMarker, ec)) {
        const fs::directory_iterator first(dir, ec);
        if (ec) refuse(dir, "cannot list it: " + ec.message());
        if (first != fs::directory_iterator())
            refuse(dir, std::string("it is not empty and is not a poplar output folder (it has no ") + kOutputMarker +
                            " file); choose another --out or an empty folder");
    }
    probeWritableFolder(dir);
}

void prepareOutputDir(const fs::path& dir) {
    checkOutputDir(dir);
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) refuse(dir, "cannot create it: " + ec.message());
    if (!fs::exists(dir / kOutputMarker, ec))
        base::writeFileAtomically(dir / kOutputMarker,
                                  "This folder holds outputs of poplar; poplar may overwrite "
                                  "its files.\n");
}

}  // namespace poplar::cli
