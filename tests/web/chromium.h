// Chromium: headless Chromium (WebGL2 on SwiftShader) driven through the DevTools protocol over
// --remote-debugging-pipe: no port, no websocket, the protocol's JSON on two pipes.
#pragma once

#include <sys/types.h>
#include <string>

#include <nlohmann/json.hpp>

namespace phonglab::test {

class Chromium {
  public:
    // Starts the browser with an empty profile and one page; throws std::runtime_error if it
    // cannot (the message says which executable was tried).
    Chromium(int width, int height);
    ~Chromium();
    Chromium(const Chromium&) = delete;
    Chromium& operator=(const Chromium&) = delete;

    // A protocol command on the page's session; its result, or std::runtime_error with the
    // protocol's error.
    nlohmann::json command(const std::string& method, const nlohmann::json& params = {});
    // Loads `url` and waits (up to `seconds`) until `readyExpression` is true on the page.
    void open(const std::string& url, const std::string& readyExpression, double seconds = 30);
    // The value of a JavaScript expression (awaited if it is a promise); throws with the page's
    // exception text if it throws.
    nlohmann::json evaluate(const std::string& expression);
    // The page's console messages and exceptions so far, for failure messages.
    const std::string& console() const { return console_; }

    // The executable: $PHONGLAB_CHROMIUM, else chromium on the PATH; empty when there is none.
    static std::string executable();

  private:
    nlohmann::json send(const std::string& method, const nlohmann::json& params,
                        const std::string& session);
    void write(const std::string& message);
    nlohmann::json read();  // the next message

    pid_t pid_ = -1;
    int toBrowser_ = -1;
    int fromBrowser_ = -1;
    int nextId_ = 1;
    std::string buffer_;
    std::string session_;
    std::string profile_;
    std::string console_;
};

}  // namespace phonglab::test
