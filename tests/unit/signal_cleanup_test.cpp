// The signal handlers, in a forked child each: what they remove, how the process ends, and the
// crash line naming what was running.
#include "util/signal_cleanup.h"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "image/file_series.h"
#include "support/test_folder.h"
#include "util/sanitizers.h"

namespace phonglab {
namespace {

namespace fs = std::filesystem;

struct ChildEnd {
    int status = 0;
    std::string err;
};

// Runs `body` in a child with the handlers installed and its stderr captured.
template <typename Body>
ChildEnd inChild(Body body) {
    int pipeFds[2];
    EXPECT_EQ(pipe(pipeFds), 0);
    const pid_t pid = fork();
    if (pid == 0) {
        dup2(pipeFds[1], STDERR_FILENO);
        close(pipeFds[0]);
        installSignalCleanup();
        body();
        _exit(0);
    }
    close(pipeFds[1]);
    ChildEnd end;
    char buffer[512];
    for (ssize_t n; (n = read(pipeFds[0], buffer, sizeof buffer)) > 0;)
        end.err.append(buffer, static_cast<std::size_t>(n));
    close(pipeFds[0]);
    waitpid(pid, &end.status, 0);
    return end;
}

// SIGTERM in the middle of a staged set in folders made for it: the staged files, the staging
// folder and every made folder go; the process ends by SIGTERM.
TEST(SignalCleanup, ASignalRemovesAStagedSetAndTheFoldersMadeForIt) {
    const fs::path dir = test::freshTestFolder("signal-series");
    const ChildEnd end = inChild([&] {
        MadeFolders made(dir / "a" / "b");
        FileSeries series(dir / "a" / "b");
        const std::uint8_t bytes[] = {1, 2, 3};
        for (int i = 0; i < 3; ++i) series.write("frame", bytes);
        raise(SIGTERM);
    });
    EXPECT_TRUE(WIFSIGNALED(end.status) && WTERMSIG(end.status) == SIGTERM) << end.status;
    EXPECT_EQ(test::filesIn(dir), 0u);
}

// A made folder that something else put a file in stays, with the file.
TEST(SignalCleanup, AMadeFolderThatIsNotEmptyStays) {
    const fs::path dir = test::freshTestFolder("signal-made-not-empty");
    const ChildEnd end = inChild([&] {
        MadeFolders made(dir / "a" / "b");
        std::ofstream(dir / "a" / "theirs.txt") << "kept";
        raise(SIGHUP);
    });
    EXPECT_TRUE(WIFSIGNALED(end.status) && WTERMSIG(end.status) == SIGHUP);
    EXPECT_FALSE(fs::exists(dir / "a" / "b"));
    EXPECT_TRUE(fs::exists(dir / "a" / "theirs.txt"));
}

// Committed, the set is in place and the staging folder gone; made folders kept.
TEST(SignalCleanup, ACommittedSetIsInPlaceWithNothingStaged) {
    const fs::path dir = test::freshTestFolder("signal-commit");
    {
        MadeFolders made(dir / "x");
        FileSeries series(dir / "x");
        const std::uint8_t bytes[] = {7};
        series.write("0", bytes);
        series.write("1", bytes);
        series.commit({(dir / "x" / "0").string(), (dir / "x" / "1").string()});
        made.keep();
    }
    EXPECT_EQ(test::filesIn(dir / "x"), 2u);
}

#ifndef PHONGLAB_ASAN  // AddressSanitizer keeps its own crash handler
// A crash inside the driver's work: one line naming it and what was running, the registered
// file removed, exit 1 (not a bare 139).
TEST(SignalCleanup, ACrashSaysWhatWasRunningRemovesTemporariesAndExits1) {
    const fs::path dir = test::freshTestFolder("signal-crash");
    const fs::path temp = dir / ".phonglab-test";
    const ChildEnd end = inChild([&] {
        std::ofstream(temp) << "half";
        signal_cleanup::addFile(temp.string());
        const CrashActivity outer("opening a GL context through EGL", true);
        { const CrashActivity inner("linking the shader program of object.vert", true); }
        raise(SIGSEGV);
    });
    EXPECT_TRUE(WIFEXITED(end.status) && WEXITSTATUS(end.status) == 1) << end.status;
    EXPECT_EQ(end.err,
              "phonglab: the GL driver crashed (segmentation fault) while opening a GL context "
              "through EGL; its unfinished files are removed. A driver crashes like this when "
              "memory runs out (see ulimit -v) or on a bug of its own.\n");
    EXPECT_FALSE(fs::exists(temp));
}

// A crash in phonglab's own code is called a bug, and a stack overflow is reported too (the
// handler runs on its own stack).
TEST(SignalCleanup, AStackOverflowIsReportedAsPhonglabsBug) {
    const ChildEnd end = inChild([] {
        const CrashActivity activity("reading the include chain", false);
        struct Recurse {
            static int deeper(int n) {
                if (n == -1) return 0;  // never: there for the compiler's infinite-recursion check
                volatile char pad[4096];
                pad[0] = static_cast<char>(n);
                return deeper(n + 1) + pad[0];
            }
        };
        (void)Recurse::deeper(0);
    });
    EXPECT_TRUE(WIFEXITED(end.status) && WEXITSTATUS(end.status) == 1) << end.status;
    EXPECT_NE(end.err.find("phonglab: crashed (segmentation fault) while reading the include "
                           "chain"),
              std::string::npos)
        << end.err;
    EXPECT_NE(end.err.find("bug in phonglab"), std::string::npos) << end.err;
}
#endif

}  // namespace
}  // namespace phonglab
