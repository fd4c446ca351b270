#include "gpu/shader_compiler.h"
#include <filesystem>
#include <fstream>
#include <memory>
#include <regex>
#include <sstream>
#include <glslang/Include/glslang_c_interface.h>
#include <glslang/Public/resource_limits_c.h>

namespace tp3 {
namespace {

namespace fs = std::filesystem;

constexpr int kMaxIncludeDepth = 32;  // deeper is surely a file including itself

// glslang needs one process-wide initialisation before any shader and a matching finalisation.
struct GlslangProcess {
    GlslangProcess() { glslang_initialize_process(); }
    ~GlslangProcess() { glslang_finalize_process(); }
};

void ensureGlslang() { static GlslangProcess process; }

glslang_stage_t stageOf(const fs::path& path) {
    const std::string ext = path.extension().string();
    if (ext == ".vert") return GLSLANG_STAGE_VERTEX;
    if (ext == ".geom") return GLSLANG_STAGE_GEOMETRY;
    if (ext == ".frag") return GLSLANG_STAGE_FRAGMENT;
    if (ext == ".comp") return GLSLANG_STAGE_COMPUTE;
    if (ext == ".tesc") return GLSLANG_STAGE_TESSCONTROL;
    if (ext == ".tese") return GLSLANG_STAGE_TESSEVALUATION;
    throw ShaderCompileError(path.generic_string() + ": unknown shader stage (expected .vert, .geom, "
                             ".frag, .comp, .tesc or .tese)");
}

std::string readText(const fs::path& path, const std::string& from) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw ShaderCompileError(from + "cannot open shader file " + path.generic_string());
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

std::string lineDirective(int line, const fs::path& file) {
    return "#line " + std::to_string(line) + " \"" + file.generic_string() + "\"\n";
}

// glslang 12's C interface takes no include callbacks (its preprocess uses a file includer
// relative to the working directory), so #include lines are expanded here. Each inserted file
// is framed by #line directives naming it, so glslang's log gives the real file and line.
// (An #include inside a disabled #if block is expanded too; the include guards still apply.)
std::string expandIncludes(const fs::path& file, const std::vector<fs::path>& dirs, int depth,
                           const std::string& from) {
    if (depth > kMaxIncludeDepth)
        throw ShaderCompileError(from + "#include nested more than " +
                                 std::to_string(kMaxIncludeDepth) + " deep (a file including itself?)");
    static const std::regex include(R"(^\s*#\s*include\s*["<]([^">]+)[">].*$)");
    static const std::regex version(R"(^\s*#\s*version\b.*$)");
    std::istringstream in(readText(file, from));
    std::string out, line;
    bool named = depth > 0;  // an included file is named by the #line before it
    for (int number = 1; std::getline(in, line); ++number) {
        if (!line.empty() && line.back() == '\r') line.pop_back();
        std::smatch m;
        if (std::regex_match(line, m, include)) {
            const std::string where = file.generic_string() + ":" + std::to_string(number) + ": ";
            fs::path found;
            std::vector<fs::path> candidates{file.parent_path() / m[1].str()};
            for (const fs::path& d : dirs) candidates.push_back(d / m[1].str());
            for (const fs::path& c : candidates)
                if (fs::is_regular_file(c)) { found = c; break; }
            if (found.empty())
                throw ShaderCompileError(where + "cannot find included file \"" + m[1].str() + "\"");
            out += lineDirective(1, found);
            out += expandIncludes(found, dirs, depth + 1, where);
            out += lineDirective(number + 1, file);
            continue;
        }
        out += line + "\n";
        // #line with a file name needs GL_GOOGLE_cpp_style_line_directive, which may only come
        // after #version; from there on the top-level file is named as well.
        if (!named && std::regex_match(line, version)) {
            out += "#extension GL_GOOGLE_cpp_style_line_directive : enable\n";
            out += lineDirective(number + 1, file);
            named = true;
        }
    }
    return out;
}

struct ShaderDeleter {
    void operator()(glslang_shader_t* s) const { glslang_shader_delete(s); }
};
struct ProgramDeleter {
    void operator()(glslang_program_t* p) const { glslang_program_delete(p); }
};

std::string failure(const fs::path& path, const char* what, const char* log) {
    std::string text = path.generic_string() + ": " + what;
    if (log && *log) text += ":\n" + std::string(log);
    while (!text.empty() && text.back() == '\n') text.pop_back();
    return text;
}

}  // namespace

std::vector<uint32_t> compileGlsl(const std::string& pathText, const std::vector<std::string>& includeDirs) {
    const fs::path path(pathText);
    const glslang_stage_t stage = stageOf(path);
    std::vector<fs::path> dirs(includeDirs.begin(), includeDirs.end());
    const std::string source = expandIncludes(path, dirs, 0, "");
    ensureGlslang();

    glslang_input_t input{};
    input.language = GLSLANG_SOURCE_GLSL;
    input.stage = stage;
    input.client = GLSLANG_CLIENT_VULKAN;
    input.client_version = GLSLANG_TARGET_VULKAN_1_3;
    input.target_language = GLSLANG_TARGET_SPV;
    input.target_language_version = GLSLANG_TARGET_SPV_1_6;
    input.code = source.c_str();
    input.default_version = 450;
    input.default_profile = GLSLANG_NO_PROFILE;
    input.messages = glslang_messages_t(GLSLANG_MSG_SPV_RULES_BIT | GLSLANG_MSG_VULKAN_RULES_BIT);
    input.resource = glslang_default_resource();

    std::unique_ptr<glslang_shader_t, ShaderDeleter> shader(glslang_shader_create(&input));
    if (!shader) throw ShaderCompileError(path.generic_string() + ": glslang could not create a shader");
    if (!glslang_shader_preprocess(shader.get(), &input))
        throw ShaderCompileError(failure(path, "preprocessing failed",
                                         glslang_shader_get_info_log(shader.get())));
    if (!glslang_shader_parse(shader.get(), &input))
        throw ShaderCompileError(failure(path, "compilation failed",
                                         glslang_shader_get_info_log(shader.get())));

    std::unique_ptr<glslang_program_t, ProgramDeleter> program(glslang_program_create());
    glslang_program_add_shader(program.get(), shader.get());
    if (!glslang_program_link(program.get(), input.messages))
        throw ShaderCompileError(failure(path, "linking failed",
                                         glslang_program_get_info_log(program.get())));
    glslang_program_SPIRV_generate(program.get(), stage);
    const size_t words = glslang_program_SPIRV_get_size(program.get());
    if (words == 0)
        throw ShaderCompileError(failure(path, "SPIR-V generation failed",
                                         glslang_program_SPIRV_get_messages(program.get())));
    std::vector<uint32_t> spirv(words);
    glslang_program_SPIRV_get(program.get(), spirv.data());
    return spirv;
}

std::vector<std::vector<uint32_t>> compileShaderSet(const std::string& dir,
                                                    const std::vector<std::string>& names) {
    std::vector<std::vector<uint32_t>> set;
    std::string errors;
    for (const std::string& name : names) {
        try {
            set.push_back(compileGlsl((fs::path(dir) / name).string()));
        } catch (const ShaderCompileError& e) {
            errors += (errors.empty() ? "" : "\n") + std::string(e.what());
        }
    }
    if (!errors.empty()) throw ShaderCompileError(errors);
    return set;
}

}  // namespace tp3
