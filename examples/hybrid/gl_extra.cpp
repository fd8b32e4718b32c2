#include "gl_extra.h"

namespace gnomon::example {
namespace {
ExtraFunctions table;
}

std::string loadExtraFunctions(engine::gl::GetProcAddress getProc) {
    ExtraFunctions loaded;
    std::string missing;
#define GNOMON_EXAMPLE_GL_LOAD(type, name)                     \
    loaded.name = reinterpret_cast<type>(getProc("gl" #name)); \
    if (loaded.name == nullptr) missing += std::string(missing.empty() ? "" : ", ") + "gl" #name;
    GNOMON_EXAMPLE_GL_FUNCTIONS(GNOMON_EXAMPLE_GL_LOAD)
#undef GNOMON_EXAMPLE_GL_LOAD
    if (!missing.empty()) return "the OpenGL context lacks " + missing;
    table = loaded;
    return {};
}

const ExtraFunctions& extra() {
    return table;
}

}  // namespace gnomon::example
