#include "poplar/io/preferences.h"

#include "poplar/base/errors.h"
#include "poplar/base/text_file.h"
#include "poplar/io/pdfa_yaml.h"
#include "poplar/io/prefltlf_format.h"
#include "poplar/io/prefs_spec_yaml.h"
#include "poplar/prefs/prefs_compiler.h"

namespace poplar::planner {

namespace {

bool endsWith(const std::string& s, const std::string& tail) {
    return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

}  // namespace

bool isPrefSpecPath(const std::string& path) {
    return endsWith(path, ".prefs.yaml") || endsWith(path, ".prefs.yml") || endsWith(path, ".prefltlf");
}

PrefSpec loadPrefSpec(const std::string& path, const PrefOptions& options) {
    const std::string text = base::readTextFile(path, "preference specification");
    PrefSpec spec = endsWith(path, ".prefltlf") ? parsePrefltlf(text, path) : parsePrefSpecYaml(text, path);
    applyOptions(spec, options);
    return spec;
}

Pdfa loadPreferences(const std::string& path, const PrefOptions& options) {
    if (isPrefSpecPath(path)) return std::move(compilePrefs(loadPrefSpec(path, options)).pdfa);
    if (options.semantics || options.complete || options.alphabet)
        throw base::InputError(base::SourceLocation{path, 0, ""},
                               "--semantics, --complete and --alphabet apply to preference specifications "
                               "(.prefs.yaml, .prefltlf), not to a PDFA file");
    return loadPdfa(path);
}

}  // namespace poplar::planner
