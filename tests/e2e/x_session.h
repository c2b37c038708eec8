// A private Xvfb server and a lab process on it, driven with real X input events (xdotool).
#pragma once

#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "image/image.h"

namespace phonglab::test {

// Starts Xvfb on a free display (it picks one with -displayfd) with a 24-bit screen.
class XvfbServer {
  public:
    XvfbServer();
    ~XvfbServer();
    XvfbServer(const XvfbServer&) = delete;
    XvfbServer& operator=(const XvfbServer&) = delete;
    const std::string& display() const { return display_; }  // ":N"

  private:
    pid_t pid_ = -1;
    std::string display_;
};

// `phonglab lab ARGS` on a display, in its own working folder (where screenshots land).
class LabProcess {
  public:
    LabProcess(const std::string& display, const std::vector<std::string>& args,
               const std::filesystem::path& folder);
    ~LabProcess();  // kills it if still running
    LabProcess(const LabProcess&) = delete;
    LabProcess& operator=(const LabProcess&) = delete;

    // Waits for the window to be mapped; its X id, or empty after the timeout.
    std::string waitForWindow(std::chrono::seconds timeout);
    // Sends keys or other xdotool commands ("key", "F12") to the display; true on success.
    bool xdotool(const std::vector<std::string>& args) const;
    // Presses F12 and waits for the new screenshot file to appear; nullopt on timeout.
    std::optional<Image> screenshot(std::chrono::seconds timeout);
    // Waits for the process to exit; its status, or nullopt on timeout.
    std::optional<int> waitForExit(std::chrono::seconds timeout);
    std::string output() const;  // what it printed on stdout and stderr

  private:
    std::string display_;
    std::filesystem::path folder_;
    pid_t pid_ = -1;
    std::optional<int> status_;
};

}  // namespace phonglab::test
