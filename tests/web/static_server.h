// StaticServer: the built page's folder over HTTP on 127.0.0.1 (a free port), for the browser
// tests; a thread answers GET requests until the server is destroyed.
#pragma once

#include <atomic>
#include <filesystem>
#include <string>
#include <thread>

namespace phonglab::test {

class StaticServer {
  public:
    explicit StaticServer(std::filesystem::path root);
    ~StaticServer();
    StaticServer(const StaticServer&) = delete;
    StaticServer& operator=(const StaticServer&) = delete;

    // "http://127.0.0.1:PORT/"
    std::string url() const { return "http://127.0.0.1:" + std::to_string(port_) + "/"; }

  private:
    void serve();
    void answer(int client);

    std::filesystem::path root_;
    int listener_ = -1;
    int port_ = 0;
    std::atomic<bool> stopping_{false};
    std::thread thread_;
};

}  // namespace phonglab::test
