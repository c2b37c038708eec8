// phonglab's web page beside a three.js page of the same scene (bench/web/three.html), in one
// headless Chromium (WebGL2 on SwiftShader), interleaved: each pair times both pages' frames the
// same way (draw, a one-pixel readPixels; the median of N after 10 warm-up frames), the order
// alternating between pairs so that a drift of the machine falls on both. Then each page's
// start: navigation to its first frame drawn, in a fresh browser (the first visit) and again in
// the same one (the next visit: HTTP cache and service worker). scripts/bench-web-three.sh.
#include <algorithm>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "web/chromium.h"
#include "web/static_server.h"

namespace {

using phonglab::test::Chromium;

struct Page {
    std::string name;
    std::string path;   // under the site, with its query
    std::string ready;  // true once the first frame is drawn
    std::string times;  // the expression that times N frames: {median, p95, renderer}
    std::string first;  // navigation to the first frame, ms
    std::string marks;  // where the start went ({part: ms from the navigation}), or ""
};

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
}

std::string range(const std::vector<double>& v, int digits) {
    const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
    char text[96];
    std::snprintf(text, sizeof text, "%.*f-%.*f", digits, *lo, digits, *hi);
    return text;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: web_vs_three SITE_DIR [FRAMES] [PAIRS] [SIZE] [--no-start]\n");
        return 2;
    }
    const int frames = argc > 2 ? std::stoi(argv[2]) : 200;
    const int pairs = argc > 3 ? std::stoi(argv[3]) : 5;
    const std::string size = argc > 4 ? argv[4] : "800x600";
    const bool start = !(argc > 5 && std::string(argv[5]) == "--no-start");
    try {
        phonglab::test::StaticServer server(argv[1]);
        const std::string n = std::to_string(frames);
        for (const auto& [shading, peer] :
             {std::pair<std::string, std::string>{"phong", "phong"}, {"gouraud", "lambert"}}) {
            const Page pages[2] = {
                {"phonglab",
                 "index.html?size=" + size +
                     "&hide-panel=1&camera=0,0,3&target=0,0,0"
                     "&shading=" +
                     shading,
                 "window.phonglab && phonglab.ready", "phonglab.timeFrames(" + n + ")",
                 "phonglab.firstFrameMs", "phonglab.startMarks"},
                {"three.js", "three.html?size=" + size + "&material=" + peer,
                 "window.bench && bench.ready", "bench.timeFrames(" + n + ")", "bench.firstFrameMs",
                 ""}};
            std::vector<double> ms[2], ratios;
            Chromium browser(1280, 800);
            for (int pair = 0; pair < pairs; ++pair) {
                double pairMs[2] = {0, 0};
                for (int k = 0; k < 2; ++k) {
                    const int i = (pair % 2 == 0) ? k : 1 - k;  // alternate which goes first
                    browser.open(server.url() + pages[i].path, pages[i].ready);
                    const nlohmann::json r = browser.evaluate(pages[i].times);
                    pairMs[i] = r["median"].get<double>();
                    ms[i].push_back(pairMs[i]);
                    if (pair == 0 && i == 1) {  // three.js's page says the unmasked renderer
                        std::printf("%s: renderer %s\n", shading.c_str(),
                                    r["renderer"].get<std::string>().c_str());
                    }
                }
                ratios.push_back(pairMs[0] / pairMs[1]);
                std::printf("%s pair %d: phonglab %.3f ms, three.js (%s) %.3f ms, ratio %.2fx\n",
                            shading.c_str(), pair + 1, pairMs[0], peer.c_str(), pairMs[1],
                            ratios.back());
            }
            std::printf(
                "%s: phonglab median %.3f ms (%s), three.js median %.3f ms (%s), ratio "
                "median %.2fx (%s), %d frames a page, %d pairs, %s\n",
                shading.c_str(), median(ms[0]), range(ms[0], 3).c_str(), median(ms[1]),
                range(ms[1], 3).c_str(), median(ratios), range(ratios, 2).c_str(), frames, pairs,
                size.c_str());
            // The start: a fresh browser's first visit, then the next visit in the same browser.
            for (int i = 0; i < 2 && start; ++i) {
                std::vector<double> first, next;
                std::string marks[2];
                for (int t = 0; t < 3; ++t) {
                    Chromium fresh(1280, 800);
                    fresh.open(server.url() + pages[i].path, pages[i].ready);
                    first.push_back(fresh.evaluate(pages[i].first).get<double>());
                    if (!pages[i].marks.empty()) marks[0] = fresh.evaluate(pages[i].marks).dump();
                    // The service worker takes the page over once it has started (and has
                    // cached its files), and the browser has cached the compiled wasm.
                    fresh.evaluate("new Promise((done) => setTimeout(done, 2000))");
                    fresh.open(server.url() + pages[i].path, pages[i].ready);
                    next.push_back(fresh.evaluate(pages[i].first).get<double>());
                    if (!pages[i].marks.empty()) marks[1] = fresh.evaluate(pages[i].marks).dump();
                }
                std::printf(
                    "%s: %s start, navigation to the first frame: first visit median "
                    "%.0f ms (%s), next visit median %.0f ms (%s)\n",
                    shading.c_str(), pages[i].name.c_str(), median(first), range(first, 0).c_str(),
                    median(next), range(next, 0).c_str());
                for (int v = 0; v < 2 && !marks[0].empty(); ++v) {
                    std::printf(
                        "%s: %s start, the last %s visit's parts (ms from the "
                        "navigation): %s\n",
                        shading.c_str(), pages[i].name.c_str(), v == 0 ? "first" : "next",
                        marks[v].c_str());
                }
            }
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "web_vs_three: %s\n", e.what());
        return 1;
    }
    return 0;
}
