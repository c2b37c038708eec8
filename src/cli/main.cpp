// phonglab's entry point: parse the command line, run one subcommand, map failures to exit codes.
#include <malloc.h>

#include <iostream>
#include <regex>
#include <string>
#include <string_view>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/flag_reference.h"
#include "geometry/triangle_soup.h"
#include "gl/shader_program.h"
#include "scene/usage_error.h"
#include "util/regular_file.h"
#include "util/signal_cleanup.h"
#include "util/suggest.h"

#ifndef PHONGLAB_VERSION
#define PHONGLAB_VERSION "unknown"
#endif

namespace {
// CLI11's own wording in phonglab's: "--output: At Most 1 required but received 2" said what
// the parser counted, not what the user did.
std::string parseErrorText(const std::string& what) {
    static const std::regex atMost(R"(^(\S+): At Most 1 required but received (\d+)$)");
    static const std::regex missing(R"(^(\S+): (\d+) required (\S+) missing$)");
    std::smatch m;
    if (std::regex_match(what, m, atMost)) {
        return m[1].str() + " is given " + m[2].str() + " times; it takes one value, given once";
    }
    if (std::regex_match(what, m, missing)) {
        return m[1].str() + " needs its value (" + m[3].str() + ") after it";
    }
    return what;
}
}  // namespace

int main(int argc, char** argv) {
    using namespace phonglab;
    // Ctrl+C during a render leaves no hidden half-file; a crash says what it stopped.
    installSignalCleanup();
    // llvmpipe allocates and frees tens of megabytes of binned triangles every frame. glibc
    // gives the freed top of the heap back to the system (past 128 KiB by default), so every
    // frame faulted the same pages in again: a third of a 10,000-cube frame was the kernel's
    // page faults (perf, docs/PERFORMANCE.md). Keeping up to 1 GiB of freed heap ends that.
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
    CLI::App app{"phonglab: the Phong lighting model, live in a lab or rendered headless to PNG",
                 "phonglab"};
    app.set_version_flag("--version", std::string("phonglab ") + PHONGLAB_VERSION);
    app.require_subcommand(0, 1);
    app.fallthrough(false);

    const CommandRunner render = addRenderCommand(app);
    const CommandRunner bench = addBenchCommand(app);
    const CommandRunner compare = addCompareCommand(app);
    const CommandRunner explain = addExplainCommand(app);
    const CommandRunner check = addCheckCommand(app);
    const CommandRunner exercise = addExerciseCommand(app);
    const CommandRunner tessellation = addTessellationCommand(app);
    const CommandRunner sweep = addSweepCommand(app);
    const CommandRunner animate = addAnimateCommand(app);
    const CommandRunner shaders = addShadersCommand(app);
#ifdef PHONGLAB_HAVE_LAB
    const CommandRunner lab = addLabCommand(app);
#endif
    const CommandRunner help = addHelpCommand(app);  // last: it lists the others

    // Messages start with the command that was given ("phonglab render: ..."); with none given,
    // parse errors are the top level's and everything after parsing is the lab's.
    bool parsed = false;
    auto where = [&] {
        const auto used = app.get_subcommands();
        if (!used.empty()) return "phonglab " + used[0]->get_name();
        return std::string(parsed ? "phonglab lab" : "phonglab");
    };
    // Unknown words are collected, not thrown at once, so the message can list them in the order
    // given and suggest the nearest real flag or command.
    app.allow_extras();
    for (CLI::App* sub : app.get_subcommands({})) sub->allow_extras();
    // check --json and explain --json answer with one JSON object on stdout, errors too
    // ({"error": {"kind", "message", "exit"}}, docs/reference/check.md), so that a script that
    // reads stdout never finds it empty; the message goes to stderr all the same.
    bool json = false;
    for (int i = 1; i < argc; ++i) json = json || std::string_view(argv[i]) == "--json";
    auto fail = [&](const std::string& message, const char* kind, int code) {
        std::cerr << where() << ": " << message << '\n';
        const auto used = app.get_subcommands();
        const bool jsonCommand =
            !used.empty() && (used[0]->get_name() == "check" || used[0]->get_name() == "explain");
        if (json && jsonCommand) {
            std::cout << nlohmann::ordered_json{{"error",
                                                 {{"kind", kind},
                                                  {"message", where() + ": " + message},
                                                  {"exit", code}}}}
                             .dump()
                      << std::endl;
        }
        return code;
    };
    try {
        app.parse(argc, argv);
        for (CLI::App* sub : app.get_subcommands()) {
            if (!sub->remaining().empty()) {
                std::vector<std::string> flags;
                for (const CLI::Option* o : sub->get_options()) {
                    for (const std::string& n : o->get_lnames()) flags.push_back("--" + n);
                }
                throw UsageError(leftoverMessage(sub->remaining(), flags, {}) + " (see " + where() +
                                 " --help)");
            }
        }
        if (!app.remaining().empty()) {
            std::vector<std::string> commands;
            for (const CLI::App* sub : app.get_subcommands({})) commands.push_back(sub->get_name());
            throw UsageError(leftoverMessage(app.remaining(), {"--help", "--version"}, commands) +
                             " (see phonglab --help)");
        }
        parsed = true;
        if (app.got_subcommand("render")) return render();
        if (app.got_subcommand("bench")) return bench();
        if (app.got_subcommand("compare")) return compare();
        if (app.got_subcommand("explain")) return explain();
        if (app.got_subcommand("check")) return check();
        if (app.got_subcommand("exercise")) return exercise();
        if (app.got_subcommand("tessellation")) return tessellation();
        if (app.got_subcommand("sweep")) return sweep();
        if (app.got_subcommand("animate")) return animate();
        if (app.got_subcommand("shaders")) return shaders();
        if (app.got_subcommand("help")) return help();
#ifdef PHONGLAB_HAVE_LAB
        return lab();
#else
        std::cout << app.help();
        return 0;
#endif
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        return fail(parseErrorText(e.what()) + " (see " + where() + " --help)", "usage",
                    kExitUsage);
    } catch (const UsageError& e) {
        return fail(e.what(), "usage", kExitUsage);
    } catch (const MeshError& e) {
        // A mesh file the user gave that cannot be drawn: bad input, like a bad flag.
        return fail(e.what(), "input", kExitUsage);
    } catch (const InputFileError& e) {
        // A file the user gave that cannot be read (a map changed since it was first read).
        return fail(e.what(), "input", kExitUsage);
    } catch (const std::bad_alloc&) {
        return fail("out of memory", "runtime", kExitRuntime);
    } catch (const std::exception& e) {
        return fail(e.what(), "runtime", kExitRuntime);
    }
}
