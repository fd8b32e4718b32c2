#include "shader_source.h"

#include <fstream>
#include <iterator>

#include "embedded_shaders.h"

#ifndef GNOMON_SHADER_DIR
#define GNOMON_SHADER_DIR ""
#endif

namespace gnomon::engine {

ShaderSource loadShaderSource(const std::string& name) {
    const std::string dir = GNOMON_SHADER_DIR;
    if (!dir.empty()) {
        const std::string path = dir + "/" + name;
        std::ifstream in(path, std::ios::binary);
        if (in) {
            std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
            if (in.good() || in.eof()) return {std::move(text), path};
        }
    }
    const char* embedded = name == "fullscreen.vert" ? embedded::kFullscreenVert
                           : name == "present.frag"  ? embedded::kPresentFrag
                                                     : "";
    return {embedded, "embedded copy of " + name};
}

}  // namespace gnomon::engine
