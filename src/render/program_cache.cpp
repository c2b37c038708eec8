// The program cache's states and their transitions, in one place for every kind of program.
#include "render/program_cache.h"

#include <algorithm>
#include <stdexcept>

namespace phonglab {

gl::ShaderProgram& ProgramCache::get(const ProgramKey& key) {
    auto it = entries_.find(key);
    if (it != entries_.end()) {
        Entry& e = it->second;
        if (e.state == ProgramState::Built) return e.program;
        if (e.state == ProgramState::Failed) {
            // Tried since the last reload: the last good build, or the error again.
            if (e.program.id() == 0) throw gl::ShaderCompileError(e.error);
            return e.program;
        }
    }
    try {
        Build fresh = build_(key);
        if (it == entries_.end()) {
            it = entries_.emplace(key, Entry{}).first;
        }
        Entry& e = it->second;
        e.program = std::move(fresh.program);  // the old program is deleted here
        e.files = std::move(fresh.files);
        e.error.clear();
        e.state = ProgramState::Built;
        return e.program;
    } catch (const std::runtime_error& err) {
        // At start-up (shaders not live) an error is the caller's to report, and nothing is
        // kept. While shaders are live, an entry keeps its last good build; one never built has
        // none, and its error is thrown (remembered, so that it is not built again every frame).
        if (it == entries_.end() && !live_) throw;
        if (errors_.find(err.what()) == std::string::npos) {
            if (!errors_.empty()) errors_ += "\n";
            errors_ += err.what();
        }
        if (it == entries_.end()) it = entries_.emplace(key, Entry{}).first;
        Entry& e = it->second;
        e.state = ProgramState::Failed;
        e.error = err.what();
        if (e.program.id() == 0) throw gl::ShaderCompileError(err.what());
        return e.program;
    }
}

gl::ShaderProgram& ProgramCache::use(const ProgramKey& key) {
    if (forgetUsed_) {
        used_.clear();  // its storage stays: no allocation in the frames that follow
        forgetUsed_ = false;
    }
    if (std::find(used_.begin(), used_.end(), key) == used_.end()) used_.push_back(key);
    return get(key);
}

bool ProgramCache::uses(const std::string& file) const {
    return std::any_of(entries_.begin(), entries_.end(), [&](const auto& entry) {
        const auto& files = entry.second.files;
        return std::find(files.begin(), files.end(), file) != files.end();
    });
}

std::size_t ProgramCache::reload(const std::vector<std::string>& changedFiles) {
    // While something failed, any change may be the fix (a file a broken build tried to include
    // and did not find is in no entry's list); otherwise a file no program reads (an editor's
    // temporary, a backup) changes nothing, errors included.
    const bool failing = !errors_.empty();
    if (!failing && std::none_of(changedFiles.begin(), changedFiles.end(),
                                 [&](const std::string& f) { return uses(f); })) {
        return 0;
    }
    live_ = true;
    errors_.clear();
    std::size_t touched = 0;
    for (auto& [key, e] : entries_) {
        const bool reads = std::any_of(e.files.begin(), e.files.end(), [&](const std::string& f) {
            return std::find(changedFiles.begin(), changedFiles.end(), f) != changedFiles.end();
        });
        if (reads || (failing && e.state == ProgramState::Failed)) {
            e.state = ProgramState::Stale;
            ++touched;
        }
    }
    // What was drawn since the last reload is built now, so that the next frame shows the edit
    // or keeps the last good image with the error; the many variants not drawn wait until they
    // are (a reload of all sixteen object variants takes longer than a save should, on llvmpipe).
    for (const ProgramKey& k : used_) {
        try {
            (void)get(k);
        } catch (const std::runtime_error&) {
            // Never built and failing: its message is in errors_.
        }
    }
    forgetUsed_ = true;  // until the next draw, a second reload rebuilds the same programs
    return touched;
}

}  // namespace phonglab
