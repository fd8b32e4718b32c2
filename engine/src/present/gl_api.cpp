#include "gl_api.h"

namespace gnomon::engine::gl {

Functions functions;

std::string loadFunctions(GetProcAddress getProc) {
    Functions loaded;
    std::string missing;
    std::size_t missingCount = 0;
#define GNOMON_GL_LOAD(type, name)                                        \
    loaded.name = reinterpret_cast<type>(getProc("gl" #name));            \
    if (loaded.name == nullptr) {                                         \
        missing += std::string(missing.empty() ? "" : ", ") + "gl" #name; \
        ++missingCount;                                                   \
    }
    GNOMON_GL_FUNCTIONS(GNOMON_GL_LOAD)
#undef GNOMON_GL_LOAD
    if (missingCount != 0) {
        return "the OpenGL context lacks " + std::to_string(missingCount) +
               " function(s): " + missing;
    }
    functions = loaded;
    return {};
}

bool versionAtLeast(int major, int minor) {
    GLint haveMajor = 0, haveMinor = 0;
    glGetIntegerv(GL_MAJOR_VERSION, &haveMajor);
    glGetIntegerv(GL_MINOR_VERSION, &haveMinor);
    return haveMajor > major || (haveMajor == major && haveMinor >= minor);
}

std::string versionString() {
    const auto text = [](GLenum name) {
        const GLubyte* value = glGetString(name);
        return value ? std::string(reinterpret_cast<const char*>(value)) : std::string("?");
    };
    return text(GL_VERSION) + ", " + text(GL_RENDERER);
}

}  // namespace gnomon::engine::gl
