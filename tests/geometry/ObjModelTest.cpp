// SPDX-License-Identifier: MIT
// OBJ models as their authors made them (issue 21, point 2), in the geometry layer: the parts
// that `o`/`g` and `usemtl` make, the material libraries an OBJ names (recorded, never opened
// by the parser), the MTL reader, and readFileInside's confinement to the model's folder.

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "geometry/MtlText.h"
#include "geometry/ObjModel.h"
#include "geometry/ObjText.h"
#include "geometry/RegularFile.h"

namespace shadelab::geometry {
namespace {

const std::string square = "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nv 2 -1 0\nv 2 1 0\n";

TEST(ObjModel, GroupsAndMaterialsMakePartsInOrderOfFirstAppearance) {
    const ObjText obj =
        sanitizeObj(square + "mtllib a.mtl\nmtllib my model.mtl\nmtllib a.mtl\no box\n"
                             "usemtl red\nf 1 2 3\ng lid\nf 1 3 4\nusemtl blue\nf 2 5 6\n"
                             "g box\nusemtl red\nf 2 6 3\n");
    ASSERT_EQ(obj.parts.size(), 3u);
    EXPECT_EQ(obj.parts[0], (ObjPartKey{"box", "red"}));
    EXPECT_EQ(obj.parts[1], (ObjPartKey{"lid", "red"}));
    EXPECT_EQ(obj.parts[2], (ObjPartKey{"lid", "blue"}));
    EXPECT_EQ(obj.faceParts, (std::vector<std::uint32_t>{0, 1, 2, 0}));
    // Each library once, in order, a name with a space kept whole (Blender writes them so).
    ASSERT_EQ(obj.libraries.size(), 2u);
    EXPECT_EQ(obj.libraries[0].file, "a.mtl");
    EXPECT_EQ(obj.libraries[1].file, "my model.mtl");
    EXPECT_EQ(obj.libraries[1].line, 8u);
    // The parser never sees the names: it could not open a file if it tried.
    EXPECT_EQ(obj.text.find("mtllib"), std::string::npos);
    EXPECT_EQ(obj.text.find("usemtl"), std::string::npos);
}

TEST(ObjModel, PartsTogetherAreTheWholeModelAndKeepItsNormals) {
    const ObjText obj = sanitizeObj(square + "vn 0 0 1\ng a\nf 1//1 2//1 3//1\nf 1//1 3//1 4//1\n"
                                             "g b\nf 2//1 5//1 6//1\ng a\nf 2//1 6//1 3//1\n");
    const MeshData whole = loadObj(obj);
    const std::vector<ObjPart> parts = loadObjParts(obj);
    ASSERT_EQ(parts.size(), 2u);
    EXPECT_EQ(parts[0].key.name, "a");
    EXPECT_EQ(parts[0].mesh.triangleCount(), 3u);
    EXPECT_EQ(parts[1].mesh.triangleCount(), 1u);
    EXPECT_EQ(parts[0].mesh.triangleCount() + parts[1].mesh.triangleCount(), whole.triangleCount());
    // Vertex 2 and 3 are shared by both parts: each part has its own copy, and no more.
    EXPECT_EQ(parts[0].mesh.vertices.size(), 5u);
    EXPECT_EQ(parts[1].mesh.vertices.size(), 3u);
    for (const ObjPart& part : parts) {
        for (const std::uint32_t i : part.mesh.indices) {
            ASSERT_LT(i, part.mesh.vertices.size());
            EXPECT_EQ(part.mesh.vertices[i].normal, glm::vec3(0, 0, 1));
        }
    }
}

TEST(ObjModel, OneRunIsOnePartWithNoCopy) {
    const std::vector<ObjPart> parts = loadObjParts(sanitizeObj(square + "f 1 2 3 4\n"));
    ASSERT_EQ(parts.size(), 1u);
    EXPECT_EQ(parts[0].key, ObjPartKey{});
    EXPECT_EQ(parts[0].mesh.triangleCount(), 2u);
}

TEST(ObjModel, OverlongNamesAreRefusedWithTheLine) {
    try {
        sanitizeObj(square + "usemtl " + std::string(maxObjNameBytes + 1, 'x') + "\n");
        FAIL() << "an overlong name loaded";
    } catch (const std::runtime_error& error) {
        EXPECT_EQ(std::string(error.what()).rfind("line 7: the usemtl name is", 0), 0u)
            << error.what();
    }
    EXPECT_THROW(sanitizeObj("mtllib\n"), std::runtime_error);
}

TEST(MtlText, ReadsWhatShadelabUsesAndListsTheMapsItDoesNot) {
    const std::vector<MtlMaterial> materials = parseMtl(
        "\xEF\xBB\xBF# a library\r\nnewmtl paint red\r\nKa 0.1\r\nKd 0.8 0.2 0.1\r\nKs 0.5 0.5 "
        "0.5\r\n"
        "Ns 24\r\nTr 0.25\r\nillum 2\r\nmap_Kd -s 2 2 1 -bm 1 tex\\wood grain.png\r\n"
        "map_bump bumps.png\r\nnorm n.png\r\nNi 1.45\r\nKe 0 0 0\r\nnewmtl b\r\nd 0.5\r\n");
    ASSERT_EQ(materials.size(), 2u);
    const MtlMaterial& m = materials[0];
    EXPECT_EQ(m.name, "paint red");
    EXPECT_EQ(m.line, 2u);
    EXPECT_EQ(*m.ka, glm::vec3(0.1f));
    EXPECT_EQ(*m.kd, glm::vec3(0.8f, 0.2f, 0.1f));
    EXPECT_EQ(*m.ks, glm::vec3(0.5f));
    EXPECT_EQ(*m.ns, 24.0f);
    EXPECT_FLOAT_EQ(*m.opacity, 0.75f);
    EXPECT_EQ(*m.illum, 2);
    EXPECT_EQ(m.mapKd.file, "tex/wood grain.png");
    EXPECT_EQ(m.mapKd.line, 9u);
    EXPECT_EQ(m.mapKd.ignored, (std::vector<std::string>{"-s 2 2 1"}));
    EXPECT_EQ(m.mapKd.bumpMultiplier, 1.0f); // kept: the caller says it is for bump maps only
    // norm names a normal map for certain: the map_bump before it is replaced, and said so.
    EXPECT_EQ(m.bump.statement, "norm");
    EXPECT_EQ(m.bump.file, "n.png");
    ASSERT_EQ(m.replaced.size(), 1u);
    EXPECT_EQ(m.replaced[0].statement, "map_bump");
    EXPECT_TRUE(m.unusedMaps.empty());
    EXPECT_FLOAT_EQ(*materials[1].opacity, 0.5f);
    EXPECT_FALSE(materials[1].kd.has_value());
}

// docs/scene-format.md, "OBJ maps": each map statement and the options shadelab reads; options
// whose values change nothing are not listed as left out.
TEST(MtlText, MapStatementsAndTheirOptions) {
    const std::vector<MtlMaterial> materials =
        parseMtl("newmtl a\nmap_Ks -clamp on -s 1 1 1 -o 0 0 0 shine.png\n"
                 "map_Ns -imfchan G -mm 0 1 ns.png\nmap_d -o 0.5 -mm 0.1 0.9 -blendu off a.png\n"
                 "bump -bm 0.25 h.png\nmap_Bump h.png\nmap_Kd x.png\nmap_Kd y.png\n"
                 "map_Ka a.png\ndisp d.png\n");
    ASSERT_EQ(materials.size(), 1u);
    const MtlMaterial& m = materials[0];
    EXPECT_EQ(m.mapKs.file, "shine.png");
    EXPECT_EQ(m.mapKs.clamp, true);
    EXPECT_TRUE(m.mapKs.ignored.empty()) << "-s 1 1 1 and -o 0 0 0 change nothing";
    EXPECT_EQ(m.mapNs.channel, 'g');
    EXPECT_TRUE(m.mapNs.ignored.empty());
    EXPECT_EQ(m.mapD.ignored, (std::vector<std::string>{"-o 0.5", "-mm 0.1 0.9", "-blendu off"}));
    // The last map of a kind wins; the same file again replaces nothing worth saying.
    EXPECT_EQ(m.bump.statement, "map_Bump");
    EXPECT_FALSE(m.bump.bumpMultiplier);
    EXPECT_EQ(m.mapKd.file, "y.png");
    ASSERT_EQ(m.replaced.size(), 1u);
    EXPECT_EQ(m.replaced[0].file, "x.png");
    EXPECT_EQ(m.unusedMaps, (std::vector<std::string>{"map_Ka", "disp"}));
}

TEST(MtlText, MalformedMapOptionsAreRefusedWithTheLine) {
    const auto message = [](const std::string& text) {
        try {
            parseMtl("newmtl a\n" + text);
        } catch (const std::runtime_error& error) {
            return std::string(error.what());
        }
        return std::string("loaded");
    };
    EXPECT_EQ(message("norm -bm x n.png\n"),
              "line 2: option '-bm' of 'norm' needs a number, not 'x'");
    EXPECT_EQ(message("norm -bm n.png\n"),
              "line 2: option '-bm' of 'norm' needs a number before the file name");
    EXPECT_EQ(message("map_Ks -clamp yes s.png\n"),
              "line 2: option '-clamp' of 'map_Ks' is on or off, not 'yes'");
    EXPECT_EQ(message("map_d -imfchan q a.png\n"),
              "line 2: option '-imfchan' of 'map_d' is one of r, g, b, m, l and z, not 'q'");
    EXPECT_EQ(message("map_Kd -o x.png\n"),
              "line 2: option '-o' of 'map_Kd' needs 1 to 3 numbers (u [v [w]])");
    EXPECT_EQ(message("map_Kd -mm 0 x.png\n"),
              "line 2: option '-mm' of 'map_Kd' needs a number before the file name");
    EXPECT_EQ(message("map_Kd -mm 0 gain x.png\n"),
              "line 2: option '-mm' of 'map_Kd' needs a number, not 'gain'");
    EXPECT_EQ(message("map_Bump -halo 1 h.png\n"), "line 2: unknown option '-halo' of 'map_Bump'");
}

TEST(MtlText, MalformedValuesAreRefusedWithTheLine) {
    const auto message = [](const std::string& text) {
        try {
            parseMtl(text);
        } catch (const std::runtime_error& error) {
            return std::string(error.what());
        }
        return std::string("loaded");
    };
    EXPECT_EQ(message("newmtl a\nKd 1 nan 0\n"), "line 2: 'Kd': 'nan' is not a finite number");
    EXPECT_EQ(message("newmtl a\nKd 1 1\n"),
              "line 2: 'Kd' needs 3 numbers r g b (or 1 for a grey)");
    EXPECT_EQ(message("Kd 1 1 1\n"), "line 1: 'Kd' comes before the first 'newmtl'");
    EXPECT_EQ(message("newmtl a\nillum 1e30\n"), "line 2: 'illum' must be a whole number from 0 "
                                                 "to 10");
    EXPECT_EQ(message("newmtl a\nmap_Kd -s 1 1\n"),
              "line 2: 'map_Kd' needs the name of an image file");
    EXPECT_EQ(message("newmtl a\nmap_Kd -zap 1 x.png\n"), "line 2: unknown option '-zap' of "
                                                          "'map_Kd'");
    EXPECT_EQ(message("newmtl a\nKd spectral x.rfl\n"),
              "line 2: 'Kd' 'spectral' colours are not read; write the colour as r g b");
    EXPECT_NE(message(std::string("\xFF\xFEn\0e\0", 6)).find("UTF-16"), std::string::npos);
}

class ReadFileInside : public ::testing::Test {
protected:
    void SetUp() override {
        root = std::filesystem::temp_directory_path() /
               ("shadelab-inside-" + std::to_string(::getpid()));
        std::filesystem::remove_all(root);
        std::filesystem::create_directories(root / "model" / "sub");
        write(root / "model" / "a.mtl", "newmtl a\n");
        write(root / "model" / "sub" / "b.png", "png");
        write(root / "secret.mtl", "newmtl secret\n");
    }
    void TearDown() override { std::filesystem::remove_all(root); }
    static void write(const std::filesystem::path& file, const std::string& text) {
        std::ofstream(file, std::ios::binary) << text;
    }
    FileReadError::Reason reasonFor(const std::filesystem::path& relative) const {
        try {
            readFileInside(root / "model", relative, 1024);
        } catch (const FileReadError& error) {
            return error.reason();
        }
        return FileReadError::Reason::Other;
    }
    std::filesystem::path root;
};

TEST_F(ReadFileInside, ReadsRegularFilesBelowTheFolder) {
    EXPECT_EQ(readFileInside(root / "model", "a.mtl", 1024), "newmtl a\n");
    EXPECT_EQ(readFileInside(root / "model", "sub/../sub/b.png", 1024), "png");
}

TEST_F(ReadFileInside, RefusesEveryWayOut) {
    using R = FileReadError::Reason;
    EXPECT_EQ(reasonFor("../secret.mtl"), R::Outside);
    EXPECT_EQ(reasonFor("sub/../../secret.mtl"), R::Outside);
    EXPECT_EQ(reasonFor(root / "secret.mtl"), R::Outside);
    EXPECT_EQ(reasonFor("/dev/zero"), R::Outside);
    EXPECT_EQ(reasonFor("missing.mtl"), R::NotFound);
    EXPECT_EQ(reasonFor("sub"), R::NotRegular);
    // A link out of the folder, a link to a folder outside, and even a link inside: refused.
    std::filesystem::create_symlink(root / "secret.mtl", root / "model" / "link.mtl");
    std::filesystem::create_directory_symlink(root, root / "model" / "up");
    std::filesystem::create_symlink("a.mtl", root / "model" / "same.mtl");
    EXPECT_EQ(reasonFor("link.mtl"), R::Symlink);
    EXPECT_EQ(reasonFor("up/secret.mtl"), R::Symlink);
    EXPECT_EQ(reasonFor("same.mtl"), R::Symlink);
    // A FIFO is not opened for reading (it would wait for a writer): refused at once.
    ASSERT_EQ(::mkfifo((root / "model" / "fifo.mtl").c_str(), 0600), 0);
    EXPECT_EQ(reasonFor("fifo.mtl"), R::NotRegular);
    write(root / "model" / "big.mtl", std::string(2000, 'x'));
    EXPECT_EQ(reasonFor("big.mtl"), R::TooLarge);
}

} // namespace
} // namespace shadelab::geometry
