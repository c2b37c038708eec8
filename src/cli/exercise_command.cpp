// `phonglab exercise start EXERCISE FOLDER`: the exercise's starter files (the chapter's
// interface declared, a TODO where the term goes) and a README saying what to write and how to
// check it, into a folder; nothing is overwritten.
#include <filesystem>
#include <iostream>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "exercise/starters.h"
#include "image/atomic_file.h"
#include "scene/usage_error.h"
#include "util/utf8.h"

namespace phonglab {

namespace {

struct ExerciseArgs {
    std::string action;
    std::string exercise;
    std::string folder;
};

int runExerciseStart(const ExerciseArgs& args) {
    if (args.action != "start") {
        throw UsageError("ACTION", args.action, "start (phonglab exercise start EXERCISE FOLDER)");
    }
    const std::optional<Exercise> e = exerciseNamed(args.exercise);
    if (!e) throw UsageError("EXERCISE", args.exercise, exerciseRefusalText(args.exercise));
    const std::filesystem::path folder(args.folder);
    std::error_code ec;
    if (std::filesystem::exists(folder, ec) && !std::filesystem::is_directory(folder, ec)) {
        throw UsageError("FOLDER", args.folder, "a folder (made if missing)");
    }
    const std::string name = e->name();
    const ExerciseStarter s = exerciseStarter(*e);
    const std::string vert = name + ".vert", frag = name + ".frag";
    const std::pair<std::string, std::string> files[] = {
        {vert, std::string(s.vertex)},
        {frag, std::string(s.fragment)},
        {"README.md", starterReadme(*e, vert, frag)}};
    // Nothing is overwritten: a learner's work in the folder stays as it is.
    for (const auto& [file, text] : files) {
        if (std::filesystem::exists(folder / file, ec) ||
            std::filesystem::is_symlink(folder / file, ec)) {
            throw UsageError("FOLDER " + escapeNonUtf8(args.folder) + " already has " + file +
                             "; nothing was written (phonglab never overwrites your files: "
                             "choose another folder, or move it away)");
        }
    }
    const bool made = !std::filesystem::exists(folder, ec);
    std::vector<std::filesystem::path> written;
    try {
        std::filesystem::create_directories(folder);
        for (const auto& [file, text] : files) {
            writeFileAtomically(
                folder / file,
                std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()));
            written.push_back(folder / file);
        }
    } catch (const std::exception& ex) {
        // All or nothing: the files written so far go, and the folder if it was made here.
        for (const auto& p : written) std::filesystem::remove(p, ec);
        if (made) std::filesystem::remove(folder, ec);
        throw UsageError("FOLDER", args.folder,
                         "a folder phonglab can write (" + std::string(ex.what()) + ")");
    }
    std::cout << "phonglab: wrote " << (folder / vert).string() << ", " << (folder / frag).string()
              << " and " << (folder / "README.md").string() << "\n"
              << "next: cd " << args.folder << " && phonglab lab --vertex " << vert
              << " --fragment " << frag << " --exercise " << name << "\n";
    return 0;
}

}  // namespace

CommandRunner addExerciseCommand(CLI::App& app) {
    auto args = std::make_shared<ExerciseArgs>();
    CLI::App* cmd = app.add_subcommand(
        "exercise",
        "Start one of the chapter's exercises: phonglab exercise start EXERCISE FOLDER writes "
        "starter shaders and a README there (never over existing files)");
    cmd->add_option("ACTION", args->action, "start")->required();
    cmd->add_option("EXERCISE", args->exercise, exerciseListText())->required();
    cmd->add_option("FOLDER", args->folder, "the folder for the files (made if missing)")
        ->required();
    cmd->footer("Exit status: 0 written, 2 bad usage (a file already there: nothing written).");
    return [args] { return runExerciseStart(*args); };
}

}  // namespace phonglab
