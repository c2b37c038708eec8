// A line plot as an image: series of (x, y) points over a logarithmic x axis, with ticks,
// labels, a title and a legend; what `phonglab tessellation` writes.
#pragma once

#include <string>
#include <vector>

#include "image/image.h"

namespace phonglab {

struct PlotSeries {
    std::string label;
    Rgba8 color;
    std::vector<double> x;  // > 0 (the axis is logarithmic)
    std::vector<double> y;  // >= 0
};

struct LinePlot {
    std::string title;
    std::string xLabel;
    std::string yLabel;
    std::vector<PlotSeries> series;
    int width = 800;
    int height = 500;
    bool logY = false;  // a logarithmic y axis too (y > 0): a straight line of slope 1 is linear
};

// The plot; the y axis runs from 0 to a round number above the largest y, or over whole
// decades when logarithmic.
Image plotImage(const LinePlot& plot);

}  // namespace phonglab
