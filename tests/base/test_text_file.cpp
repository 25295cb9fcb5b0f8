// Reading whole input files.

#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <string>

#include "poplar/base/errors.h"
#include "poplar/base/text_file.h"

namespace fs = std::filesystem;
using poplar::base::InputError;
using poplar::base::readTextFile;

TEST_CASE("readTextFile returns the bytes and names the path on failure", "[text-file]") {
    std::string pattern = (fs::temp_directory_path() / "poplar-text-XXXXXX").string();
    REQUIRE(::mkdtemp(pattern.data()) != nullptr);
    const fs::path dir = pattern;
    const fs::path file = dir / "a.txt";
    const std::string bytes = std::string("line 1\r\nline 2\n") + '\0' + "after a zero byte";
    std::ofstream(file, std::ios::binary) << bytes;
    CHECK(readTextFile(file) == bytes);

    const fs::path missing = dir / "missing.yaml";
    CHECK_THROWS_AS(readTextFile(missing, "scenario file"), InputError);
    CHECK_THROWS_WITH(readTextFile(missing, "scenario file"),
                      missing.string() + ": cannot open the scenario file: No such file or directory");
    CHECK_THROWS_WITH(readTextFile(dir, "PDFA file"), dir.string() + ": is a folder, not a PDFA file");
    fs::remove_all(dir);
}
