// SPDX-License-Identifier: MIT
#include "render/ShaderSources.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace shadelab::render {
namespace {

struct EmbeddedFile {
    std::string_view fileName;
    std::string_view contents;
};

constexpr EmbeddedFile embeddedShaders[] = {
#include "EmbeddedShaders.inc"
};

class EmbeddedSources final : public ShaderSources {
public:
    std::string read(std::string_view fileName) const override {
        for (const EmbeddedFile& file : embeddedShaders) {
            if (file.fileName == fileName) {
                return std::string(file.contents);
            }
        }
        throw std::runtime_error("no built-in shader named " + std::string(fileName));
    }
    std::string label(std::string_view fileName) const override {
        return "shaders/" + std::string(fileName);
    }
};

class DirectorySources final : public ShaderSources {
public:
    explicit DirectorySources(std::filesystem::path directory) : directory_(std::move(directory)) {}
    std::string read(std::string_view fileName) const override {
        const std::filesystem::path path = directory_ / fileName;
        std::ifstream in(path, std::ios::binary);
        if (!in) {
            throw std::runtime_error(path.string() + ": cannot read the shader file");
        }
        std::ostringstream text;
        text << in.rdbuf();
        return text.str();
    }
    std::string label(std::string_view fileName) const override {
        return (directory_ / fileName).string();
    }

private:
    std::filesystem::path directory_;
};

} // namespace

std::unique_ptr<ShaderSources> embeddedShaderSources() {
    return std::make_unique<EmbeddedSources>();
}

std::unique_ptr<ShaderSources> directoryShaderSources(std::filesystem::path directory) {
    return std::make_unique<DirectorySources>(std::move(directory));
}

} // namespace shadelab::render
