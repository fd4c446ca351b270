// The runtime GLSL compiler behind key v: the project's shaders compile, and a broken or missing
// file is reported with its name and line, as glslang says it.
#include <gtest/gtest.h>
#include <filesystem>
#include <fstream>
#include <string>
#include "../platform.h"
#include "gpu/shader_compiler.h"
#include "render/renderer.h"
#include "render/shader_sets.h"

namespace {

namespace fs = std::filesystem;

const fs::path kShaders = fs::path(TP3_SOURCE_DIR) / "shaders";
constexpr uint32_t kSpirvMagic = 0x07230203u;

// A fresh folder per test, removed afterwards.
class ShaderCompiler : public ::testing::Test {
protected:
    fs::path dir;
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir = fs::temp_directory_path() /
              ("tp3_shader_compiler_" + std::to_string(tp3::test::processId()) + "_" + info->name());
        fs::remove_all(dir);
        fs::create_directories(dir);
    }
    void TearDown() override { fs::remove_all(dir); }
    std::string write(const std::string& name, const std::string& text) {
        std::ofstream(dir / name) << text;
        return (dir / name).generic_string();  // as the compiler names it (/ on Windows too)
    }
    static std::string errorOf(const std::string& path, const std::vector<std::string>& includes = {}) {
        try {
            tp3::compileGlsl(path, includes);
        } catch (const tp3::ShaderCompileError& e) {
            return e.what();
        }
        ADD_FAILURE() << path << " compiled";
        return {};
    }
};

void expectSpirv(const std::vector<uint32_t>& code, const std::string& what) {
    ASSERT_GT(code.size(), 5u) << what;  // the header alone is five words
    EXPECT_EQ(code[0], kSpirvMagic) << what;
    EXPECT_EQ(code[1], 0x00010600u) << what << ": SPIR-V 1.6, as --target-env vulkan1.3";
}

TEST_F(ShaderCompiler, EveryProjectShaderCompiles) {
    int count = 0;
    for (const auto& entry : fs::directory_iterator(kShaders)) {
        const std::string ext = entry.path().extension().string();
        if (ext != ".vert" && ext != ".geom" && ext != ".frag") continue;
        expectSpirv(tp3::compileGlsl(entry.path().string()), entry.path().string());
        ++count;
    }
    EXPECT_GE(count, 5);
}

TEST_F(ShaderCompiler, TheRendererStagesCompileAsASet) {
    const auto set = tp3::compileShaderSet(kShaders.string(), tp3::shaderStageNames());
    ASSERT_EQ(set.size(), tp3::shaderStageNames().size());
    for (size_t i = 0; i < set.size(); ++i) expectSpirv(set[i], tp3::shaderStageNames()[i]);
}

TEST_F(ShaderCompiler, SyntaxErrorNamesFileAndLine) {
    const std::string path = write("bad.frag",
                                   "#version 450\n"
                                   "layout(location = 0) out vec4 colour;\n"
                                   "void main() {\n"
                                   "    colour = vec4(1.0) +;\n"  // line 4
                                   "}\n");
    const std::string e = errorOf(path);
    EXPECT_NE(e.find(path + ":4:"), std::string::npos) << e;
}

TEST_F(ShaderCompiler, ErrorInAnIncludedFileNamesThatFile) {
    write("helper.glsl", "// a helper\nfloat helper() { return 1.0 }\n");  // line 2
    const std::string path = write("main.frag",
                                   "#version 450\n"
                                   "#extension GL_GOOGLE_include_directive : require\n"
                                   "#include \"helper.glsl\"\n"
                                   "void main() {}\n");
    const std::string e = errorOf(path);
    EXPECT_NE(e.find((dir / "helper.glsl").generic_string() + ":2:"), std::string::npos) << e;
}

TEST_F(ShaderCompiler, LinesAfterAnIncludeKeepTheirNumbers) {
    const std::string path = write("after.frag",
                                   "#version 450\n"
                                   "#extension GL_GOOGLE_include_directive : require\n"
                                   "#include \"lighting.glsl\"\n"
                                   "layout(location = 0) out vec4 colour;\n"
                                   "void main() { colour = undefinedThing; }\n");  // line 5
    const std::string e = errorOf(path, {kShaders.string()});
    EXPECT_NE(e.find(path + ":5:"), std::string::npos) << e;
    EXPECT_NE(e.find("undefinedThing"), std::string::npos) << e;
}

TEST_F(ShaderCompiler, IncludeOfLightingFromAnIncludeDirectory) {
    // lighting.glsl includes blocks.glsl in turn, from its own folder.
    const std::string path = write("lit.frag",
                                   "#version 450\n"
                                   "#extension GL_GOOGLE_include_directive : require\n"
                                   "#include \"lighting.glsl\"\n"
                                   "layout(location = 0) in vec3 eyePosition;\n"
                                   "layout(location = 1) in vec3 eyeNormal;\n"
                                   "layout(location = 0) out vec4 colour;\n"
                                   "void main() { colour = surfaceColour(eyePosition, eyeNormal); }\n");
    expectSpirv(tp3::compileGlsl(path, {kShaders.string()}), path);
}

TEST_F(ShaderCompiler, MissingFileIsNamed) {
    const std::string path = (dir / "nowhere.frag").generic_string();
    const std::string e = errorOf(path);
    EXPECT_NE(e.find(path), std::string::npos) << e;
}

TEST_F(ShaderCompiler, MissingIncludeNamesItAndTheIncluder) {
    const std::string path = write("inc.vert",
                                   "#version 450\n"
                                   "#extension GL_GOOGLE_include_directive : require\n"
                                   "#include \"absent.glsl\"\n"
                                   "void main() {}\n");
    const std::string e = errorOf(path);
    EXPECT_NE(e.find("absent.glsl"), std::string::npos) << e;
    EXPECT_NE(e.find(path + ":3"), std::string::npos) << e;
}

TEST_F(ShaderCompiler, RecursiveIncludeIsAnErrorNotAHang) {
    write("self.glsl", "#include \"self.glsl\"\n");
    const std::string path = write("loop.frag",
                                   "#version 450\n"
                                   "#extension GL_GOOGLE_include_directive : require\n"
                                   "#include \"self.glsl\"\n"
                                   "void main() {}\n");
    EXPECT_NE(errorOf(path).find("nested"), std::string::npos);
}

TEST_F(ShaderCompiler, UnknownStageIsNamed) {
    const std::string path = write("shader.txt", "#version 450\nvoid main() {}\n");
    EXPECT_NE(errorOf(path).find("shader.txt"), std::string::npos);
}

TEST_F(ShaderCompiler, ASetReportsEveryBrokenStage) {
    for (const std::string& name : tp3::shaderStageNames()) fs::copy(kShaders / name, dir / name);
    for (const char* name : {"blocks.glsl", "lighting.glsl"}) fs::copy(kShaders / name, dir / name);
    std::ofstream(dir / "model.frag", std::ios::app) << "broken;\n";
    std::ofstream(dir / "line.vert", std::ios::app) << "broken;\n";
    try {
        tp3::compileShaderSet(dir.string(), tp3::shaderStageNames());
        FAIL() << "a broken set compiled";
    } catch (const tp3::ShaderCompileError& e) {
        const std::string text = e.what();
        EXPECT_NE(text.find("model.frag:"), std::string::npos) << text;
        EXPECT_NE(text.find("line.vert:"), std::string::npos) << text;
        EXPECT_EQ(text.find("model.vert:"), std::string::npos) << text;
    }
}

}  // namespace
