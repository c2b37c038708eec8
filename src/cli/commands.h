// The subcommands of the phonglab program, each declared on a CLI11 app and run afterwards.
#pragma once

#include <functional>

#include <CLI/CLI.hpp>

#include "render/render_path.h"

namespace phonglab {

// Adds a subcommand to app; the returned function runs it (after parsing) and gives the exit code.
using CommandRunner = std::function<int()>;
CommandRunner addRenderCommand(CLI::App& app);
CommandRunner addBenchCommand(CLI::App& app);
CommandRunner addCompareCommand(CLI::App& app);
CommandRunner addExplainCommand(CLI::App& app);
CommandRunner addTessellationCommand(CLI::App& app);
CommandRunner addSweepCommand(CLI::App& app);
CommandRunner addAnimateCommand(CLI::App& app);
CommandRunner addShadersCommand(CLI::App& app);
CommandRunner addCheckCommand(CLI::App& app);
CommandRunner addExerciseCommand(CLI::App& app);
// The lab is also what main runs when no subcommand is given.
CommandRunner addLabCommand(CLI::App& app);

// A whole-number option in [lo, hi] stored into target; anything else is a UsageError naming it.
void addWholeNumberOption(CLI::App& cmd, const std::string& name, int& target, int lo, int hi,
                          const std::string& help);
// A finite number in [lo, hi] (no NaN, no hexadecimal: parseFinite) stored into target; anything
// else is a UsageError naming it and the range.
void addNumberOption(CLI::App& cmd, const std::string& name, double& target, double lo, double hi,
                     const std::string& typeName, const std::string& help);
// --render-path instanced|naive (render, bench, lab).
void addRenderPathOption(CLI::App& cmd, RenderPath& target);

}  // namespace phonglab
