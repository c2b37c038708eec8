// fork + exec with stdout and stderr sent to temporary files.
#include "support/run_process.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

extern char** environ;

namespace phonglab::test {

namespace {
std::string slurp(const std::string& path) {
    std::ifstream in(path);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

std::string tempPath() {
    std::string t = "/tmp/phonglab-test-XXXXXX";
    const int fd = mkstemp(t.data());
    if (fd < 0) throw std::runtime_error("mkstemp failed");
    close(fd);
    return t;
}
}  // namespace

ProcessResult runProcess(const std::string& program, const std::vector<std::string>& args,
                         const std::vector<std::string>& extraEnv) {
    const std::string outPath = tempPath();
    const std::string errPath = tempPath();
    const pid_t pid = fork();
    if (pid < 0) throw std::runtime_error("fork failed");
    if (pid == 0) {
        if (!freopen(outPath.c_str(), "w", stdout) || !freopen(errPath.c_str(), "w", stderr)) {
            _exit(127);
        }
        for (const std::string& e : extraEnv) putenv(const_cast<char*>(e.c_str()));
        std::vector<char*> argv;
        argv.push_back(const_cast<char*>(program.c_str()));
        for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
        argv.push_back(nullptr);
        execv(program.c_str(), argv.data());
        _exit(127);
    }
    int status = 0;
    waitpid(pid, &status, 0);
    ProcessResult r;
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = slurp(outPath);
    r.err = slurp(errPath);
    std::remove(outPath.c_str());
    std::remove(errPath.c_str());
    return r;
}

ProcessResult runPhonglab(const std::vector<std::string>& args,
                          const std::vector<std::string>& extraEnv) {
    return runProcess(PHONGLAB_BINARY, args, extraEnv);
}

}  // namespace phonglab::test
