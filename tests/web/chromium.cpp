// The DevTools protocol over --remote-debugging-pipe: fd 3 carries commands to the browser and
// fd 4 its answers and events, each a JSON text ended by a NUL byte.
#include "web/chromium.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <thread>
#include <vector>

extern char** environ;

namespace phonglab::test {

namespace {
using Clock = std::chrono::steady_clock;

bool executableFile(const std::string& p) {
    return ::access(p.c_str(), X_OK) == 0;
}
}  // namespace

std::string Chromium::executable() {
    if (const char* e = std::getenv("PHONGLAB_CHROMIUM")) return e;
    if (const char* path = std::getenv("PATH")) {
        std::string all = path;
        std::size_t start = 0;
        while (start <= all.size()) {
            std::size_t end = all.find(':', start);
            if (end == std::string::npos) end = all.size();
            for (const char* name : {"chromium", "chromium-browser"}) {
                const std::string candidate = all.substr(start, end - start) + "/" + name;
                if (executableFile(candidate)) return candidate;
            }
            start = end + 1;
        }
    }
    return {};
}

Chromium::Chromium(int width, int height) {
    const std::string exe = executable();
    if (exe.empty()) throw std::runtime_error("no chromium on the PATH (install-deps installs it)");
    char dir[] = "/tmp/phonglab-chromium-XXXXXX";
    if (::mkdtemp(dir) == nullptr) throw std::runtime_error("no folder for Chromium's profile");
    profile_ = dir;
    int in[2], out[2];  // in: to the browser; out: from it
    if (::pipe2(in, O_CLOEXEC) != 0 || ::pipe2(out, O_CLOEXEC) != 0) {
        throw std::runtime_error("no pipes for Chromium");
    }
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, in[0], 3);
    posix_spawn_file_actions_adddup2(&actions, out[1], 4);
    const int devnull = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
    posix_spawn_file_actions_adddup2(&actions, devnull, 1);
    posix_spawn_file_actions_adddup2(&actions, devnull, 2);
    // WebGL2 without a GPU: ANGLE on SwiftShader. The rest keeps a sandboxed, offline machine
    // from waiting on the network, and runs as root (the tests' machines) without a sandbox.
    std::vector<std::string> args = {
        exe,
        "--headless=new",
        "--remote-debugging-pipe",
        "--use-angle=swiftshader",
        "--enable-unsafe-swiftshader",
        "--no-sandbox",
        "--no-first-run",
        "--no-default-browser-check",
        "--disable-background-networking",
        "--disable-component-update",
        "--disable-sync",
        "--disable-extensions",
        "--mute-audio",
        "--hide-scrollbars",
        "--force-device-scale-factor=1",
        "--window-size=" + std::to_string(width) + "," + std::to_string(height),
        "--user-data-dir=" + profile_,
        "about:blank"};
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    const int rc = ::posix_spawn(&pid_, exe.c_str(), &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    ::close(devnull);
    ::close(in[0]);
    ::close(out[1]);
    toBrowser_ = in[1];
    fromBrowser_ = out[0];
    if (rc != 0) throw std::runtime_error("cannot start " + exe);

    // The page the browser opened, and a session on it.
    const nlohmann::json targets = send("Target.getTargets", nlohmann::json::object(), "");
    std::string target;
    for (const auto& t : targets["targetInfos"]) {
        if (t["type"] == "page") target = t["targetId"];
    }
    if (target.empty()) {
        target = send("Target.createTarget", {{"url", "about:blank"}}, "")["targetId"];
    }
    session_ =
        send("Target.attachToTarget", {{"targetId", target}, {"flatten", true}}, "")["sessionId"];
    command("Runtime.enable");
    command("Page.enable");
    command("Log.enable");  // the browser's own messages (WebGL's among them)
}

Chromium::~Chromium() {
    if (toBrowser_ >= 0) {
        try {
            send("Browser.close", nlohmann::json::object(), "");
        } catch (const std::exception&) {
        }
        ::close(toBrowser_);
    }
    if (pid_ > 0) {
        // A browser that does not close within a few seconds is stopped.
        for (int i = 0; i < 50; ++i) {
            if (::waitpid(pid_, nullptr, WNOHANG) == pid_) {
                pid_ = -1;
                break;
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(100));
        }
        if (pid_ > 0) {
            ::kill(pid_, SIGKILL);
            ::waitpid(pid_, nullptr, 0);
        }
    }
    if (fromBrowser_ >= 0) ::close(fromBrowser_);
    std::error_code ec;
    if (!profile_.empty()) std::filesystem::remove_all(profile_, ec);
}

void Chromium::write(const std::string& message) {
    std::string data = message;
    data.push_back('\0');
    std::size_t sent = 0;
    while (sent < data.size()) {
        const ssize_t n = ::write(toBrowser_, data.data() + sent, data.size() - sent);
        if (n <= 0) throw std::runtime_error("Chromium closed its pipe");
        sent += static_cast<std::size_t>(n);
    }
}

nlohmann::json Chromium::read() {
    const auto deadline = Clock::now() + std::chrono::seconds(60);
    while (true) {
        const std::size_t end = buffer_.find('\0');
        if (end != std::string::npos) {
            nlohmann::json m = nlohmann::json::parse(buffer_.substr(0, end));
            buffer_.erase(0, end + 1);
            return m;
        }
        pollfd p{fromBrowser_, POLLIN, 0};
        const auto left =
            std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
        if (left <= 0 || ::poll(&p, 1, static_cast<int>(left)) <= 0) {
            throw std::runtime_error("Chromium did not answer within 60 s");
        }
        char buf[65536];
        const ssize_t n = ::read(fromBrowser_, buf, sizeof buf);
        if (n <= 0) throw std::runtime_error("Chromium exited");
        buffer_.append(buf, static_cast<std::size_t>(n));
    }
}

nlohmann::json Chromium::send(const std::string& method, const nlohmann::json& params,
                              const std::string& session) {
    const int id = nextId_++;
    nlohmann::json m = {{"id", id}, {"method", method}, {"params", params}};
    if (!session.empty()) m["sessionId"] = session;
    write(m.dump());
    while (true) {
        nlohmann::json r = read();
        if (r.contains("method")) {  // an event: keep what the page said
            const std::string ev = r["method"];
            if (ev == "Runtime.consoleAPICalled") {
                for (const auto& a : r["params"]["args"]) {
                    console_ += a.value("value", nlohmann::json()).dump() + " ";
                }
                console_ += "\n";
            } else if (ev == "Log.entryAdded") {
                console_ += r["params"]["entry"].value("text", std::string()) + "\n";
            } else if (ev == "Runtime.exceptionThrown") {
                console_ += r["params"]["exceptionDetails"].dump() + "\n";
            }
            continue;
        }
        if (r.value("id", -1) != id) continue;
        if (r.contains("error")) {
            throw std::runtime_error(method + ": " + r["error"].dump());
        }
        return r["result"];
    }
}

nlohmann::json Chromium::command(const std::string& method, const nlohmann::json& params) {
    return send(method, params.is_null() ? nlohmann::json::object() : params, session_);
}

nlohmann::json Chromium::evaluate(const std::string& expression) {
    const nlohmann::json r =
        command("Runtime.evaluate",
                {{"expression", expression}, {"awaitPromise", true}, {"returnByValue", true}});
    if (r.contains("exceptionDetails")) {
        const auto& d = r["exceptionDetails"];
        std::string text = d.value("text", std::string());
        if (d.contains("exception"))
            text += " " + d["exception"].value("description", std::string());
        throw std::runtime_error("the page threw: " + text + " (" + expression + ")");
    }
    return r["result"].value("value", nlohmann::json());
}

void Chromium::open(const std::string& url, const std::string& readyExpression, double seconds) {
    command("Page.navigate", {{"url", url}});
    const auto deadline = Clock::now() + std::chrono::duration<double>(seconds);
    while (Clock::now() < deadline) {
        try {
            if (evaluate("Boolean(" + readyExpression + ")") == true) return;
        } catch (const std::runtime_error&) {
            // The page is between documents.
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    throw std::runtime_error(url + ": not ready (" + readyExpression + ") within " +
                             std::to_string(static_cast<int>(seconds)) + " s; console:\n" +
                             console_);
}

}  // namespace phonglab::test
