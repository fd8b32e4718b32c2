// The presenters' shaders: read from shaders/ when it is there, else the copy embedded at build
// time, which must be the same text. This binary is built with GNOMON_SHADER_DIR pointing at a
// directory that does not exist, so it sees the embedded copies.

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <string>

#include "shader_source.h"

namespace gnomon::engine {
namespace {

std::string readFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(ShaderSource, FallsBackToTheEmbeddedCopyOfTheRepositoryFile) {
    for (const char* name : {"fullscreen.vert", "present.frag"}) {
        const ShaderSource source = loadShaderSource(name);
        EXPECT_EQ(source.origin, std::string("embedded copy of ") + name);
        const std::string onDisk = readFile(std::string(GNOMON_REPO_SHADER_DIR) + "/" + name);
        ASSERT_FALSE(onDisk.empty()) << name;
        EXPECT_EQ(source.text, onDisk) << name << ": rerun the CMake configure step";
    }
}

TEST(ShaderSource, UnknownNamesHaveNoText) {
    const ShaderSource source = loadShaderSource("missing.frag");
    EXPECT_TRUE(source.text.empty());
}

}  // namespace
}  // namespace gnomon::engine
