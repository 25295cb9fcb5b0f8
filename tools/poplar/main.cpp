// poplar: probabilistic planning with partially ordered preferences over temporal goals.
// Exit codes: 0 ok, 1 a verdict or regression failed, 2 bad input or usage, 3 internal error.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "command.h"
#include "distributed.h"
#include "exit_codes.h"
#include "poplar/base/errors.h"

namespace {

/// The message for a first argument that names no command (CLI11 itself would only say that one is required), or
/// "" when the parse failed for another reason.
std::string unknownCommand(const CLI::App& app) {
    if (!app.get_subcommands().empty() || app.remaining().empty()) return "";
    std::string commands;
    for (const CLI::App* sub : app.get_subcommands({})) commands += (commands.empty() ? "" : ", ") + sub->get_name();
    return "poplar: error: unknown command '" + app.remaining().front() + "' (the commands are " + commands + ")";
}

/// A CLI11 parse error (unknown flag, missing or bad value) in poplar's error format, with where to find the usage.
std::string usageError(const CLI::App& app, const CLI::ParseError& e) {
    const std::vector<CLI::App*> parsed = app.get_subcommands();
    const std::string help = parsed.empty() ? "poplar --help" : "poplar " + parsed.front()->get_name() + " --help";
    return "poplar: error: " + std::string(e.what()) + " (" + help + " lists the options)";
}

}  // namespace

int main(int argc, char** argv) {
    using namespace poplar;
    const cli::Job job(argc, argv);  // MPI ranks, or this process alone
    CLI::App app{
        "poplar: plans with partially ordered preferences over temporal goals, and checks them in "
        "simulation"};
    app.require_subcommand(1);
    cli::GlobalOptions global;
    global.job = &job;
    global.quiet = !job.isRoot();  // progress bars on rank 0 only
    app.add_flag("-q,--quiet", global.quiet, "No progress bars");
    app.add_flag("-v,--verbose", global.verbose, "More detail (e.g. memory estimates)");
    cli::registerPlan(app, global);
    cli::registerExport(app, global);
    cli::registerSimulate(app, global);
    cli::registerValidate(app, global);
    cli::registerRender(app, global);
    cli::registerRegress(app, global);
    cli::registerCompare(app, global);
    cli::registerPrefs(app, global);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {  // the same on every rank: rank 0 prints it
        if (const std::string unknown = unknownCommand(app); !unknown.empty())
            return job.conclude(cli::kExitBadInput, unknown);
        if (e.get_exit_code() != 0) return job.conclude(cli::kExitBadInput, usageError(app, e));
        if (job.isRoot()) app.exit(e);  // --help
        return job.conclude(cli::kExitOk, "");
    } catch (const cli::JobFailed& e) {  // another rank failed and reported it
        return e.code();
    } catch (const cli::VerdictFailed& e) {
        return job.conclude(cli::kExitFailed, "");
    } catch (const base::InputError& e) {
        return job.conclude(cli::kExitBadInput, std::string("poplar: error: ") + e.what());
    } catch (const std::exception& e) {
        return job.conclude(cli::kExitInternal, std::string("poplar: internal error: ") + e.what());
    }
    return job.conclude(cli::kExitOk, "");
}
