// SPDX-License-Identifier: MIT
#include "ViewerTestSupport.h"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <vector>

#include <dlfcn.h>
#include <sys/wait.h>

#include "scene/SceneLoader.h"

namespace shadelab::testing {

namespace {
// An X server resets when its last client disconnects, and a connection attempted during that
// reset fails ("Failed to open display"). Each Viewer's glfwTerminate closes its connection,
// so the tests keep one more open for the life of the process and the server never resets
// between them. libX11 is loaded at run time (GLFW needs it anyway), so the tests need no X11
// headers; where it cannot be opened, the Window's own error fails the test loudly.
void keepTheDisplayAwake() {
    static const bool once = [] {
        void* x11 = dlopen("libX11.so.6", RTLD_NOW | RTLD_GLOBAL);
        if (x11 != nullptr) {
            using OpenDisplay = void* (*)(const char*);
            if (auto open = reinterpret_cast<OpenDisplay>(dlsym(x11, "XOpenDisplay"))) {
                (void)open(nullptr); // never closed: the process's exit closes it
            }
        }
        return true;
    }();
    (void)once;
}
} // namespace

std::unique_ptr<viewer::Viewer> openViewer(const std::string& sceneName,
                                           viewer::ViewerOptions options) {
    keepTheDisplayAwake();
    if (options.windowSize == scene::ImageSize{}) {
        options.windowSize = smallSize;
    }
    return std::make_unique<viewer::Viewer>(std::move(options), scene::loadScene(sceneName));
}

std::filesystem::path scratchDirectory(const std::string& name) {
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("shadelab-viewer-tests-" + name);
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

void writeText(const std::filesystem::path& file, const std::string& text) {
    std::ofstream(file, std::ios::binary) << text;
}

namespace {
bool lit(const io::Image& image, int x, int y) {
    const io::Rgba p = image.at(x, y);
    return std::max({p.r, p.g, p.b}) > 4; // ambient-only sides are ~10/255, the background 0
}
} // namespace

Blob blobFrom(const io::Image& image, int x, int y, int dx, int dy) {
    while (x >= 0 && y >= 0 && x < image.width() && y < image.height() && !lit(image, x, y)) {
        x += dx;
        y += dy;
    }
    if (x < 0 || y < 0 || x >= image.width() || y >= image.height()) {
        return {};
    }
    std::vector<char> seen(static_cast<std::size_t>(image.width() * image.height()), 0);
    std::vector<std::pair<int, int>> stack{{x, y}};
    int minX = x, maxX = x, minY = y, maxY = y;
    double n = 0.0, sx = 0.0, sy = 0.0, sxx = 0.0, syy = 0.0;
    while (!stack.empty()) {
        const auto [px, py] = stack.back();
        stack.pop_back();
        if (px < 0 || py < 0 || px >= image.width() || py >= image.height()) {
            continue;
        }
        char& s = seen[static_cast<std::size_t>(py * image.width() + px)];
        if (s || !lit(image, px, py)) {
            continue;
        }
        s = 1;
        n += 1.0;
        sx += px;
        sy += py;
        sxx += static_cast<double>(px) * px;
        syy += static_cast<double>(py) * py;
        minX = std::min(minX, px);
        maxX = std::max(maxX, px);
        minY = std::min(minY, py);
        maxY = std::max(maxY, py);
        stack.insert(stack.end(), {{px + 1, py}, {px - 1, py}, {px, py + 1}, {px, py - 1}});
    }
    const double meanX = sx / n, meanY = sy / n;
    return {maxX - minX + 1, maxY - minY + 1, sxx / n - meanX * meanX, syy / n - meanY * meanY};
}

void frames(viewer::Viewer& viewer, int count) {
    for (int i = 0; i < count; ++i) {
        viewer.frame();
    }
}

std::size_t countDifferent(const io::Image& a, const io::Image& b, int tolerance) {
    std::size_t count = 0;
    for (int y = 0; y < a.height(); ++y) {
        for (int x = 0; x < a.width(); ++x) {
            const io::Rgba p = a.at(x, y), q = b.at(x, y);
            if (std::abs(p.r - q.r) > tolerance || std::abs(p.g - q.g) > tolerance ||
                std::abs(p.b - q.b) > tolerance) {
                ++count;
            }
        }
    }
    return count;
}

namespace {
std::string slurp(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}
} // namespace

ProcessResult runShadelab(const std::string& args, const std::string& environment) {
    const std::filesystem::path dir = std::filesystem::temp_directory_path();
    const std::filesystem::path out = dir / "shadelab-viewer-tests.out";
    const std::filesystem::path err = dir / "shadelab-viewer-tests.err";
    const std::string command = environment + " '" SHADELAB_BINARY "' " + args + " >'" +
                                out.string() + "' 2>'" + err.string() + "'";
    const int status = std::system(command.c_str());
    ProcessResult result;
    result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    result.out = slurp(out);
    result.err = slurp(err);
    return result;
}

} // namespace shadelab::testing
