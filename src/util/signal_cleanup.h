// What a signal removes before phonglab dies: the temporaries being written, the staged frames of
// a film and the folders made for them; and the one line a crash prints, naming what was running.
#pragma once

#include <signal.h>

#include <string>

namespace phonglab {

// Installs the handlers: SIGINT, SIGTERM, SIGHUP and SIGQUIT remove everything registered and end
// the process by the same signal (a signal its parent ignores, as `nohup` does SIGHUP, stays
// ignored); SIGSEGV, SIGBUS, SIGFPE, SIGILL and SIGABRT remove it too, print one line naming the
// crash and the CrashActivity that was running, and exit 1. SIGXFSZ is ignored, so that a write
// past `ulimit -f` fails (EFBIG) and is reported like a full disk.
void installSignalCleanup();

// The registry, for the writers (image/atomic_file, image/file_series). Every call blocks the
// cleanup signals while it runs, so a handler never sees half an entry. Up to 32 entries at once;
// add* returns -1 when they are taken (nothing is then removed by a signal, as before).
namespace signal_cleanup {
// A file removed by a signal.
int addFile(const std::string& path);
// Files FOLDER/0, FOLDER/1, ... FOLDER/(count-1) and then FOLDER itself (a film's staged frames);
// setCount says how many there are now.
int addSeries(const std::string& folder);
void setCount(int entry, int count);
// The folder PATH and `levels - 1` of its parents above it, removed deepest first if empty (the
// folders a command made for its output).
int addFolders(const std::string& path, int levels);
void remove(int entry);

// Blocks the cleanup signals for its lifetime: a commit that renames many files is not cut in two.
class SignalBlock {
  public:
    SignalBlock();
    ~SignalBlock();
    SignalBlock(const SignalBlock&) = delete;
    SignalBlock& operator=(const SignalBlock&) = delete;

  private:
    sigset_t previous_;
};
}  // namespace signal_cleanup

// What phonglab is doing, for the crash line ("the GL driver crashed while linking the shader
// program object"): set for a scope, the one before it restored after. `inDriver` says the work
// is inside the GL driver, which phonglab cannot stop from crashing but can name.
class CrashActivity {
  public:
    CrashActivity(const std::string& what, bool inDriver);
    ~CrashActivity();
    CrashActivity(const CrashActivity&) = delete;
    CrashActivity& operator=(const CrashActivity&) = delete;

  private:
    char previous_[160];
    bool previousInDriver_;
};

}  // namespace phonglab
