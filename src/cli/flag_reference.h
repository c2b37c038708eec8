// The flag reference in Markdown (docs/reference/flags.md), made from the command line itself:
// every command's options as the parser holds them, the scene flags (the schema's) once. Never
// written by hand: `phonglab help --markdown` prints it, and a test holds the committed file to it.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "cli/commands.h"

namespace phonglab {

// The whole reference for `app`'s commands.
std::string flagReferenceMarkdown(CLI::App& app);

// `phonglab help [--markdown]`: the commands' help, or the reference. Added last, so that it
// sees every other command.
CommandRunner addHelpCommand(CLI::App& app);

}  // namespace phonglab
