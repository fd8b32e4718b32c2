#pragma once
// Where the presenters' GLSL comes from: the repository's shaders/ directory (its path baked in
// at build time, so edits show up without rebuilding), else the copy embedded in the binary (so
// it runs from anywhere).

#include <string>

namespace gnomon::engine {

struct ShaderSource {
    std::string text;
    std::string origin;  ///< the file read, or "embedded copy of NAME"
};

/// `name` is a file name inside shaders/, e.g. "present.frag". Reads GNOMON_SHADER_DIR/name if
/// that file can be read, else returns the embedded copy (empty text for an unknown name).
ShaderSource loadShaderSource(const std::string& name);

}  // namespace gnomon::engine
