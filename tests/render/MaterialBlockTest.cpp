// SPDX-License-Identifier: MIT
// The MaterialBlock is laid out from the parameter table (render/MaterialBlock.h): the driver's
// std140 layout of the composed shaders puts every row where the packer writes it, in every
// model's program, and the packed bytes hold each row's value.

#include <cstring>
#include <set>

#include <gtest/gtest.h>

#include "GlTestEnvironment.h"
#include "gl/Program.h"
#include "gl/Shader.h"
#include "lighting/Parameters.h"
#include "lighting/Registry.h"
#include "render/MaterialBlock.h"
#include "render/ShaderComposer.h"
#include "render/ShaderSources.h"
#include "render/ShadowBlock.h"
#include "render/UniformBlocks.h"

namespace shadelab {
namespace {

// Two blocks at one binding point read each other's buffer: the merge of the material and the
// shadow blocks once put both at 2, and the forest's ground went dark.
TEST(MaterialBlock, EveryUniformBlockHasABindingPointOfItsOwn) {
    const std::set<unsigned> bindings{render::cameraBlockBinding, render::lightsBlockBinding,
                                      render::materialBlockBinding, render::shadowsBlockBinding};
    EXPECT_EQ(bindings.size(), 4u);
}

TEST(MaterialBlock, PacksEveryRowAtItsOffset) {
    lighting::Material m;
    m.rd = {0.1f, 0.2f, 0.3f};
    m.h = 77.0f;
    m.distribution = lighting::Distribution::Ggx;
    const std::vector<std::byte> block = render::packMaterial(m);
    const render::MaterialBlockLayout& layout = render::materialBlockLayout();
    ASSERT_EQ(block.size(), layout.sizeInBytes);
    EXPECT_EQ(layout.sizeInBytes % 16, 0u) << "std140 rounds a struct up to 16 bytes";
    const auto rows = lighting::parameters();
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const glm::vec3 expected = lighting::valueOf(rows[i], m);
        const std::byte* at = block.data() + layout.offsets[i];
        if (rows[i].kind == lighting::ParameterKind::Choice) {
            std::int32_t index = -1;
            std::memcpy(&index, at, sizeof index);
            EXPECT_EQ(index, static_cast<std::int32_t>(expected.x)) << rows[i].key;
            continue;
        }
        const int channels = rows[i].kind == lighting::ParameterKind::Colour ? 3 : 1;
        for (int c = 0; c < channels; ++c) {
            float value = 0.0f;
            std::memcpy(&value, at + c * sizeof(float), sizeof value);
            EXPECT_EQ(value, expected[c]) << rows[i].key;
        }
    }
}

TEST(MaterialBlock, TheDriverLaysEveryRowOutWhereThePackerWritesIt) {
    testing::glContext();
    const auto sources = render::embeddedShaderSources();
    for (lighting::ModelId model = 0; model < lighting::models().size(); ++model) {
        std::vector<gl::Shader> shaders;
        shaders.reserve(2);
        for (GLenum stage : render::stagesFor(lighting::Shading::Phong)) {
            const render::ComposedSource composed =
                render::composeStage(*sources, model, lighting::Shading::Phong, stage);
            shaders.emplace_back(stage, composed.text, composed.sourceNames);
        }
        const gl::Program program({&shaders[0], &shaders[1]}, "material block");
        const GLuint block = glGetUniformBlockIndex(program.id(), "MaterialBlock");
        ASSERT_NE(block, GL_INVALID_INDEX) << lighting::model(model).name;
        GLint size = 0;
        glGetActiveUniformBlockiv(program.id(), block, GL_UNIFORM_BLOCK_DATA_SIZE, &size);
        EXPECT_EQ(static_cast<std::size_t>(size), render::materialBlockLayout().sizeInBytes);
        const auto rows = lighting::parameters();
        for (std::size_t i = 0; i < rows.size(); ++i) {
            const std::string name = "uMaterial." + std::string(rows[i].key);
            const char* names[] = {name.c_str()};
            GLuint index = GL_INVALID_INDEX;
            glGetUniformIndices(program.id(), 1, names, &index);
            ASSERT_NE(index, GL_INVALID_INDEX) << name;
            GLint offset = -1;
            glGetActiveUniformsiv(program.id(), 1, &index, GL_UNIFORM_OFFSET, &offset);
            EXPECT_EQ(static_cast<std::size_t>(offset), render::materialBlockLayout().offsets[i])
                << lighting::model(model).name << " " << name;
        }
    }
}

} // namespace
} // namespace shadelab
