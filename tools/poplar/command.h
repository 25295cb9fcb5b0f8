#pragma once
// The subcommands of the poplar CLI. Each registers its options and a callback that does the work.

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace poplar::cli {

class Job;

/// Options every subcommand shares.
struct GlobalOptions {
    bool quiet = false;
    bool verbose = false;
    const Job* job = nullptr;  ///< the processes of this run (distributed.h); set by main
};

void registerPlan(CLI::App& app, const GlobalOptions& global);
void registerExport(CLI::App& app, const GlobalOptions& global);
void registerSimulate(CLI::App& app, const GlobalOptions& global);
void registerValidate(CLI::App& app, const GlobalOptions& global);
void registerRender(CLI::App& app, const GlobalOptions& global);
void registerRegress(CLI::App& app, const GlobalOptions& global);
void registerCompare(CLI::App& app, const GlobalOptions& global);
void registerPrefs(CLI::App& app, const GlobalOptions& global);

}  // namespace poplar::cli
