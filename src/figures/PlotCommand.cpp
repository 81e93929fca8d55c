// SPDX-License-Identifier: MIT
// shadelab plot shininess [-o FILE] [--h 1,2,4,...]
// shadelab plot lobe --model M[,M2...] [material parameters] [--incidence DEG] [-o FILE]
// FILE ending in .svg gives SVG, .png gives PNG; anything else is an error before any work.

#include <cstdio>

#include "cli/SceneOptions.h"
#include "figures/CommandSupport.h"
#include "figures/FigureCommands.h"
#include "figures/Font.h"
#include "figures/LobePlot.h"
#include "figures/MaterialOptions.h"
#include "figures/Raster.h"
#include "figures/ShininessPlot.h"
#include "figures/SvgWriter.h"
#include "io/PngFile.h"
#include "lighting/Registry.h"

namespace shadelab::figures {
namespace {

const char* plotHelp =
    "usage: shadelab plot shininess [-o FILE] [--h 1,2,4,8,16,32,64,128]\n"
    "       shadelab plot lobe --model M[,M2...] [MATERIAL] [--incidence DEG] [-o FILE]\n"
    "\n"
    "shininess  cos(theta)^h over -90..90 degrees, one labelled curve per h (at most 10)\n"
    "lobe       a polar plot of c(L), the light reflected towards V, with L fixed at\n"
    "           --incidence degrees from N (default 45) and V swept over the plane of\n"
    "           incidence. Several models are overlaid on one scale; if any is anisotropic\n"
    "           (ward, ashikhmin-shirley) the tangent and the bitangent planes are both shown.\n"
    "\n"
    "  -o FILE          .svg writes SVG, .png writes PNG; default shininess.svg / lobe.svg\n"
    "  MATERIAL         scene-file parameters, defaults as in shadelab models:\n"
    "                   --rd C --rs C --h N --roughness N --f0 C --distribution beckmann|ggx\n"
    "                   --smoothness N --metalness N --transparency N --alphaX N --alphaY N\n"
    "                   --nu N --nv N   (C is a grey, 0.5, or a colour, 0.8,0.4,0.1)\n"
    "\n"
    "On an error it prints one line, exits non-zero, and writes no file.\n";

void writeDrawing(const Drawing& drawing, const std::string& file, FileFormat format,
                  const Font& font) {
    if (format == FileFormat::Svg) {
        io::writeFileAtomically(file, toSvg(drawing));
    } else {
        io::writePng(file, rasterise(drawing, font));
    }
}

int plotShininess(const std::vector<std::string>& args) {
    const std::string command = "plot shininess";
    struct Request {
        std::string output;
        FileFormat format = FileFormat::Svg;
        std::vector<double> exponents;
        bool help = false;
    };
    const Request request = checkArguments(command, [&] {
        const cli::Arguments parsed(command, args, {{"--output", "-o"}, {"--h", ""}}, 0);
        Request r{parsed.value("--output").value_or("shininess.svg"), FileFormat::Svg,
                  defaultExponents, parsed.wantsHelp()};
        if (r.help) {
            return r;
        }
        r.format = outputFormat(r.output, "-o", true);
        if (const auto text = parsed.value("--h")) {
            r.exponents.clear();
            for (const std::string& item : cli::splitList(*text, "--h")) {
                const double h = cli::parseNumber(item, "--h");
                if (h < 0.0) {
                    throw cli::UsageError("--h " + item +
                                          " is negative; shininess must be >= 0, e.g. --h 1,8,64");
                }
                r.exponents.push_back(h);
            }
            if (r.exponents.size() > maxCurves) {
                throw cli::UsageError("--h has " + std::to_string(r.exponents.size()) +
                                      " values; give at most " + std::to_string(maxCurves) +
                                      ", e.g. --h 1,4,16,64");
            }
        }
        return r;
    });
    if (request.help) {
        std::fputs(plotHelp, stdout);
        return 0;
    }
    const Font font;
    writeDrawing(shininessPlot(request.exponents), request.output, request.format, font);
    std::printf("shadelab: plotted cos^h for %zu exponents -> %s\n", request.exponents.size(),
                request.output.c_str());
    return 0;
}

int plotLobe(const std::vector<std::string>& args) {
    const std::string command = "plot lobe";
    struct Request {
        std::string output;
        FileFormat format = FileFormat::Svg;
        LobeRequest lobe;
        bool help = false;
    };
    const Request request = checkArguments(command, [&] {
        std::vector<cli::OptionSpec> options = materialOptions();
        options.push_back({"--output", "-o"});
        options.push_back({"--model", ""});
        options.push_back({"--incidence", ""});
        const cli::Arguments parsed(command, args, options, 0);
        Request r{
            parsed.value("--output").value_or("lobe.svg"), FileFormat::Svg, {}, parsed.wantsHelp()};
        if (r.help) {
            return r;
        }
        r.format = outputFormat(r.output, "-o", true);
        const auto models = parsed.value("--model");
        if (!models) {
            throw cli::UsageError("--model is required; name one or more lit models, e.g. "
                                  "--model phong,blinn,cook-torrance");
        }
        for (const std::string& name : cli::splitList(*models, "--model")) {
            const lighting::ModelId id = cli::parseModel(name, "--model");
            if (!lighting::model(id).usesLights) {
                throw cli::UsageError("--model " + name +
                                      " reflects no light (C = rd), so it has no lobe; choose a "
                                      "lit model, e.g. --model phong");
            }
            r.lobe.models.push_back(id);
        }
        if (r.lobe.models.size() > maxCurves) {
            throw cli::UsageError("--model names " + std::to_string(r.lobe.models.size()) +
                                  " models; overlay at most " + std::to_string(maxCurves));
        }
        if (const auto text = parsed.value("--incidence")) {
            const double degrees = cli::parseNumber(*text, "--incidence");
            if (degrees < 0.0 || degrees >= 90.0) {
                throw cli::UsageError("--incidence " + *text +
                                      " is out of range; the angle between N and L must be at "
                                      "least 0 and below 90 degrees, e.g. --incidence 45");
            }
            r.lobe.incidenceDegrees = degrees;
        }
        r.lobe.material = parseMaterialOptions(parsed);
        return r;
    });
    if (request.help) {
        std::fputs(plotHelp, stdout);
        return 0;
    }
    const Font font;
    writeDrawing(lobePlot(request.lobe, font), request.output, request.format, font);
    const std::size_t count = request.lobe.models.size();
    std::printf("shadelab: plotted the lobes of %zu model%s at %g degrees -> %s\n", count,
                count == 1 ? "" : "s", request.lobe.incidenceDegrees, request.output.c_str());
    return 0;
}

} // namespace

int plotCommand(const std::vector<std::string>& args) {
    if (args.empty()) {
        throw cli::UsageError("plot: say what to plot: shadelab plot shininess or shadelab plot "
                              "lobe --model phong (see shadelab plot --help)");
    }
    if (args[0] == "--help" || args[0] == "-h") {
        std::fputs(plotHelp, stdout);
        return 0;
    }
    const std::vector<std::string> rest(args.begin() + 1, args.end());
    if (args[0] == "shininess") {
        return plotShininess(rest);
    }
    if (args[0] == "lobe") {
        return plotLobe(rest);
    }
    const std::string guess = cli::nearest(args[0], {"shininess", "lobe"});
    throw cli::UsageError("plot: unknown plot '" + args[0] + "'; " +
                          (guess.empty() ? "" : "did you mean '" + guess + "'? ") +
                          "(shadelab plot shininess | lobe)");
}

} // namespace shadelab::figures
