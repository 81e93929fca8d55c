// SPDX-License-Identifier: MIT
// shadelab pitfalls [-o DIR] [--size WxH] [--samples N]
//
// Everything is rendered in memory first. Only then is DIR created (if it does not exist) and
// are the files written, each atomically. If a write fails, the files this run created are
// removed again, and DIR too if this run created it, so a failure leaves nothing behind.

#include <cstdio>
#include <filesystem>
#include <functional>

#include "figures/CommandSupport.h"
#include "figures/FigureCommands.h"
#include "figures/IndexHtml.h"
#include "figures/Pitfalls.h"
#include "io/PngFile.h"
#include "platform/HeadlessContext.h"

namespace shadelab::figures {
namespace {

const char* pitfallsHelp =
    "usage: shadelab pitfalls [-o DIR] [--size WxH] [--samples N]\n"
    "\n"
    "Renders the lecture's classic mistakes, each beside its fix, with the mistake really in\n"
    "place, and writes DIR/<letter>-<name>.png for (a)-(n) plus DIR/index.html:\n"
    "  (a) no depth test            (b) normals by the model matrix with w = 1\n"
    "  (c) (void*)3 attribute offset (d) specular without the facing guard\n"
    "  (e) a fixed aspect ratio     (f) degrees passed as radians\n"
    "  (g) Blinn-Phong with Phong's exponent\n"
    "  (h) shadow acne: no bias       (i) peter-panning: too much bias\n"
    "  (j) a 128^2 map beside 2048^2  (k) hard edges beside PCF\n"
    "  (l) the sun's map swimming without texel snapping\n"
    "  (m) texture filtering: nearest, trilinear, 16x anisotropic\n"
    "  (n) the sky's reflection weighed by rs alone: a default sphere goes white\n"
    "\n"
    "  -o DIR       output directory, created if missing; default: pitfalls\n"
    "  --size WxH   the size of each panel in pixels; default 300x210\n"
    "  --samples N  MSAA samples per pixel, 1 to 16; default 4\n"
    "\n"
    "On an error it prints one line, exits non-zero, and leaves no file behind.\n";

// Undoes a partly written output when a later write fails: the files this run created, then
// the directories it created (each only if empty, so nothing of anyone else's goes).
class OutputRollback {
public:
    explicit OutputRollback(std::filesystem::path dir) : dir_(std::move(dir)) {
        std::error_code ec;
        for (std::filesystem::path p = dir_; !p.empty() && !std::filesystem::exists(p, ec);
             p = p.parent_path()) {
            createdDirs_.push_back(p); // leaf first
            if (p == p.parent_path()) {
                break;
            }
        }
    }
    void prepare() {
        std::error_code ec;
        std::filesystem::create_directories(dir_, ec);
        if (ec) {
            throw io::IoError(dir_.string() + ": cannot create the directory: " + ec.message() +
                              "; choose another -o");
        }
    }
    void write(const std::string& name,
               const std::function<void(const std::filesystem::path&)>& write) {
        const std::filesystem::path file = dir_ / name;
        std::error_code ec;
        const bool existed = std::filesystem::exists(file, ec);
        write(file);
        if (!existed) {
            createdFiles_.push_back(file);
        }
    }
    void commit() { committed_ = true; }
    ~OutputRollback() {
        if (committed_) {
            return;
        }
        std::error_code ec;
        for (const auto& file : createdFiles_) {
            std::filesystem::remove(file, ec);
        }
        for (const auto& dir : createdDirs_) {
            std::filesystem::remove(dir, ec); // fails, harmlessly, unless empty
        }
    }
    OutputRollback(const OutputRollback&) = delete;
    OutputRollback& operator=(const OutputRollback&) = delete;

private:
    std::filesystem::path dir_;
    std::vector<std::filesystem::path> createdDirs_;
    std::vector<std::filesystem::path> createdFiles_;
    bool committed_ = false;
};

} // namespace

int pitfallsCommand(const std::vector<std::string>& args) {
    const std::string command = "pitfalls";
    struct Parsed {
        bool help = false;
        std::string dir = "pitfalls";
        scene::ImageSize panel = defaultPanelSize;
        int samples = 4;
    };
    const Parsed p = checkArguments(command, [&] {
        const cli::Arguments parsed(command, args,
                                    {{"--output", "-o"}, {"--size", ""}, {"--samples", ""}}, 0);
        Parsed r;
        r.help = parsed.wantsHelp();
        r.dir = parsed.value("--output").value_or(r.dir);
        if (const auto text = parsed.value("--size")) {
            r.panel = cli::parseSize(*text, "--size");
            if (r.panel.width < 64 || r.panel.height < 48 || r.panel.width > 4096 ||
                r.panel.height > 4096) {
                throw cli::UsageError("--size " + *text +
                                      " is out of range; panels must be 64x48 to 4096x4096, "
                                      "e.g. --size 300x210");
            }
        }
        r.samples = cli::parseSamples(parsed.value("--samples"), 4);
        std::error_code ec;
        if (r.dir.empty()) {
            throw cli::UsageError("-o needs a directory name, e.g. -o pitfalls");
        }
        if (std::filesystem::exists(r.dir, ec) && !std::filesystem::is_directory(r.dir, ec)) {
            throw cli::UsageError("-o '" + r.dir +
                                  "' is a file, not a directory; choose a directory, e.g. -o "
                                  "pitfalls");
        }
        return r;
    });
    if (p.help) {
        std::fputs(pitfallsHelp, stdout);
        return 0;
    }

    const Font font;
    platform::HeadlessContext context;
    render::Renderer renderer;
    const std::vector<PitfallFigure> figures = renderPitfalls(renderer, font, p.panel, p.samples);

    std::vector<IndexEntry> entries;
    for (const PitfallFigure& f : figures) {
        entries.push_back({f.slug + ".png", f.title, f.caption});
    }
    const std::string html =
        indexHtml("shadelab: the lecture's pitfalls, each mistake beside its fix", entries);

    OutputRollback output(p.dir);
    output.prepare();
    for (const PitfallFigure& f : figures) {
        output.write(f.slug + ".png",
                     [&](const std::filesystem::path& file) { io::writePng(file, f.figure); });
    }
    output.write("index.html",
                 [&](const std::filesystem::path& file) { io::writeFileAtomically(file, html); });
    output.commit();
    std::printf("shadelab: rendered %zu pitfalls on %s -> %s\n", figures.size(),
                context.info().renderer.c_str(),
                (std::filesystem::path(p.dir) / "index.html").lexically_normal().string().c_str());
    return 0;
}

} // namespace shadelab::figures
