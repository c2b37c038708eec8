// The web page's frame time in headless Chromium (WebGL2 on SwiftShader): the page's own
// timeFrames over the scene of its URL query, printed as `web frames N median X ms p95 Y ms`.
// scripts/bench-web.sh runs it beside the desktop lab's `--frames`. SETUP, a JavaScript
// expression evaluated on the page before the frames are timed, is for profiling a part
// (`phonglab.program(...)`: a learner's shaders).
#include <cstdio>
#include <exception>
#include <string>

#include "web/chromium.h"
#include "web/static_server.h"

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: web_frame_time PAGE_DIR [QUERY] [FRAMES] [SETUP]\n");
        return 2;
    }
    const std::string query = argc > 2 ? argv[2] : "size=800x600&hide-panel=1";
    const int frames = argc > 3 ? std::stoi(argv[3]) : 200;
    try {
        phonglab::test::StaticServer server(argv[1]);
        phonglab::test::Chromium browser(1280, 800);
        browser.open(server.url() + "index.html?" + query, "window.phonglab && phonglab.ready");
        if (argc > 4) {
            const auto setup = browser.evaluate(argv[4]);
            if (!setup.is_null()) std::printf("setup: %s\n", setup.dump().c_str());
        }
        const auto r = browser.evaluate("phonglab.timeFrames(" + std::to_string(frames) + ")");
        std::printf("web frames %d median %.3f ms p95 %.3f ms (%s)\n", frames,
                    r["median"].get<double>(), r["p95"].get<double>(),
                    r["renderer"].get<std::string>().c_str());
    } catch (const std::exception& e) {
        std::fprintf(stderr, "web_frame_time: %s\n", e.what());
        return 1;
    }
    return 0;
}
