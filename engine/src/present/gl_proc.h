#pragma once
// The shape of a context's getProcAddress (glfwGetProcAddress, OSMesaGetProcAddress), apart
// from gl_api.h so code that includes a platform's GL header can name it too.

namespace gnomon::engine::gl {

using Proc = void (*)();
using GetProcAddress = Proc (*)(const char* name);

}  // namespace gnomon::engine::gl
