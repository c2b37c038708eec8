// The flag reference, from the parser's own options and the scene's schema.
#include "cli/flag_reference.h"

#include <algorithm>
#include <iostream>
#include <set>
#include <sstream>
#include <vector>

#include "scene/scene_flags.h"

namespace phonglab {

namespace {

// A table cell: one line, its pipes escaped.
std::string cell(const std::string& text) {
    std::string out;
    for (const char c : text) {
        if (c == '\n') {
            out += ' ';
        } else if (c == '|') {
            out += "\\|";
        } else {
            out += c;
        }
    }
    return out;
}

std::string code(const std::string& text) {
    return text.empty() ? std::string() : "`" + cell(text) + "`";
}

// "#phonglab-render": GitHub's anchor of a "## phonglab render" heading.
std::string anchor(const std::string& heading) {
    std::string out = "#";
    for (const char c : heading) {
        if (std::isalnum(static_cast<unsigned char>(c)) != 0) {
            out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        } else if (c == ' ' || c == '-') {
            out += '-';
        }
    }
    return out;
}

std::set<std::string> sceneFlagNames() {
    std::set<std::string> out;
    for (const SceneFlagInfo& f : sceneFlags()) out.insert(f.flag);
    return out;
}

// The option's names as they are typed: "-o, --output".
std::string optionNames(const CLI::Option& o) {
    std::string out;
    for (const std::string& s : o.get_snames()) out += (out.empty() ? "-" : ", -") + s;
    for (const std::string& l : o.get_lnames()) out += (out.empty() ? "--" : ", --") + l;
    return out;
}

bool isHelp(const CLI::Option& o) {
    const auto& l = o.get_lnames();
    return std::find(l.begin(), l.end(), "help") != l.end();
}

void commandSection(std::ostringstream& out, CLI::App& cmd, const std::string& path,
                    const std::set<std::string>& scene) {
    const std::string heading = path;
    out << "## " << heading << "\n\n" << cmd.get_description() << ".\n\n";
    std::vector<const CLI::Option*> positional, own;
    bool takesScene = false;
    for (const CLI::Option* o : cmd.get_options()) {
        if (isHelp(*o)) continue;
        if (o->get_positional()) {
            positional.push_back(o);
        } else if (scene.contains("--" + (o->get_lnames().empty() ? std::string()
                                                                  : o->get_lnames().front()))) {
            takesScene = true;
        } else {
            own.push_back(o);
        }
    }
    std::string usage = path;
    for (const CLI::Option* p : positional) {
        usage += p->get_required() ? " " + p->get_name() : " [" + p->get_name() + "]";
    }
    usage += own.empty() && !takesScene ? "" : " [OPTIONS]";
    out << "`" << usage << "`\n\n";
    if (!positional.empty() || !own.empty()) {
        out << "| argument | value | what it does |\n|---|---|---|\n";
        for (const CLI::Option* p : positional) {
            out << "| " << code(p->get_name()) << " | " << code(p->get_type_name()) << " | "
                << cell(p->get_description()) << " |\n";
        }
        for (const CLI::Option* o : own) {
            out << "| " << code(optionNames(*o)) << " | " << code(o->get_type_name()) << " | "
                << cell(o->get_description()) << " |\n";
        }
        out << "\n";
    }
    if (takesScene) out << "And every [scene flag](#the-scene-flags).\n\n";
    if (const std::string footer = cmd.get_footer(); !footer.empty()) out << footer << "\n\n";
    for (CLI::App* sub : cmd.get_subcommands([](CLI::App*) { return true; })) {
        commandSection(out, *sub, path + " " + sub->get_name(), scene);
    }
}

}  // namespace

std::string flagReferenceMarkdown(CLI::App& app) {
    const std::set<std::string> scene = sceneFlagNames();
    std::vector<CLI::App*> commands;
    for (CLI::App* sub : app.get_subcommands([](CLI::App* s) { return s->get_name() != "help"; })) {
        commands.push_back(sub);
    }
    std::ostringstream out;
    out << "# Flag reference\n\n"
        << "<!-- Made by `phonglab help --markdown` from the command line's own options and the "
           "scene's schema; never edited by hand (a test fails when this file differs). -->\n\n"
        << "Every command of phonglab and every flag it takes, as `phonglab COMMAND --help` says "
           "them. The scene flags are the same for every command that draws a scene; a scene "
           "file's keys are their names (docs/SCENE_FORMAT.md), and so are the web page's URL "
           "parameters.\n\n"
        << "- [The scene flags](#the-scene-flags)\n";
    for (CLI::App* c : commands) {
        out << "- [phonglab " << c->get_name() << "](" << anchor("phonglab " + c->get_name())
            << ")\n";
    }
    out << "\n## The scene flags\n\n"
        << "What is drawn: taken by every command that draws a scene (those whose section says "
           "so).\n\n"
        << "| flag | value | what it sets |\n|---|---|---|\n";
    for (const SceneFlagInfo& f : sceneFlags()) {
        out << "| " << code(f.flag) << " | " << code(f.shape) << " | "
            << cell(f.help + (f.repeatable ? " (repeatable: every occurrence counts)" : ""))
            << " |\n";
    }
    out << "\n";
    for (CLI::App* c : commands) commandSection(out, *c, "phonglab " + c->get_name(), scene);
    std::string text = out.str();
    while (text.size() > 1 && text.ends_with("\n\n")) text.pop_back();
    return text;
}

CommandRunner addHelpCommand(CLI::App& app) {
    auto markdown = std::make_shared<bool>(false);
    CLI::App* cmd = app.add_subcommand(
        "help", "Say every command; with --markdown, the flag reference (docs/reference/flags.md)");
    cmd->add_flag("--markdown", *markdown,
                  "print the reference of every command and flag in Markdown, as "
                  "docs/reference/flags.md holds it");
    return [&app, markdown] {
        if (*markdown) {
            std::cout << flagReferenceMarkdown(app);
        } else {
            // The top level's own help, not the help command's (the one parsed).
            std::cout << app.get_formatter()->make_help(&app, app.get_name(),
                                                        CLI::AppFormatMode::Normal);
        }
        return 0;
    };
}

}  // namespace phonglab
