#pragma once
// The OpenGL 3.3 entry points this example needs beyond the presenters' table
// (engine/src/present/gl_api.h): framebuffer objects with several attachments, integer and
// array textures, depth state. Called through the table (extra().Name(...)), not through gl*
// macros, so the two tables can never collide on a name.

#include <string>

#include <GL/glcorearb.h>

#include "gl_proc.h"

namespace gnomon::example {

// clang-format off
#define GNOMON_EXAMPLE_GL_FUNCTIONS(X) \
    X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, CheckFramebufferStatus) \
    X(PFNGLCLEARBUFFERFVPROC, ClearBufferfv) \
    X(PFNGLCLEARBUFFERUIVPROC, ClearBufferuiv) \
    X(PFNGLCULLFACEPROC, CullFace) \
    X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers) \
    X(PFNGLDEPTHFUNCPROC, DepthFunc) \
    X(PFNGLDEPTHMASKPROC, DepthMask) \
    X(PFNGLDRAWBUFFERSPROC, DrawBuffers) \
    X(PFNGLFRAMEBUFFERTEXTURE2DPROC, FramebufferTexture2D) \
    X(PFNGLGENFRAMEBUFFERSPROC, GenFramebuffers) \
    X(PFNGLREADBUFFERPROC, ReadBuffer) \
    X(PFNGLTEXIMAGE3DPROC, TexImage3D) \
    X(PFNGLUNIFORM1FPROC, Uniform1f) \
    X(PFNGLUNIFORM1IVPROC, Uniform1iv) \
    X(PFNGLUNIFORM1UIPROC, Uniform1ui) \
    X(PFNGLUNIFORM3FVPROC, Uniform3fv)
// clang-format on

struct ExtraFunctions {
#define GNOMON_EXAMPLE_GL_DECLARE(type, name) type name = nullptr;
    GNOMON_EXAMPLE_GL_FUNCTIONS(GNOMON_EXAMPLE_GL_DECLARE)
#undef GNOMON_EXAMPLE_GL_DECLARE
};

/// Loads the table through the context's getProcAddress; "" on success, else one line naming
/// the missing functions.
std::string loadExtraFunctions(engine::gl::GetProcAddress getProc);
/// The loaded table.
const ExtraFunctions& extra();

}  // namespace gnomon::example
