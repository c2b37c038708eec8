// `phonglab animate`: frame counts, the ends equal to `render --time`, ramps, the encoders
// through ffmpeg, and errors that leave nothing behind.
#include <filesystem>
#include <fstream>
#include <iterator>

#include <gtest/gtest.h>

#include "image/image_compare.h"
#include "image/png_io.h"
#include "support/run_process.h"
#include "support/test_folder.h"

#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wconversion"
#pragma GCC diagnostic ignored "-Wsign-conversion"
#endif
#include <stb_image.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

namespace phonglab {
namespace {

namespace fs = std::filesystem;
using test::runPhonglab;

Image rendered(const fs::path& dir, const std::string& name, std::vector<std::string> flags) {
    std::vector<std::string> args = {"render", "-o", (dir / name).string()};
    args.insert(args.end(), flags.begin(), flags.end());
    const auto r = runPhonglab(args);
    EXPECT_EQ(r.exitCode, 0) << r.err;
    return readPng(dir / name);
}

TEST(AnimateCli, APngSequenceHasEveryFrameAndItsEndsAreRenderAtTheEndTimes) {
    const fs::path dir = test::freshTestFolder("animate-png");
    const auto r =
        runPhonglab({"animate", "--time", "0.5:3.5", "--frames", "4", "--size", "80x60",
                     "--light-path", "on", "-o", (dir / "frames" / "f%03d.png").string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir / "frames")) {
        names.push_back(e.path().filename().string());
    }
    std::sort(names.begin(), names.end());
    EXPECT_EQ(names, (std::vector<std::string>{"f000.png", "f001.png", "f002.png", "f003.png"}));
    const Image first = readPng(dir / "frames" / "f000.png");
    const Image second = readPng(dir / "frames" / "f001.png");
    const Image last = readPng(dir / "frames" / "f003.png");
    EXPECT_EQ(first,
              rendered(dir, "a.png", {"--time", "0.5", "--size", "80x60", "--light-path", "on"}));
    // The frames in between are evenly spaced: 0.5, 1.5, 2.5, 3.5.
    EXPECT_EQ(second,
              rendered(dir, "b.png", {"--time", "1.5", "--size", "80x60", "--light-path", "on"}));
    EXPECT_EQ(last,
              rendered(dir, "c.png", {"--time", "3.5", "--size", "80x60", "--light-path", "on"}));
    EXPECT_NE(first, last);  // the light moved
}

TEST(AnimateCli, AParamRampEndsAtItsValues) {
    const fs::path dir = test::freshTestFolder("animate-ramp");
    const auto r = runPhonglab({"animate", "--time", "0:0", "--frames", "3", "--size", "80x60",
                                "--param", "shininess=2:256", "--param",
                                "light-color=1,1,1:0.2,0.4,1", "-o", (dir / "%d.png").string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(readPng(dir / "0.png"),
              rendered(dir, "a.png", {"--time", "0", "--size", "80x60", "--shininess", "2"}));
    EXPECT_EQ(readPng(dir / "1.png"), rendered(dir, "b.png",
                                               {"--time", "0", "--size", "80x60", "--shininess",
                                                "129", "--light-color", "0.6,0.7,1"}));
    EXPECT_EQ(readPng(dir / "2.png"), rendered(dir, "c.png",
                                               {"--time", "0", "--size", "80x60", "--shininess",
                                                "256", "--light-color", "0.2,0.4,1"}));
}

TEST(AnimateCli, AGifHasEveryFrameCloseToRender) {
    const fs::path dir = test::freshTestFolder("animate-gif");
    const auto r = runPhonglab({"animate", "--time", "0:6", "--frames", "5", "--size", "96x72",
                                "-o", (dir / "light.gif").string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    std::ifstream in(dir / "light.gif", std::ios::binary);
    const std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)),
                                           std::istreambuf_iterator<char>());
    int* delays = nullptr;
    int w = 0, h = 0, frames = 0, channels = 0;
    unsigned char* pixels = stbi_load_gif_from_memory(bytes.data(), static_cast<int>(bytes.size()),
                                                      &delays, &w, &h, &frames, &channels, 4);
    ASSERT_NE(pixels, nullptr) << stbi_failure_reason();
    EXPECT_EQ(w, 96);
    EXPECT_EQ(h, 72);
    EXPECT_EQ(frames, 5);
    // A GIF has 256 colours: its first frame is render's image to within the palette's steps
    // (measured: mean under 2/255), and far from a black or a wrong frame.
    const Image want = rendered(dir, "a.png", {"--time", "0", "--size", "96x72"});
    double sum = 0.0;
    for (int i = 0; i < w * h; ++i) {
        const Rgba8 p = want.at(i % w, i / w);
        sum += std::abs(pixels[4 * i] - p.r) + std::abs(pixels[4 * i + 1] - p.g) +
               std::abs(pixels[4 * i + 2] - p.b);
    }
    EXPECT_LT(sum / (3.0 * w * h), 3.0);
    // And its last frame is render's at the last time.
    const Image last = rendered(dir, "b.png", {"--time", "6", "--size", "96x72"});
    const unsigned char* lastFrame = pixels + static_cast<std::size_t>(4 * w * h) * 4;
    double lastSum = 0.0, againstFirst = 0.0;
    for (int i = 0; i < w * h; ++i) {
        const Rgba8 p = last.at(i % w, i / w);
        const Rgba8 q = want.at(i % w, i / w);
        lastSum += std::abs(lastFrame[4 * i] - p.r) + std::abs(lastFrame[4 * i + 1] - p.g) +
                   std::abs(lastFrame[4 * i + 2] - p.b);
        againstFirst += std::abs(lastFrame[4 * i] - q.r) + std::abs(lastFrame[4 * i + 1] - q.g) +
                        std::abs(lastFrame[4 * i + 2] - q.b);
    }
    EXPECT_LT(lastSum / (3.0 * w * h), 3.0);
    EXPECT_GT(againstFirst, lastSum) << "the last frame is the last time's, not the first's";
    stbi_image_free(pixels);
    stbi_image_free(delays);
}

TEST(AnimateCli, AnMp4HasEveryFrame) {
    const fs::path dir = test::freshTestFolder("animate-mp4");
    const auto r = runPhonglab(
        {"animate", "--frames", "7", "--size", "64x48", "-o", (dir / "light.mp4").string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto probe =
        test::runProcess("/usr/bin/ffprobe", {"-v", "error", "-count_frames", "-show_entries",
                                              "stream=nb_read_frames,width,height,codec_name",
                                              "-of", "csv=p=0", (dir / "light.mp4").string()});
    ASSERT_EQ(probe.exitCode, 0) << probe.err;
    EXPECT_EQ(probe.out, "h264,64,48,7\n");
    EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
    // Its first frame, decoded, is render's image to within H.264's loss (not black, not another
    // time's).
    const auto decode =
        test::runProcess("/usr/bin/ffmpeg", {"-v", "error", "-i", (dir / "light.mp4").string(),
                                             "-vframes", "1", (dir / "first.png").string()});
    ASSERT_EQ(decode.exitCode, 0) << decode.err;
    const Image first = readPng(dir / "first.png");
    const Image want = rendered(dir, "a.png", {"--time", "0", "--size", "64x48"});
    EXPECT_LT(compareImages(first, want).worstMean(), 4.0);
}

TEST(AnimateCli, BadOutputsAndValuesAreUsageErrorsThatWriteNothing) {
    const fs::path dir = test::freshTestFolder("animate-bad");
    // Each with what its message must name.
    const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
        {{"-o", (dir / "film.avi").string()}, "-o"},
        {{"-o", (dir / "frames%s.png").string()}, "%04d"},
        {{"-o", (dir / "frames.png").string()}, "%04d"},
        {{"-o", (dir / "odd.mp4").string(), "--size", "81x60"}, "--size \"81x60\""},
        {{"-o", (dir / "a.gif").string(), "--time", "3"}, "--time \"3\""},
        {{"-o", (dir / "a.gif").string(), "--time", "0:1e9"}, "--time \"0:1e9\""},
        {{"-o", (dir / "a.gif").string(), "--frames", "0"}, "--frames"},
        {{"-o", (dir / "a.gif").string(), "--fps", "0"}, "--fps"},
        // A rate ffmpeg cannot take was accepted and failed inside ffmpeg.
        {{"-o", (dir / "a.gif").string(), "--fps", "1e-300"},
         "--fps \"1e-300\": expected a number in [0.1, 240]"},
        {{"-o", (dir / "a.gif").string(), "--param", "mesh=cube:sphere"}, "--mesh"},
        {{"-o", (dir / "a.gif").string(), "--param", "time=0:1"}, "animate's own --time"},
        {{"-o", (dir / "no" / "such" / "a.gif").string()}, "does not exist"},
    };
    for (const auto& [c, named] : cases) {
        std::vector<std::string> args = {"animate"};
        args.insert(args.end(), c.begin(), c.end());
        const auto r = runPhonglab(args);
        EXPECT_EQ(r.exitCode, 2) << c.back() << ": " << r.err;
        EXPECT_NE(r.err.find("phonglab animate: "), std::string::npos) << r.err;
        EXPECT_NE(r.err.find(named), std::string::npos) << r.err;
    }
    // A wide frame-number field is written whole.
    const auto wide = runPhonglab(
        {"animate", "--frames", "1", "--size", "8x8", "-o", (dir / "w%040d.png").string()});
    EXPECT_EQ(wide.exitCode, 0) << wide.err;
    EXPECT_TRUE(fs::exists(dir / ("w" + std::string(40, '0') + ".png")));
    fs::remove(dir / ("w" + std::string(40, '0') + ".png"));
    EXPECT_TRUE(fs::is_empty(dir));
}

TEST(AnimateCli, NoFfmpegIsAClearErrorAndAFailingOneLeavesNoFile) {
    const fs::path dir = test::freshTestFolder("animate-ffmpeg");
    const auto missing = runPhonglab({"animate", "-o", (dir / "a.mp4").string()},
                                     {"PATH=" + (dir / "empty").string()});
    EXPECT_EQ(missing.exitCode, 2) << missing.err;
    EXPECT_NE(missing.err.find("ffmpeg"), std::string::npos) << missing.err;
    EXPECT_NE(missing.err.find("%04d.png"), std::string::npos) << "offers the PNG sequence";

    // An ffmpeg that refuses at once: its own message comes through, exit 1, nothing left.
    const fs::path bin = dir / "bin";
    fs::create_directories(bin);
    std::ofstream(bin / "ffmpeg") << "#!/bin/sh\necho 'Unknown encoder libx264' >&2\nexit 1\n";
    fs::permissions(bin / "ffmpeg", fs::perms::owner_all);
    fs::create_directories(dir / "out");
    const auto failing = runPhonglab(
        {"animate", "--frames", "30", "--size", "320x240", "-o", (dir / "out" / "a.mp4").string()},
        {"PATH=" + bin.string() + ":/usr/bin:/bin"});
    EXPECT_EQ(failing.exitCode, 1) << failing.err;
    EXPECT_NE(failing.err.find("Unknown encoder libx264"), std::string::npos) << failing.err;
    EXPECT_TRUE(fs::is_empty(dir / "out"));
    // One that takes every frame and fails at the end; and one that "succeeds" writing nothing.
    std::ofstream(bin / "ffmpeg")
        << "#!/bin/sh\ncat >/dev/null\necho 'Conversion failed!' >&2\nexit 1\n";
    const auto late = runPhonglab(
        {"animate", "--frames", "3", "--size", "32x24", "-o", (dir / "out" / "b.gif").string()},
        {"PATH=" + bin.string() + ":/usr/bin:/bin"});
    EXPECT_EQ(late.exitCode, 1) << late.err;
    EXPECT_NE(late.err.find("Conversion failed!"), std::string::npos) << late.err;
    std::ofstream(bin / "ffmpeg") << "#!/bin/sh\ncat >/dev/null\nexit 0\n";
    const auto empty = runPhonglab(
        {"animate", "--frames", "3", "--size", "32x24", "-o", (dir / "out" / "c.gif").string()},
        {"PATH=" + bin.string() + ":/usr/bin:/bin"});
    EXPECT_EQ(empty.exitCode, 1) << empty.err;
    EXPECT_NE(empty.err.find("wrote nothing"), std::string::npos) << empty.err;
    EXPECT_TRUE(fs::is_empty(dir / "out"));
}

}  // namespace
}  // namespace phonglab
