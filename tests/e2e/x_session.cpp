// Xvfb and lab process control for the end-to-end tests.
#include "e2e/x_session.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "image/png_io.h"
#include "support/run_process.h"

namespace phonglab::test {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

namespace {
std::set<fs::path> screenshotsIn(const fs::path& folder) {
    std::set<fs::path> out;
    for (const auto& e : fs::directory_iterator(folder)) {
        const std::string n = e.path().filename().string();
        if (n.rfind("phonglab-", 0) == 0 && e.path().extension() == ".png") out.insert(e.path());
    }
    return out;
}
}  // namespace

XvfbServer::XvfbServer() {
    int fds[2];
    if (pipe(fds) != 0) throw std::runtime_error("pipe failed");
    pid_ = fork();
    if (pid_ == 0) {
        close(fds[0]);
        const std::string fd = std::to_string(fds[1]);
        freopen("/dev/null", "w", stderr);
        execlp("Xvfb", "Xvfb", "-displayfd", fd.c_str(), "-screen", "0", "1280x1024x24",
               "-nolisten", "tcp", "-noreset", static_cast<char*>(nullptr));
        _exit(127);
    }
    close(fds[1]);
    std::string number;
    char c = 0;
    while (read(fds[0], &c, 1) == 1 && c != '\n') number += c;
    close(fds[0]);
    if (number.empty()) throw std::runtime_error("Xvfb did not start (is it installed?)");
    display_ = ":" + number;
}

XvfbServer::~XvfbServer() {
    if (pid_ > 0) {
        kill(pid_, SIGTERM);
        waitpid(pid_, nullptr, 0);
    }
}

LabProcess::LabProcess(const std::string& display, const std::vector<std::string>& args,
                       const fs::path& folder)
    : display_(display), folder_(folder) {
    pid_ = fork();
    if (pid_ == 0) {
        if (chdir(folder.c_str()) != 0) _exit(127);
        freopen("lab-output.txt", "w", stdout);
        dup2(fileno(stdout), fileno(stderr));
        setenv("DISPLAY", display.c_str(), 1);
        // The panel writes each widget's name and rectangle here, for findWidget.
        setenv("PHONGLAB_LAYOUT_FILE", "layout.txt", 1);
        std::vector<char*> argv;
        const std::string program = PHONGLAB_BINARY;
        argv.push_back(const_cast<char*>(program.c_str()));
        argv.push_back(const_cast<char*>("lab"));
        for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
        argv.push_back(nullptr);
        execv(program.c_str(), argv.data());
        _exit(127);
    }
}

LabProcess::~LabProcess() {
    if (pid_ > 0 && !status_) {
        kill(pid_, SIGKILL);
        waitpid(pid_, nullptr, 0);
    }
}

std::string LabProcess::waitForWindow(std::chrono::seconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline) {
        const auto r =
            runProcess("/usr/bin/xdotool", {"search", "--onlyvisible", "--name", "^phonglab"},
                       {"DISPLAY=" + display_});
        std::istringstream ids(r.out);
        std::string id;
        if (r.exitCode == 0 && (ids >> id)) return id;
        if (waitForExit(0s)) return {};  // it died
        std::this_thread::sleep_for(100ms);
    }
    return {};
}

bool LabProcess::xdotool(const std::vector<std::string>& args) const {
    return runProcess("/usr/bin/xdotool", args, {"DISPLAY=" + display_}).exitCode == 0;
}

std::optional<Image> LabProcess::screenshot(std::chrono::seconds timeout) {
    const auto before = screenshotsIn(folder_);
    if (!xdotool({"key", "F12"})) return std::nullopt;
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline) {
        for (const fs::path& p : screenshotsIn(folder_)) {
            if (!before.count(p)) return readPng(p);  // written by rename: complete when seen
        }
        std::this_thread::sleep_for(50ms);
    }
    return std::nullopt;
}

std::optional<int> LabProcess::waitForExit(std::chrono::seconds timeout) {
    if (status_) return status_;
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    do {
        int status = 0;
        if (waitpid(pid_, &status, WNOHANG) == pid_) {
            status_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
            return status_;
        }
        std::this_thread::sleep_for(20ms);
    } while (std::chrono::steady_clock::now() < deadline);
    return std::nullopt;
}

std::string LabProcess::output() const {
    std::ifstream in(folder_ / "lab-output.txt");
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

}  // namespace phonglab::test
