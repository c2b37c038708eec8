// `phonglab compare A.png B.png`: how two images differ, in figures and as a heat map.
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <iterator>
#include <memory>

#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/output_file.h"
#include "image/heat_map.h"
#include "image/image_compare.h"
#include "image/png_io.h"
#include "reference/reference_check.h"
#include "scene/usage_error.h"
#include "scene/value_parsing.h"
#include "util/json_text.h"

namespace phonglab {

namespace {
struct CompareArgs {
    std::string a;
    std::string b;
    std::string output;  // -o, empty when not given
    double amplify = 8.0;
    int threshold = -1;  // --threshold; -1: the GL tests' tolerance
    bool json = false;
};

// A missing or unreadable file is the user's input, not a failure of phonglab: exit 2.
Image readInput(const std::string& path, const char* which) {
    try {
        return readPng(path);
    } catch (const std::exception& e) {
        throw UsageError(std::string(which) + " \"" + path + "\": expected a readable PNG file (" +
                         e.what() + ")");
    }
}

int runCompare(const CompareArgs& args) {
    std::unique_ptr<OutputFile> diffFile;
    if (!args.output.empty()) diffFile = std::make_unique<OutputFile>("-o", args.output, ".png");
    const Image a = readInput(args.a, "A");
    const Image b = readInput(args.b, "B");
    if (a.width() != b.width() || a.height() != b.height()) {
        throw UsageError("A and B differ in size: " + std::to_string(a.width()) + "x" +
                         std::to_string(a.height()) + " and " + std::to_string(b.width()) + "x" +
                         std::to_string(b.height()) + "; expected two images of one size");
    }
    const ImageDifference d = compareImages(a, b);
    // By default the tolerance the GL tests hold an image to the CPU reference with (a driver's
    // rounding is not a difference); --threshold N counts only what is more than N off.
    const bool tolerance = args.threshold < 0;
    const int limit = tolerance ? kObjectTolerance.maxDiff : args.threshold;
    const std::size_t over = pixelsOver(a, b, limit);
    const bool meanWithin =
        !tolerance || std::all_of(std::begin(d.meanDiff), std::end(d.meanDiff),
                                  [](double m) { return m <= kObjectTolerance.meanDiff; });
    if (diffFile) {
        diffFile->write(encodePng(heatMap(a, b, args.amplify)));
        diffFile->commit();
    }
    const bool within = over == 0 && meanWithin;
    if (args.json) {
        nlohmann::ordered_json j;
        j["a"] = args.a;
        j["b"] = args.b;
        j["size"] = {a.width(), a.height()};
        j["max"] = {d.channelMax[0], d.channelMax[1], d.channelMax[2]};
        j["mean"] = {d.meanDiff[0], d.meanDiff[1], d.meanDiff[2]};
        j["threshold"] = limit;
        j["tolerance"] = tolerance ? nlohmann::ordered_json{{"max", kObjectTolerance.maxDiff},
                                                            {"mean", kObjectTolerance.meanDiff}}
                                   : nlohmann::ordered_json(nullptr);
        j["pixels_over"] = over;
        j["pixels"] = d.pixels;
        if (d.maxDiff > 0) {
            const Rgba8 p = a.at(d.worstX, d.worstY);
            const Rgba8 q = b.at(d.worstX, d.worstY);
            j["worst"] = {
                {"pixel", {d.worstX, d.worstY}}, {"a", {p.r, p.g, p.b}}, {"b", {q.r, q.g, q.b}}};
        } else {
            j["worst"] = nullptr;
        }
        j["within"] = within;
        std::cout << jsonText(j, 2) << '\n';
    } else {
        std::printf("size         %dx%d\n", a.width(), a.height());
        std::printf("max          R %d  G %d  B %d  (1/255 steps)\n", d.channelMax[0],
                    d.channelMax[1], d.channelMax[2]);
        std::printf("mean         R %.4f  G %.4f  B %.4f\n", d.meanDiff[0], d.meanDiff[1],
                    d.meanDiff[2]);
        std::printf(
            "over %-7d %zu of %zu pixels (%.3f%%)\n", limit, over, d.pixels,
            d.pixels > 0 ? 100.0 * static_cast<double>(over) / static_cast<double>(d.pixels) : 0.0);
        if (d.maxDiff > 0) {
            const Rgba8 p = a.at(d.worstX, d.worstY);
            const Rgba8 q = b.at(d.worstX, d.worstY);
            std::printf("worst        (%d, %d): A (%d, %d, %d), B (%d, %d, %d)\n", d.worstX,
                        d.worstY, p.r, p.g, p.b, q.r, q.g, q.b);
        } else {
            std::printf("worst        none: the images are the same\n");
        }
        if (diffFile) std::printf("difference   %s\n", args.output.c_str());
        if (!tolerance) {
            std::printf("%s\n", within ? "within the threshold" : "over the threshold");
        } else if (d.maxDiff == 0) {
            std::printf("the same\n");
        } else if (within) {
            std::printf("same within tolerance (max %d/255 at %zu pixels)\n", d.maxDiff,
                        pixelsOver(a, b, 0));
        } else {
            std::printf(
                "different: over the tolerance (max %d/255 and mean %.1f/255 a channel, the GL "
                "tests' own; --threshold 0 for exact equality)\n",
                kObjectTolerance.maxDiff, kObjectTolerance.meanDiff);
        }
    }
    return within ? 0 : 1;
}
}  // namespace

CommandRunner addCompareCommand(CLI::App& app) {
    auto args = std::make_shared<CompareArgs>();
    CLI::App* cmd = app.add_subcommand(
        "compare", "How two PNG images of one size differ: figures, and a heat-map image");
    cmd->add_option("A", args->a, "the first image (a PNG file of up to 256 MiB)")
        ->required()
        ->type_name("A.png");
    cmd->add_option("B", args->b, "the second image (a PNG file of up to 256 MiB)")
        ->required()
        ->type_name("B.png");
    cmd->add_option("-o,--output", args->output,
                    "write the difference as a heat map (black: equal; blue, red, yellow, white: "
                    "more)")
        ->type_name("DIFF.png");
    // Checked as the other numbers are: CLI11's own check let "nan" and "0x10" through and
    // worded its refusals its own way.
    addNumberOption(*cmd, "--amplify", args->amplify, 1.0, 255.0, "K",
                    "heat-map gain: a difference of 255/K steps is white (default 8)");
    addWholeNumberOption(*cmd, "--threshold", args->threshold, 0, 255,
                         "the largest per-channel difference, in 1/255 steps, that still counts "
                         "as equal; 0: exactly equal (default: the GL tests' tolerance, max 3/255 "
                         "and mean 0.5/255 a channel, within which GL and the CPU reference "
                         "agree)");
    cmd->add_flag("--json", args->json, "print the figures as one JSON object");
    cmd->footer(
        "Exit status: 0 within the threshold (or the tolerance), 1 over it, 2 bad input (missing, "
        "not a PNG, "
        "sizes differ).");
    return [args] { return runCompare(*args); };
}

}  // namespace phonglab
