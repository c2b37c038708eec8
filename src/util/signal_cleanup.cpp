// The signal handlers and their registry: only async-signal-safe calls (unlink, rmdir, write,
// _exit) and lock-free atomics once a signal has arrived.
#include "util/signal_cleanup.h"

#include <pthread.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <csignal>
#include <cstring>

#include "util/sanitizers.h"

namespace phonglab {

namespace {
// Handlers get no context, so what they remove is kept here in a form they may use
// (std::string is not safe in a handler). One entry a writer: `render --save-scene` has two
// files at once, a sweep its sheet and its --json, a film its staged frames and its folders.
constexpr int kEntries = 32;
enum class Kind { File, Series, Folders };
// An entry is free (0), being filled (1) or in use (2); two threads never fill one entry.
struct CleanupEntry {
    char path[4096];
    Kind kind;
    std::atomic<int> count{0};  // a series' files, or the levels of folders
    std::atomic<int> state{0};
};
static_assert(std::atomic<int>::is_always_lock_free);
CleanupEntry entries[kEntries];

constexpr int kCleanupSignals[] = {SIGINT, SIGTERM, SIGHUP, SIGQUIT};
constexpr int kCrashSignals[] = {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT};

sigset_t cleanupSignals() {
    sigset_t set;
    sigemptyset(&set);
    for (int sig : kCleanupSignals) sigaddset(&set, sig);
    return set;
}

int add(const std::string& path, Kind kind, int count) {
    if (path.size() + 16 >= sizeof entries[0].path) return -1;  // room for "/<number>"
    signal_cleanup::SignalBlock block;
    for (int i = 0; i < kEntries; ++i) {
        int expected = 0;
        if (!entries[i].state.compare_exchange_strong(expected, 1)) continue;
        std::memcpy(entries[i].path, path.c_str(), path.size() + 1);
        entries[i].kind = kind;
        entries[i].count.store(count);
        entries[i].state.store(2);
        return i;
    }
    return -1;
}

// Appends text to a buffer of `size` bytes (always terminated); the handler's string building.
void append(char* buffer, std::size_t size, const char* text) {
    std::size_t n = std::strlen(buffer);
    while (*text != '\0' && n + 1 < size) buffer[n++] = *text++;
    buffer[n] = '\0';
}

void appendNumber(char* buffer, std::size_t size, int value) {
    char digits[16];
    int n = 0;
    do {
        digits[n++] = static_cast<char>('0' + value % 10);
        value /= 10;
    } while (value > 0 && n < 15);
    char text[16];
    for (int i = 0; i < n; ++i) text[i] = digits[n - 1 - i];
    text[n] = '\0';
    append(buffer, size, text);
}

void removeEverything() {
    char path[4200];
    // Files first, then the series' files and folders, then the folders made for them.
    for (const Kind kind : {Kind::File, Kind::Series, Kind::Folders}) {
        for (CleanupEntry& e : entries) {
            if (e.state.load() != 2 || e.kind != kind) continue;
            if (kind == Kind::File) {
                ::unlink(e.path);
            } else if (kind == Kind::Series) {
                const int count = e.count.load();
                for (int i = 0; i < count; ++i) {
                    path[0] = '\0';
                    append(path, sizeof path, e.path);
                    append(path, sizeof path, "/");
                    appendNumber(path, sizeof path, i);
                    ::unlink(path);
                }
                ::rmdir(e.path);
            } else {
                path[0] = '\0';
                append(path, sizeof path, e.path);
                for (int level = e.count.load(); level > 0; --level) {
                    if (::rmdir(path) != 0) break;  // not empty: it was not only ours
                    char* slash = std::strrchr(path, '/');
                    if (slash == nullptr) break;
                    *slash = '\0';
                }
            }
        }
    }
}

extern "C" void removeAndDie(int sig) {
    removeEverything();
    std::signal(sig, SIG_DFL);
    std::raise(sig);  // delivered when the handler returns: the process ends by this signal
}

// What the crash line names.
char activity[160] = "";
bool activityInDriver = false;

const char* crashName(int sig) {
    switch (sig) {
        case SIGSEGV:
            return "segmentation fault";
        case SIGBUS:
            return "bus error";
        case SIGFPE:
            return "arithmetic exception";
        case SIGILL:
            return "illegal instruction";
        default:
            return "abort";
    }
}

extern "C" void reportCrashAndExit(int sig) {
    removeEverything();
    char line[512] = "";
    append(line, sizeof line,
           activityInDriver ? "phonglab: the GL driver crashed (" : "phonglab: crashed (");
    append(line, sizeof line, crashName(sig));
    append(line, sizeof line, ")");
    if (activity[0] != '\0') {
        append(line, sizeof line, " while ");
        append(line, sizeof line, activity);
    }
    append(line, sizeof line,
           activityInDriver
               ? "; its unfinished files are removed. A driver crashes like this when memory "
                 "runs out (see ulimit -v) or on a bug of its own.\n"
               : "; its unfinished files are removed. This is a bug in phonglab: please report "
                 "it with the command that showed it.\n");
    const ssize_t ignored = ::write(STDERR_FILENO, line, std::strlen(line));
    (void)ignored;
    ::_exit(1);
}

// The crash handler's own stack: a stack overflow leaves none to run it on.
alignas(16) char crashStack[1 << 16];
}  // namespace

void installSignalCleanup() {
    std::signal(SIGXFSZ, SIG_IGN);
    for (int sig : kCleanupSignals) {
        struct sigaction current {};
        if (::sigaction(sig, nullptr, &current) == 0 && current.sa_handler == SIG_IGN) continue;
        std::signal(sig, removeAndDie);
    }
#ifndef PHONGLAB_ASAN  // AddressSanitizer reports crashes itself, with the stack
    stack_t stack{};
    stack.ss_sp = crashStack;
    stack.ss_size = sizeof crashStack;
    ::sigaltstack(&stack, nullptr);
    struct sigaction crash {};
    crash.sa_handler = reportCrashAndExit;
    crash.sa_flags = SA_ONSTACK | SA_RESETHAND;
    sigemptyset(&crash.sa_mask);
    for (int sig : kCleanupSignals) sigaddset(&crash.sa_mask, sig);
    for (int sig : kCrashSignals) ::sigaction(sig, &crash, nullptr);
#endif
}

namespace signal_cleanup {
int addFile(const std::string& path) {
    return add(path, Kind::File, 0);
}
int addSeries(const std::string& folder) {
    return add(folder, Kind::Series, 0);
}
int addFolders(const std::string& path, int levels) {
    return add(path, Kind::Folders, levels);
}

void setCount(int entry, int count) {
    if (entry >= 0 && entry < kEntries) entries[entry].count.store(count);
}

void remove(int entry) {
    if (entry >= 0 && entry < kEntries) entries[entry].state.store(0);
}

SignalBlock::SignalBlock() {
    const sigset_t set = cleanupSignals();
    pthread_sigmask(SIG_BLOCK, &set, &previous_);
}

SignalBlock::~SignalBlock() {
    pthread_sigmask(SIG_SETMASK, &previous_, nullptr);
}
}  // namespace signal_cleanup

namespace {
// Copies text into the activity so that a handler reading it mid-copy sees an empty text, never
// an unterminated one: the first byte is written last.
void setActivity(const char* text, std::size_t n) {
    n = std::min(n, sizeof activity - 1);
    activity[0] = '\0';
    if (n > 1) std::memcpy(activity + 1, text + 1, n - 1);
    activity[n] = '\0';
    if (n > 0) activity[0] = text[0];
}
}  // namespace

CrashActivity::CrashActivity(const std::string& what, bool inDriver)
    : previousInDriver_(activityInDriver) {
    std::memcpy(previous_, activity, sizeof activity);
    setActivity(what.data(), what.size());
    activityInDriver = inDriver;
}

CrashActivity::~CrashActivity() {
    setActivity(previous_, std::strlen(previous_));
    activityInDriver = previousInDriver_;
}

}  // namespace phonglab
