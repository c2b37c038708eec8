// `phonglab animate`: exercise 1 as a film. The scene at evenly spaced times (light 0 on its
// path), and any --param ramped over the film, rendered in one GL context into an MP4 or a GIF
// (through ffmpeg) or a numbered PNG sequence.
#include <sys/statvfs.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <memory>
#include <regex>
#include <system_error>

#include "cli/commands.h"
#include "cli/ffmpeg_pipe.h"
#include "cli/output_file.h"
#include "cli/progress_bar.h"
#include "cli/scene_flags.h"
#include "gl/gl_error.h"
#include "image/atomic_file.h"
#include "image/file_series.h"
#include "image/png_io.h"
#include "platform/headless_context.h"
#include "render/render_image.h"
#include "scene/param_axis.h"
#include "scene/usage_error.h"
#include "scene/value_parsing.h"

namespace phonglab {

namespace {
struct AnimateArgs {
    std::string output;
    std::string time = "0:12.566";  // 4 pi: one lap of exercise 1's path
    int frames = 120;
    double fps = 30.0;
    std::vector<std::string> params;
    RenderPath path = RenderPath::Instanced;
    std::string custom;  // --custom, empty when not given
    SceneArgs scene;
};

enum class OutputKind { Mp4, Gif, PngSequence };

OutputKind outputKind(const std::string& output) {
    const auto ext = std::filesystem::path(output).extension().string();
    if (ext == ".mp4") return OutputKind::Mp4;
    if (ext == ".gif") return OutputKind::Gif;
    if (ext == ".png") {
        // One whole-number field, %d or %0Nd, and no other conversion.
        static const std::regex pattern(R"(^([^%]|%%)*%(0[1-9][0-9]?)?d([^%]|%%)*$)");
        if (std::regex_match(output, pattern)) {
            if (std::filesystem::path(output).parent_path().string().find('%') !=
                std::string::npos) {
                throw UsageError("-o", output,
                                 "the frame number in the file's name, not its folder's "
                                 "(frames/%04d.png)");
            }
            return OutputKind::PngSequence;
        }
        throw UsageError("-o", output,
                         "a PNG sequence's name with its frame number as %d or %04d "
                         "(frames/%04d.png)");
    }
    throw UsageError("-o", output, "FILM.mp4, FILM.gif or a PNG sequence such as frames/%04d.png");
}

std::string frameName(const std::string& pattern, int i) {
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wformat-nonliteral"
    // Sized by a first call: a wide field (%099d) is longer than the pattern.
    const int n = std::snprintf(nullptr, 0, pattern.c_str(), i);
    std::vector<char> buffer(static_cast<std::size_t>(std::max(n, 0)) + 1);
    std::snprintf(buffer.data(), buffer.size(), pattern.c_str(), i);
#pragma GCC diagnostic pop
    return buffer.data();
}

// The frame's time: A and B exactly at the ends, so that the first and last frames are
// `render --time A` and `render --time B`.
double frameTime(double a, double b, int i, int frames) {
    if (frames == 1 || i == 0) return a;
    if (i == frames - 1) return b;
    return a + (b - a) * static_cast<double>(i) / static_cast<double>(frames - 1);
}

// A film as a PNG sequence: its frames staged beside their names and renamed into place only
// when every one is written, so that a film replaces the one before it whole or not at all; on
// failure or a signal the staged frames and the folders made for them are removed.
class PngSequence {
  public:
    PngSequence(const std::string& pattern, int frames) : pattern_(pattern), frames_(frames) {
        const auto folder = std::filesystem::path(pattern).parent_path();
        try {
            made_ = std::make_unique<MadeFolders>(folder);
        } catch (const std::system_error& e) {
            throw UsageError("-o", pattern,
                             "a name in a folder that can be made (" + std::string(e.what()) + ")");
        }
        for (int i = 0; i < frames; ++i) {
            // Each frame's name: a frame that is a folder or read-only would stop the film at
            // its rename, after the others had replaced theirs.
            const std::string why = whyOutputFolderUnusable(frameName(pattern, i));
            if (!why.empty())
                throw UsageError("-o", pattern, "a name phonglab can write (" + why + ")");
        }
        series_ = std::make_unique<FileSeries>(folder);
    }
    void write(int i, const Image& img) { series_->write(frameName(pattern_, i), encodePng(img)); }
    // Puts the frames in place; the frames of an earlier, longer film that follow them (the
    // same name, numbers from `frames` on without a gap) are removed, so that the folder holds
    // this film only. Returns how many were.
    int commit() {
        std::vector<std::string> names;
        for (int i = 0; i < frames_; ++i) names.push_back(frameName(pattern_, i));
        series_->commit(names);
        made_->keep();
        int removed = 0;
        std::error_code ec;
        for (int i = frames_; std::filesystem::is_regular_file(frameName(pattern_, i), ec); ++i) {
            if (!std::filesystem::remove(frameName(pattern_, i), ec)) break;
            ++removed;
        }
        return removed;
    }

  private:
    std::string pattern_;
    int frames_;
    std::unique_ptr<MadeFolders> made_;  // before series_: the staging folder goes first
    std::unique_ptr<FileSeries> series_;
};

int runAnimate(const AnimateArgs& args) {
    const OutputKind kind = outputKind(args.output);
    const auto colon = args.time.find(':');
    const auto a =
        colon == std::string::npos ? std::nullopt : parseFinite(args.time.substr(0, colon));
    const auto b =
        colon == std::string::npos ? std::nullopt : parseFinite(args.time.substr(colon + 1));
    if (!a || !b)
        throw UsageError("--time", args.time,
                         "A:B, the first and last frames' times in seconds (0:12.566)");
    Scene base = buildScene(args.scene);
    framePathUnlessCameraGiven(base, args.scene, true);  // the light moves: keep it in view
    useCustomModel(base, args.scene, args.custom);
    ShaderLibrary shaders = shaderLibraryWith(args.custom);
    for (const std::string& end : {args.time.substr(0, colon), args.time.substr(colon + 1)}) {
        if (const auto v = parseFinite(end); !v || std::abs(*v) > 1.0e7) {
            throw UsageError("--time", args.time,
                             "A:B with each a number of seconds in [-1e+07, 1e+07]");
        }
    }
    std::vector<ParamRamp> ramps;
    for (const std::string& p : args.params) {
        if (p.rfind("time=", 0) == 0 || p.rfind("--time=", 0) == 0) {
            throw UsageError("--param " + p + ": the time is animate's own --time A:B");
        }
        ramps.push_back(parseParamRamp(p, base));
    }
    if (kind == OutputKind::Mp4 && (base.width % 2 != 0 || base.height % 2 != 0)) {
        throw UsageError("--size", std::to_string(base.width) + "x" + std::to_string(base.height),
                         "even sides for an MP4 (H.264 in yuv420p halves the colour resolution)");
    }
    if (kind != OutputKind::PngSequence && !ffmpegFound()) {
        throw UsageError("-o " + args.output +
                         ": an MP4 or GIF is encoded by the ffmpeg program, which is not on the "
                         "PATH (install Debian's ffmpeg), or write a PNG sequence: -o "
                         "frames/%04d.png");
    }

    // A frame's scene: the ramps at its place in the film, light 0 at its time. Made again when
    // the frame is drawn (a film of a big scene would otherwise hold every frame's copy).
    auto frameScene = [&](int i) {
        const double t = args.frames == 1 ? 0.0 : static_cast<double>(i) / (args.frames - 1);
        Scene s = base;
        for (const ParamRamp& r : ramps) s = withParam(s, r.flag, r.textAt(t));
        s.time = frameTime(*a, *b, i, args.frames);
        // The Materials chapter's light colour runs on the film's clock too, unless ramped.
        const bool colourRamped = std::any_of(ramps.begin(), ramps.end(), [](const ParamRamp& r) {
            return r.flag == "--color-time";
        });
        if (s.lightColorAnimation && !colourRamped) s.colorTime = static_cast<float>(*s.time);
        validateScene(s);
        return s;
    };
    MeshLibrary meshes;
    loadSceneInputs(meshes, frameScene(0));  // no ramp changes a mesh
    // Every frame's scene is checked before the first is drawn: a value its flag refuses in the
    // middle of the film (a scale ramped through zero) is a usage error with nothing written.
    for (int i = 1; i < args.frames; ++i) (void)frameScene(i);

    std::unique_ptr<AtomicFileWriter> filmFile;
    std::unique_ptr<FfmpegPipe> encoder;
    std::unique_ptr<PngSequence> sequence;
    if (kind == OutputKind::PngSequence) {
        sequence = std::make_unique<PngSequence>(args.output, args.frames);
    } else {
        const std::string why = whyOutputFolderUnusable(args.output);
        if (!why.empty())
            throw UsageError("-o", args.output, "a file phonglab can write (" + why + ")");
        removeStalePartialFiles(args.output);
        filmFile = std::make_unique<AtomicFileWriter>(args.output, TemporaryLifetime::WholeRun);
        encoder = std::make_unique<FfmpegPipe>(
            filmFile->fd(), args.output,
            kind == OutputKind::Mp4 ? FilmFormat::Mp4 : FilmFormat::Gif, base.width, base.height,
            args.fps);
    }

    HeadlessContext context;
    RendererOptions options;
    options.path = args.path;
    SceneRenderer renderer(std::move(shaders), options, meshes.source());
    // The learner's program, if any: its `time` uniform is each frame's time.
    const std::optional<LearnerProgram> learner = learnerProgramFor(base, renderer.shaders().es());
    const DrawDescription draw =
        learner ? DrawDescription{}.withProgram(*learner) : DrawDescription{};
    {
        ProgressBar progress(args.frames, "frames");
        for (int i = 0; i < args.frames; ++i) {
            const Image img = renderImage(renderer, frameScene(i), draw);
            if (sequence) {
                sequence->write(i, img);
            } else {
                encoder->frame(img);
            }
            progress.update(i + 1);
        }
    }
    int oldFramesRemoved = 0;
    if (sequence) {
        oldFramesRemoved = sequence->commit();
    } else {
        encoder->finish();
        // An ffmpeg that exits 0 having written nothing is a failure, not an empty film.
        std::error_code ec;
        if (std::filesystem::file_size(filmFile->temporaryPath(), ec) == 0 || ec) {
            // An ffmpeg whose writes failed on a full disk can still exit 0: the disk says why.
            struct statvfs disk {};
            const bool full = ::fstatvfs(filmFile->fd(), &disk) == 0 && disk.f_bavail == 0;
            throw std::runtime_error("ffmpeg wrote nothing to " + args.output +
                                     (full ? ": " + std::string(std::strerror(ENOSPC)) : ""));
        }
        filmFile->commit();
    }
    std::cout << "phonglab: wrote "
              << std::filesystem::absolute(args.output).lexically_normal().string() << " ("
              << args.frames << " frames of " << base.width << "x" << base.height << ", time "
              << args.time << " s, " << args.fps << " frames a second; " << gl::rendererString()
              << ")\n";
    if (oldFramesRemoved > 0) {
        std::cout << "phonglab: removed the " << oldFramesRemoved << " frames after frame "
                  << args.frames - 1 << " left by an earlier, longer film of that name\n";
    }
    return 0;
}
}  // namespace

CommandRunner addAnimateCommand(CLI::App& app) {
    auto args = std::make_shared<AnimateArgs>();
    CLI::App* cmd = app.add_subcommand(
        "animate",
        "Render the scene over time (exercise 1: light 0 on its path) into an MP4 or GIF "
        "(through ffmpeg) or a numbered PNG sequence");
    cmd->add_option(
           "-o,--output", args->output,
           "FILM.mp4, FILM.gif, or a PNG sequence with the frame number as %d or %04d "
           "(frames/%04d.png; the folder is made if needed). A sequence replaces the film of that "
           "name whole, later frames of a longer one included, or, on failure, not at all")
        ->required()
        ->type_name("OUTPUT");
    cmd->add_option("--time", args->time,
                    "the first and last frames' times in seconds on exercise 1's path (default "
                    "0:12.566, one lap)")
        ->type_name("A:B");
    addWholeNumberOption(*cmd, "--frames", args->frames, 1, 100000,
                         "how many frames, evenly spaced over --time, both ends included "
                         "(default 120)");
    // From a frame every 10 s: ffmpeg takes the rate as a fraction, and 1e-300 passed a looser
    // check only to fail inside ffmpeg.
    addNumberOption(*cmd, "--fps", args->fps, 0.1, 240.0, "F",
                    "frames a second of an MP4 or GIF (default 30)");
    cmd->add_option("--param", args->params,
                    "NAME=A:B: a scene flag without its dashes that goes from A to B over the "
                    "film (shininess=2:256, light-color=1,1,1:1,0.2,0.2); repeatable")
        ->type_name("NAME=A:B")
        ->allow_extra_args(false)
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
    addRenderPathOption(*cmd, args->path);
    addCustomOption(*cmd, args->custom);
    addLearnerOptions(*cmd, args->scene);
    addSceneFlags(*cmd, args->scene, {"--time"});
    cmd->footer(
        "Exit status: 0 written, 1 failure at run time (no GL, ffmpeg failed), 2 bad usage.");
    return [args] { return runAnimate(*args); };
}

}  // namespace phonglab
