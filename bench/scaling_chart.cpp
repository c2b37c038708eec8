// scaling_chart: the frame-time curves of scripts/bench-scaling.sh as one PNG, a panel a sweep.
// Reads CSV lines "sweep,series,x,milliseconds" (sweep: objects, megapixels or triangles).
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>

#include "image/line_plot.h"
#include "image/png_io.h"

int main(int argc, char** argv) {
    using namespace phonglab;
    if (argc != 3) {
        std::cerr << "usage: scaling_chart RESULTS.csv CHART.png\n";
        return 2;
    }
    std::ifstream in(argv[1]);
    if (!in) {
        std::cerr << "scaling_chart: cannot read " << argv[1] << '\n';
        return 2;
    }
    // sweep -> series -> points, in the order they come.
    std::map<std::string, std::map<std::string, PlotSeries>> sweeps;
    int lineNumber = 0;
    for (std::string line; std::getline(in, line);) {
        ++lineNumber;
        std::istringstream row(line);
        std::string sweep, series, x, ms;
        if (!std::getline(row, sweep, ',') || !std::getline(row, series, ',') ||
            !std::getline(row, x, ',') || !std::getline(row, ms)) {
            std::cerr << argv[1] << ':' << lineNumber << ": expected sweep,series,x,ms\n";
            return 2;
        }
        PlotSeries& s = sweeps[sweep][series];
        s.label = series;
        s.x.push_back(std::stod(x));
        s.y.push_back(std::stod(ms));
    }
    const Rgba8 colours[] = {
        {200, 60, 40, 255}, {40, 90, 200, 255}, {40, 150, 70, 255}, {150, 80, 170, 255}};
    struct Panel {
        const char* sweep;
        const char* title;
        const char* xLabel;
    };
    const Panel panels[] = {
        {"objects", "frame time against objects (cubes, 1920x1080)", "objects"},
        {"megapixels", "frame time against pixels (10,000 cubes)", "megapixels"},
        {"triangles", "frame time against triangles (one sphere, 1920x1080)", "triangles"},
    };
    constexpr int kWidth = 900, kHeight = 420;
    Image chart(kWidth, kHeight * 3, Rgba8{255, 255, 255, 255});
    int top = 0;
    for (const Panel& p : panels) {
        LinePlot plot;
        plot.title = p.title;
        plot.xLabel = p.xLabel;
        plot.yLabel = "ms (log)";
        plot.width = kWidth;
        plot.height = kHeight;
        plot.logY = true;
        int c = 0;
        for (auto& [name, s] : sweeps[p.sweep]) {
            s.color = colours[c++ % 4];
            plot.series.push_back(s);
        }
        const Image panel = plotImage(plot);
        for (int y = 0; y < kHeight; ++y) {
            for (int x = 0; x < kWidth; ++x) chart.at(x, top + y) = panel.at(x, y);
        }
        top += kHeight;
    }
    writePng(argv[2], chart);
    return 0;
}
