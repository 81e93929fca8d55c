// SPDX-License-Identifier: MIT
#include "HostileSupport.h"

#include <unistd.h>

#include <fstream>
#include <initializer_list>

#include <gtest/gtest.h>

#include "scene/SceneLoader.h"

namespace shadelab::hostile {

ScratchDir::ScratchDir() {
    std::string pattern = (std::filesystem::temp_directory_path() / "shadelab-hostile-XXXXXX");
    if (::mkdtemp(pattern.data()) == nullptr) {
        throw std::runtime_error("cannot make a scratch directory");
    }
    dir_ = pattern;
}

ScratchDir::~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
}

std::filesystem::path ScratchDir::write(const std::string& name,
                                        const std::string& contents) const {
    const std::filesystem::path file = dir_ / name;
    std::ofstream(file, std::ios::binary) << contents;
    return file;
}

std::string sceneWith(const std::string& objects, const std::string& extra,
                      const std::string& camera) {
    return "{\"camera\": " + camera + ",\n" + extra + (extra.empty() ? "" : ",\n") +
           "\"objects\": " + objects + "}\n";
}

std::string loadError(const std::string& text, const std::filesystem::path& base) {
    try {
        scene::parseScene(text, "bad.json", base);
    } catch (const scene::SceneError& error) {
        return error.what();
    }
    ADD_FAILURE() << "the scene loaded, but an error was expected";
    return "";
}

void expectMessage(const std::string& message, const std::string& prefix,
                   std::initializer_list<std::string> fragments) {
    EXPECT_EQ(message.substr(0, prefix.size()), prefix) << message.substr(0, 500);
    for (const std::string& fragment : fragments) {
        EXPECT_NE(message.find(fragment), std::string::npos)
            << "missing '" << fragment << "' in: " << message.substr(0, 500);
    }
    for (const char c : message) {
        const auto u = static_cast<unsigned char>(c);
        ASSERT_FALSE(u < 0x20 || u == 0x7F) << "a raw control character in: " << message;
    }
    EXPECT_LT(message.size(), 2000u) << "a one-line message, not an echo of the input";
}

} // namespace shadelab::hostile
