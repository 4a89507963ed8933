// SPIR-V instruction counts through the command-line tools (glslangValidator, spirv-opt,
// spirv-dis), where they are installed.
#include "studies/spirv.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace onlab {

namespace {

bool have_tool(const char* name)
{
    return std::system((std::string("command -v ") + name + " >/dev/null 2>&1").c_str()) == 0;
}

// The instructions inside function bodies of a spirv-dis listing, labels excluded.
int count_function_instructions(std::istream& in)
{
    int n = 0;
    bool in_function = false;
    for (std::string line; std::getline(in, line);) {
        if (line.find("OpFunction ") != std::string::npos)
            in_function = true;
        if (in_function && line.find("Op") != std::string::npos &&
            line.find("OpLabel") == std::string::npos)
            ++n;
        if (line.find("OpFunctionEnd") != std::string::npos)
            in_function = false;
    }
    return n;
}

} // namespace

std::optional<int> spirv_instruction_count(const ShaderLibrary& library, const Model& model,
                                           bool uniform_switch, const UserShader* user)
{
    static const bool tools =
        have_tool("glslangValidator") && have_tool("spirv-opt") && have_tool("spirv-dis");
    if (!tools)
        return std::nullopt;
    std::vector<std::string> defines;
    if (!user) // a user program has neither switch: only the user's code and the frame's
        defines.push_back(std::string("ONLAB_USE_LUT ") + (model.lut ? "1" : "0"));
    if (!uniform_switch && !user)
        defines.push_back("ONLAB_MODEL " + std::to_string(int(model.id)));
    const ExpandedSource source = library.load("sphere.frag", defines, user);
    // One folder per call: a user model's name is a path, so the folder is named by a counter.
    static int calls = 0;
    const fs::path dir =
        fs::temp_directory_path() / ("onlab-spirv-" + std::to_string(getpid()) + "-" +
                                     std::to_string(++calls) + (uniform_switch ? "-uniform" : ""));
    fs::create_directories(dir);
    std::ofstream(dir / "s.frag") << source.text;
    const std::string d = "'" + dir.string() + "'";
    const std::string cmd =
        "glslangValidator -G -S frag --auto-map-locations --auto-map-bindings -o " + d + "/s.spv " +
        d + "/s.frag >/dev/null 2>&1 && spirv-opt -O " + d + "/s.spv -o " + d +
        "/o.spv && spirv-dis " + d + "/o.spv -o " + d + "/o.txt";
    std::optional<int> count;
    if (std::system(cmd.c_str()) == 0) {
        std::ifstream in(dir / "o.txt");
        count = count_function_instructions(in);
    }
    std::error_code ec;
    fs::remove_all(dir, ec);
    return count;
}

} // namespace onlab
