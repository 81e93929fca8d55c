// SPDX-License-Identifier: MIT
// The one rule of "did you mean" (scene/Suggestions.h): a synonym, or the nearest word of the
// same key set if it is close, and nothing otherwise; and the size message of a huge texture.

#include <unistd.h>

#include <array>
#include <fstream>

#include <gtest/gtest.h>
#include <zlib.h>

#include "ErrorTestSupport.h"
#include "io/PngFile.h"
#include "scene/Suggestions.h"

namespace shadelab::scene {
namespace {

const std::string head = R"({"camera": {"eye": [0, 0, 5], "target": [0, 0, 0]},
)";

std::string withObject(const std::string& object) {
    return head + R"("objects": [)" + object + "]}";
}

std::string withLight(const std::string& light) {
    return head + R"("lights": [)" + light +
           R"(], "objects": [{"mesh": "sphere", "material": {}}]})";
}

TEST(SuggestionRule, ASpotlightIsASpot) {
    const std::string text = withLight(R"({"type": "spotlight", "position": [0, 1, 0]})");
    expectError(text, at(text, "\"spotlight\""), "lights[0].type",
                {"unknown light type 'spotlight'", "did you mean 'spot'?"});
}

TEST(SuggestionRule, RadiansAreWrittenInDegrees) {
    const std::string text = withObject(
        R"({"mesh": "sphere", "material": {}, "transform": [{"rotate": {"axis": [0, 1, 0], "radians": 1}}]})");
    expectError(text, at(text, "\"radians\""), "objects[0].transform[0].rotate.radians",
                {"unknown key", "did you mean 'degrees'?"});
}

TEST(SuggestionRule, AMaterialsColorIsRd) {
    const std::string text = withObject(R"({"mesh": "sphere", "material": {"color": [1, 0, 0]}})");
    expectError(text, at(text, "\"color\""), "objects[0].material.color",
                {"unknown key", "did you mean 'rd'?"});
}

TEST(SuggestionRule, ASlipInASynonymIsStillThatSynonym) {
    const std::string text = withObject(R"({"mesh": "sphere", "material": {"shinyness": 4}})");
    expectError(text, at(text, "\"shinyness\""), "objects[0].material.shinyness",
                {"did you mean 'h'?"});
}

TEST(SuggestionRule, NothingCloseGetsOnlyTheList) {
    const std::string text = withObject(R"({"mesh": "dodecahedron", "material": {}})");
    const std::string message = errorOf(text);
    EXPECT_NE(message.find("unknown mesh 'dodecahedron'"), std::string::npos) << message;
    EXPECT_NE(message.find("'sphere'"), std::string::npos) << message;
    EXPECT_EQ(message.find("did you mean"), std::string::npos) << message;
}

TEST(SuggestionRule, CloseMeansAtMostHalfEdited) {
    EXPECT_EQ(nearestWord("--frobnicate", {"--size", "--tonemap", "--exposure", "--output"}), "");
    EXPECT_EQ(nearestWord("--tonemao", {"--size", "--tonemap"}), "--tonemap");
    EXPECT_EQ(nearestWord("filmic", {"none", "reinhard", "aces"}), "");
    EXPECT_EQ(nearestWord("spehre", {"sphere", "plane"}), "sphere");
    // A synonym is used only where its meaning is in this key set.
    EXPECT_EQ(nearestWord("color", {"type", "position"}), "");
}

// A valid 1-bit paletted PNG of 20000x20000 (50 MB of zero rows, deflated to about 50 kB):
// stb_image refuses its header as too large to decode, which must not hide its size.
std::vector<std::uint8_t> hugePng(std::uint32_t side) {
    std::vector<std::uint8_t> png{0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    const auto put32 = [](std::vector<std::uint8_t>& out, std::uint32_t v) {
        for (int shift = 24; shift >= 0; shift -= 8) {
            out.push_back(static_cast<std::uint8_t>(v >> shift));
        }
    };
    const auto chunk = [&](const char* type, const std::vector<std::uint8_t>& data) {
        put32(png, static_cast<std::uint32_t>(data.size()));
        const std::size_t typeAt = png.size();
        png.insert(png.end(), type, type + 4);
        png.insert(png.end(), data.begin(), data.end());
        put32(png, static_cast<std::uint32_t>(
                       crc32(0, png.data() + typeAt, static_cast<uInt>(png.size() - typeAt))));
    };
    std::vector<std::uint8_t> ihdr;
    put32(ihdr, side);
    put32(ihdr, side);
    ihdr.insert(ihdr.end(), {1, 3, 0, 0, 0}); // 1 bit, paletted, deflate, no filter, no interlace
    chunk("IHDR", ihdr);
    chunk("PLTE", {0, 0, 0, 255, 255, 255});
    const std::vector<std::uint8_t> row(1 + (side + 7) / 8, 0); // filter byte 0, then zeros
    z_stream z{};
    deflateInit(&z, Z_BEST_COMPRESSION);
    std::vector<std::uint8_t> idat;
    std::array<std::uint8_t, 65536> out{};
    for (std::uint32_t y = 0; y <= side; ++y) {
        z.next_in = const_cast<Bytef*>(row.data());
        z.avail_in = y < side ? static_cast<uInt>(row.size()) : 0;
        const int flush = y < side ? Z_NO_FLUSH : Z_FINISH;
        do {
            z.next_out = out.data();
            z.avail_out = static_cast<uInt>(out.size());
            deflate(&z, flush);
            idat.insert(idat.end(), out.data(), out.data() + (out.size() - z.avail_out));
        } while (z.avail_out == 0);
    }
    deflateEnd(&z);
    chunk("IDAT", idat);
    chunk("IEND", {});
    return png;
}

// -- warnings: valid, but almost surely not what was meant ---------------------------------------

std::vector<std::string> warningsOf(const std::string& text,
                                    const std::filesystem::path& base = ".") {
    return parseScene(text, "t.json", base).loadWarnings;
}

TEST(LoadWarnings, ColoursWrittenAsBytesAreNamed) {
    const std::string text =
        head + R"("lights": [{"type": "point", "position": [0, 1, 0], "color": [255, 200, 100]}],
"objects": [{"mesh": "sphere", "material": {"rd": [200, 0, 0]}}]})";
    const std::vector<std::string> warnings = warningsOf(text);
    ASSERT_EQ(warnings.size(), 2u);
    EXPECT_EQ(warnings[0].rfind("t.json:" + at(text, "[255") +
                                    ": lights[0].color: color looks "
                                    "like 0–255; colours are linear 0–1",
                                0),
              0u)
        << warnings[0];
    EXPECT_NE(warnings[0].find("e.g. [1, 0.784, 0.392]"), std::string::npos) << warnings[0];
    EXPECT_EQ(warnings[1].rfind("t.json:" + at(text, "[200") +
                                    ": objects[0].material.rd: rd looks like 0–255",
                                0),
              0u)
        << warnings[1];
}

TEST(LoadWarnings, OrdinaryColoursAndIntensitiesAreNot) {
    const std::string text =
        head + R"("lights": [{"type": "point", "position": [0, 1, 0], "color": 3},
  {"type": "point", "position": [0, 2, 0], "color": [1.2, 1, 0.45]}],
"objects": [{"mesh": "sphere", "material": {"rd": [1, 0, 0], "rs": 0.5}}]})";
    EXPECT_EQ(warningsOf(text), std::vector<std::string>{});
}

TEST(LoadWarnings, ADomeThatIsNotTwoToOne) {
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("shadelab-dome-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    io::writePng(dir / "square.png", io::Image(4, 4));
    io::writePng(dir / "wide.png", io::Image(8, 4));
    const auto dome = [](const std::string& file) {
        return head + R"("sky": {"dome": {"file": ")" + file +
               R"("}}, "objects": [{"mesh": "sphere", "material": {}}]})";
    };
    const std::vector<std::string> square = warningsOf(dome("square.png"), dir);
    ASSERT_EQ(square.size(), 1u);
    EXPECT_NE(square[0].find("sky.dome.file: dome image square.png is 4x4, not 2:1"),
              std::string::npos)
        << square[0];
    EXPECT_EQ(warningsOf(dome("wide.png"), dir), std::vector<std::string>{});
    std::filesystem::remove_all(dir);
}

TEST(TextureSize, AHugeValidPngIsNamedByItsSize) {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                      ("shadelab-huge-png-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const std::vector<std::uint8_t> bytes = hugePng(20000);
    std::ofstream(dir / "huge.png", std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()),
               static_cast<std::streamsize>(bytes.size()));
    const std::string text =
        withObject(R"({"mesh": "sphere", "material": {"texture": {"file": "huge.png"}}})");
    expectError(text, at(text, "\"huge.png\""), "objects[0].material.texture.file",
                {"is 20000x20000, more than 8192 pixels on a side; scale it down"}, dir);
    std::filesystem::remove_all(dir);
}

} // namespace
} // namespace shadelab::scene
