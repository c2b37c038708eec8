// `phonglab animate`: frame counts, the ends equal to `render --time`, ramps, the encoders
// through ffmpeg, and errors that leave nothing behind.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <thread>

#include <gtest/gtest.h>

#include "image/image_compare.h"
#include "image/png_io.h"
#include "support/run_process.h"
#include "support/small_disk.h"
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

// The Materials chapter's light colour runs on the film's clock: each frame is render's image
// at its time for both the path and the colour.
TEST(AnimateCli, TheLightColourAnimationRunsOnTheFilmsClock) {
    const fs::path dir = test::freshTestFolder("animate-colour");
    const auto r = runPhonglab({"animate", "--scene", "demo:materials", "--time", "0.5:2.5",
                                "--frames", "3", "--size", "80x60", "--camera", "-1.2,-0.8,3.4",
                                "-o", (dir / "%d.png").string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const std::vector<std::string> at = {"--scene", "demo:materials", "--size",
                                         "80x60",   "--camera",       "-1.2,-0.8,3.4"};
    auto renderAt = [&](const std::string& name, const std::string& t) {
        std::vector<std::string> flags = at;
        flags.insert(flags.end(), {"--time", t, "--color-time", t});
        return rendered(dir, name, flags);
    };
    EXPECT_EQ(readPng(dir / "0.png"), renderAt("a.png", "0.5"));
    EXPECT_EQ(readPng(dir / "2.png"), renderAt("c.png", "2.5"));
    // Not the colour of one time throughout.
    std::vector<std::string> still = at;
    still.insert(still.end(), {"--time", "2.5", "--color-time", "0.5"});
    EXPECT_NE(readPng(dir / "2.png"), rendered(dir, "d.png", still));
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

// Every file under `dir` and its bytes, hidden ones included: a film's folder before and after.
std::map<std::string, std::string> contentsOf(const fs::path& dir) {
    std::map<std::string, std::string> files;
    for (const auto& e : fs::recursive_directory_iterator(dir)) {
        std::ifstream in(e.path(), std::ios::binary);
        files[fs::relative(e.path(), dir).string()] =
            e.is_regular_file() ? std::string(std::istreambuf_iterator<char>(in), {}) : "<folder>";
    }
    return files;
}

// A film of five frames in fr/, then a second whose scale ramps through zero at frame 2: the
// ramp's middle is refused before any frame is written, and the first film stays whole. (The
// frames were written as they were drawn, and the failure deleted 0000 and 0001, which the new
// film had already overwritten, leaving 0002-0004 of the old.)
TEST(AnimateCli, ABadValueMidFilmLeavesTheOldFilmWhole) {
    const fs::path dir = test::freshTestFolder("animate-keep-old");
    const std::string pattern = (dir / "fr" / "%04d.png").string();
    const auto first = runPhonglab({"animate", "--frames", "5", "--size", "40x30", "-o", pattern});
    ASSERT_EQ(first.exitCode, 0) << first.err;
    const auto before = contentsOf(dir);
    ASSERT_EQ(before.size(), 6u);  // the folder and five frames
    const auto bad = runPhonglab({"animate", "--frames", "5", "--size", "40x30", "--time", "1:2",
                                  "--param", "scale=-1,1,1:1,1,1", "-o", pattern});
    EXPECT_EQ(bad.exitCode, 2) << bad.err;
    EXPECT_NE(bad.err.find("--scale"), std::string::npos) << bad.err;
    EXPECT_EQ(contentsOf(dir), before) << "the old film was changed";
}

// A shorter film replaces a longer one whole: its frames, and none of the old one's after them
// (a folder mixing two films would play as one).
TEST(AnimateCli, AShorterFilmReplacesALongerOneWhole) {
    const fs::path dir = test::freshTestFolder("animate-shorter");
    const std::string pattern = (dir / "%d.png").string();
    ASSERT_EQ(runPhonglab({"animate", "--frames", "5", "--size", "40x30", "-o", pattern}).exitCode,
              0);
    std::ofstream(dir / "notes.txt") << "mine";
    const auto second = runPhonglab(
        {"animate", "--frames", "2", "--size", "40x30", "--time", "2:3", "-o", pattern});
    ASSERT_EQ(second.exitCode, 0) << second.err;
    EXPECT_NE(second.out.find("removed the 3 frames after frame 1"), std::string::npos)
        << second.out;
    std::vector<std::string> names;
    for (const auto& [name, bytes] : contentsOf(dir)) names.push_back(name);
    EXPECT_EQ(names, (std::vector<std::string>{"0.png", "1.png", "notes.txt"}));
    const Image last = rendered(dir, "last.png", {"--size", "40x30", "--time", "3"});
    EXPECT_EQ(compareImages(readPng(dir / "1.png"), last).maxDiff, 0);
}

// A film stopped by SIGINT, SIGTERM, SIGHUP or SIGQUIT leaves no frame, no staging folder and
// none of the folders it made (it had left 384-573 frames and the folder).
TEST(AnimateCli, ASignalledSequenceLeavesNothing) {
    for (const int sig : {SIGINT, SIGTERM, SIGHUP, SIGQUIT}) {
        const fs::path dir = test::freshTestFolder("animate-signal-" + std::to_string(sig));
        const std::string pattern = (dir / "made" / "here" / "%04d.png").string();
        const pid_t pid = fork();
        if (pid == 0) {
            freopen("/dev/null", "w", stdout);
            freopen("/dev/null", "w", stderr);
            for (int s : {SIGINT, SIGQUIT}) signal(s, SIG_DFL);  // as an interactive shell gives
            execl(PHONGLAB_BINARY, PHONGLAB_BINARY, "animate", "--frames", "5000", "--size",
                  "200x150", "-o", pattern.c_str(), static_cast<char*>(nullptr));
            _exit(127);
        }
        // Signalled once frames are being written: the staging folder holds some.
        bool writing = false;
        for (int i = 0; i < 600 && !writing; ++i) {
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
            std::error_code ec;
            if (fs::exists(dir / "made" / "here", ec)) {
                for (const auto& e : fs::recursive_directory_iterator(dir / "made" / "here", ec)) {
                    if (e.is_regular_file(ec)) writing = true;
                }
            }
        }
        kill(pid, sig);
        int status = 0;
        waitpid(pid, &status, 0);
        EXPECT_TRUE(writing) << "no frame was ever written";
        EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == sig) << "signal " << sig;
        EXPECT_EQ(test::filesIn(dir), 0u) << "signal " << sig << " left something in " << dir;
    }
}

// A failure at run time (here the file size limit, at the first frame) removes every folder the
// film made, not only the innermost (it had left a/ and a/b/).
TEST(AnimateCli, AFailingSequenceRemovesTheFoldersItMade) {
    const fs::path dir = test::freshTestFolder("animate-made-folders");
    const auto r = test::runProcess(
        "/bin/sh", {"-c", "ulimit -f 2 && exec \"$0\" animate --frames 3 --size 400x300 -o \"$1\"",
                    PHONGLAB_BINARY, (dir / "a" / "b" / "c" / "%d.png").string()});
    EXPECT_EQ(r.exitCode, 1) << r.err;
    EXPECT_NE(r.err.find("File too large"), std::string::npos) << r.err;
    EXPECT_EQ(test::filesIn(dir), 0u);
}

// An MP4 or GIF is streamed into a temporary for the whole run, named as partial and by its
// writer's process: SIGKILL (which nothing can catch) leaves it, and the next film into that
// folder removes it. A partial file of a writer still running is left alone.
TEST(AnimateCli, AKilledFilmsPartialFileIsNamedAndRemovedByTheNextRun) {
    const fs::path dir = test::freshTestFolder("animate-partial");
    const pid_t pid = fork();
    if (pid == 0) {
        freopen("/dev/null", "w", stdout);
        freopen("/dev/null", "w", stderr);
        execl(PHONGLAB_BINARY, PHONGLAB_BINARY, "animate", "--frames", "5000", "--size", "64x48",
              "-o", (dir / "a.gif").c_str(), static_cast<char*>(nullptr));
        _exit(127);
    }
    std::vector<std::string> names;
    for (int i = 0; i < 600 && names.empty(); ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        for (const auto& e : fs::directory_iterator(dir)) {
            if (e.path().filename().string().rfind(".phonglab-partial-", 0) == 0) {
                names.push_back(e.path().filename().string());
            }
        }
    }
    kill(pid, SIGKILL);
    waitpid(pid, nullptr, 0);
    ASSERT_EQ(names.size(), 1u) << "no partial file appeared";
    EXPECT_EQ(names[0].rfind(".phonglab-partial-" + std::to_string(pid) + "-", 0), 0u) << names[0];
    EXPECT_TRUE(fs::exists(dir / names[0]));
    // A running writer's partial file: this test process's own pid, alive.
    const std::string live = ".phonglab-partial-" + std::to_string(getpid()) + "-abcdef";
    std::ofstream(dir / live) << "still being written";
    const auto next = runPhonglab(
        {"animate", "--frames", "2", "--size", "32x24", "-o", (dir / "b.gif").string()});
    ASSERT_EQ(next.exitCode, 0) << next.err;
    EXPECT_FALSE(fs::exists(dir / names[0])) << "the dead writer's partial file stayed";
    EXPECT_TRUE(fs::exists(dir / live)) << "a running writer's partial file was removed";
}

// A film onto a full disk (a 16 KiB tmpfs): ffmpeg's reason (ENOSPC) comes through, exit 1,
// nothing left. A GIF's failed trailer had been an exit 0 and a cut-off film put in place.
TEST(AnimateCli, AFilmOntoAFullDiskSaysSoAndLeavesNothing) {
    const fs::path dir = test::freshTestFolder("animate-full-disk");
    test::SmallDisk disk(dir, "16k");
    if (!disk.mounted()) GTEST_SKIP() << "cannot mount a small tmpfs: " << disk.why();
    for (const char* name : {"a.gif", "a.mp4"}) {
        // The cube close up (not the whole path's view, mostly background): a film well over
        // the disk's 16 KiB.
        const auto r = runPhonglab({"animate", "--frames", "30", "--size", "400x300", "--camera",
                                    "-1.2,-0.8,3.4", "-o", (dir / name).string()});
        EXPECT_EQ(r.exitCode, 1) << name << ": " << r.err;
        EXPECT_NE(r.err.find("No space left on device"), std::string::npos) << r.err;
        EXPECT_EQ(r.err.find("/dev/fd/"), std::string::npos) << "ffmpeg's name for it: " << r.err;
        EXPECT_EQ(test::filesIn(dir), 0u) << name;
    }
}

}  // namespace
}  // namespace phonglab
