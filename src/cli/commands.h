// The subcommands of the phonglab program, each declared on a CLI11 app and run afterwards.
#pragma once

#include <functional>

#include <CLI/CLI.hpp>

namespace phonglab {

// Adds a subcommand to app; the returned function runs it (after parsing) and gives the exit code.
using CommandRunner = std::function<int()>;
CommandRunner addRenderCommand(CLI::App& app);
CommandRunner addBenchCommand(CLI::App& app);
// The lab is the default command: it also runs when no subcommand is given (`is_default`).
CommandRunner addLabCommand(CLI::App& app, CLI::App*& subcommand);

}  // namespace phonglab
