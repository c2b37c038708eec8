// Drawing the line plot: frame, grid, ticks, labels, the series and their legend.
#include "image/line_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "image/draw.h"
#include "image/text.h"

namespace phonglab {

namespace {
constexpr Rgba8 kBackground{255, 255, 255, 255};
constexpr Rgba8 kInk{30, 30, 30, 255};
constexpr Rgba8 kGrid{225, 225, 225, 255};

std::string number(double v) {
    char buf[32];
    if (v >= 1e6) {
        std::snprintf(buf, sizeof buf, "%gM", v / 1e6);
    } else if (v >= 10000) {
        std::snprintf(buf, sizeof buf, "%.0fk", v / 1000);
    } else {
        std::snprintf(buf, sizeof buf, "%g", v);
    }
    return buf;
}

// A round step (1, 2 or 5 times a power of ten) giving about `ticks` intervals up to `top`.
double niceStep(double top, int ticks) {
    const double raw = top / ticks;
    const double p = std::pow(10.0, std::floor(std::log10(raw)));
    for (double m : {1.0, 2.0, 5.0, 10.0}) {
        if (m * p >= raw) return m * p;
    }
    return 10.0 * p;
}
}  // namespace

Image plotImage(const LinePlot& plot) {
    Image img(plot.width, plot.height, kBackground);
    const int left = 70, right = 20, top = 40, bottom = 55;
    const int w = plot.width - left - right, h = plot.height - top - bottom;

    double xMin = 1e300, xMax = 0.0, yMin = 1e300, yMax = 0.0;
    for (const PlotSeries& s : plot.series) {
        for (double x : s.x) {
            xMin = std::min(xMin, x);
            xMax = std::max(xMax, x);
        }
        for (double y : s.y) {
            yMax = std::max(yMax, y);
            if (y > 0.0) yMin = std::min(yMin, y);
        }
    }
    if (!(xMin > 0.0) || xMin >= xMax) {
        xMin = 1.0;
        xMax = std::max(10.0, xMax);
    }
    const double step = niceStep(std::max(yMax, 1e-9), 5);
    const double yTop = step * std::ceil(std::max(yMax, 1e-9) / step);
    const double lx0 = std::floor(std::log10(xMin)), lx1 = std::ceil(std::log10(xMax));
    auto px = [&](double x) {
        return static_cast<float>(left + w * (std::log10(x) - lx0) / std::max(1e-9, lx1 - lx0));
    };
    const double ly0 = std::floor(std::log10(std::min(yMin, std::max(yMax, 1e-9))));
    const double ly1 = std::max(ly0 + 1.0, std::ceil(std::log10(std::max(yMax, 1e-9))));
    auto py = [&](double y) {
        if (plot.logY) {
            const double l = std::log10(std::max(y, 1e-300));
            return static_cast<float>(top + h - h * (l - ly0) / (ly1 - ly0));
        }
        return static_cast<float>(top + h - h * y / yTop);
    };

    // Grid and ticks: every power of ten (and 2 and 5 between) on x, every step on y.
    for (double d = lx0; d <= lx1 + 1e-9; d += 1.0) {
        for (double m : {1.0, 2.0, 5.0}) {
            const double x = m * std::pow(10.0, d);
            if (std::log10(x) > lx1 + 1e-9) break;
            const float X = px(x);
            drawLine(img, X, static_cast<float>(top), X, static_cast<float>(top + h), kGrid);
            const std::string t = number(x);
            drawText(img, static_cast<int>(X) - textWidth(t) / 2, top + h + 8, t, kInk);
        }
    }
    auto yTick = [&](double y) {
        const float Y = py(y);
        drawLine(img, static_cast<float>(left), Y, static_cast<float>(left + w), Y, kGrid);
        const std::string t = number(y);
        drawText(img, left - 8 - textWidth(t), static_cast<int>(Y) - 5, t, kInk);
    };
    if (plot.logY) {
        for (double d = ly0; d <= ly1 + 1e-9; d += 1.0) {
            for (double m : {1.0, 2.0, 5.0}) {
                if (d + std::log10(m) > ly1 + 1e-9) break;
                yTick(m * std::pow(10.0, d));
            }
        }
    } else {
        for (double y = 0.0; y <= yTop + 1e-9; y += step) yTick(y);
    }
    drawLine(img, static_cast<float>(left), static_cast<float>(top + h),
             static_cast<float>(left + w), static_cast<float>(top + h), kInk);
    drawLine(img, static_cast<float>(left), static_cast<float>(top), static_cast<float>(left),
             static_cast<float>(top + h), kInk);

    for (const PlotSeries& s : plot.series) {
        for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
            const float X = px(s.x[i]), Y = py(s.y[i]);
            if (i > 0) {
                const float X0 = px(s.x[i - 1]), Y0 = py(s.y[i - 1]);
                // Two pixels wide, so that the curve reads over the grid.
                drawLine(img, X0, Y0, X, Y, s.color);
                drawLine(img, X0, Y0 + 1.0f, X, Y + 1.0f, s.color);
            }
            drawDot(img, X, Y, 3.0f, s.color);
        }
    }

    drawText(img, left, 6, plot.title, kInk, 2);
    drawText(img, left + w / 2 - textWidth(plot.xLabel) / 2, plot.height - 22, plot.xLabel, kInk);
    drawText(img, 6, top - 11, plot.yLabel, kInk);
    int ly = top + 10;
    for (const PlotSeries& s : plot.series) {
        const int lx = left + w - 10 - textWidth(s.label) - 24;
        drawLine(img, static_cast<float>(lx), static_cast<float>(ly + 5),
                 static_cast<float>(lx + 18), static_cast<float>(ly + 5), s.color);
        drawDot(img, static_cast<float>(lx + 9), static_cast<float>(ly + 5), 3.0f, s.color);
        drawText(img, lx + 24, ly, s.label, kInk);
        ly += 16;
    }
    return img;
}

}  // namespace phonglab
