#pragma once
// The OpenGL 3.3 core functions the presenters and Dear ImGui's OpenGL 3 backend call, as one
// table loaded through the context's own getProcAddress (glfwGetProcAddress for the window,
// OSMesaGetProcAddress headless). Why not the backend's bundled loader (imgl3w): it only ever
// asks libGL.so.1 via glXGetProcAddress, whose entry points dispatch to the current GLX/EGL
// context, and an OSMesa context is neither, so every call would be a no-op. With this table
// both presenters, and the backend compiled against it (IMGUI_IMPL_OPENGL_LOADER_CUSTOM, this
// header force-included), make the same calls into whichever context is current.
//
// The gl* names below are macros onto the table: include this header only in present/ sources.

#include <string>

#include <GL/glcorearb.h>

#include "gl_proc.h"

namespace gnomon::engine::gl {

// clang-format off
#define GNOMON_GL_FUNCTIONS(X) \
    X(PFNGLACTIVETEXTUREPROC, ActiveTexture) \
    X(PFNGLATTACHSHADERPROC, AttachShader) \
    X(PFNGLBINDBUFFERPROC, BindBuffer) \
    X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer) \
    X(PFNGLBINDSAMPLERPROC, BindSampler) \
    X(PFNGLBINDTEXTUREPROC, BindTexture) \
    X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray) \
    X(PFNGLBLENDEQUATIONPROC, BlendEquation) \
    X(PFNGLBLENDEQUATIONSEPARATEPROC, BlendEquationSeparate) \
    X(PFNGLBLENDFUNCSEPARATEPROC, BlendFuncSeparate) \
    X(PFNGLBUFFERDATAPROC, BufferData) \
    X(PFNGLBUFFERSUBDATAPROC, BufferSubData) \
    X(PFNGLCLEARPROC, Clear) \
    X(PFNGLCLEARCOLORPROC, ClearColor) \
    X(PFNGLCOMPILESHADERPROC, CompileShader) \
    X(PFNGLCREATEPROGRAMPROC, CreateProgram) \
    X(PFNGLCREATESHADERPROC, CreateShader) \
    X(PFNGLDELETEBUFFERSPROC, DeleteBuffers) \
    X(PFNGLDELETEPROGRAMPROC, DeleteProgram) \
    X(PFNGLDELETESHADERPROC, DeleteShader) \
    X(PFNGLDELETETEXTURESPROC, DeleteTextures) \
    X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays) \
    X(PFNGLDETACHSHADERPROC, DetachShader) \
    X(PFNGLDISABLEPROC, Disable) \
    X(PFNGLDRAWARRAYSPROC, DrawArrays) \
    X(PFNGLDRAWELEMENTSPROC, DrawElements) \
    X(PFNGLDRAWELEMENTSBASEVERTEXPROC, DrawElementsBaseVertex) \
    X(PFNGLENABLEPROC, Enable) \
    X(PFNGLENABLEVERTEXATTRIBARRAYPROC, EnableVertexAttribArray) \
    X(PFNGLFINISHPROC, Finish) \
    X(PFNGLGENBUFFERSPROC, GenBuffers) \
    X(PFNGLGENTEXTURESPROC, GenTextures) \
    X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays) \
    X(PFNGLGETATTRIBLOCATIONPROC, GetAttribLocation) \
    X(PFNGLGETERRORPROC, GetError) \
    X(PFNGLGETINTEGERVPROC, GetIntegerv) \
    X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog) \
    X(PFNGLGETPROGRAMIVPROC, GetProgramiv) \
    X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog) \
    X(PFNGLGETSHADERIVPROC, GetShaderiv) \
    X(PFNGLGETSTRINGPROC, GetString) \
    X(PFNGLGETSTRINGIPROC, GetStringi) \
    X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation) \
    X(PFNGLISENABLEDPROC, IsEnabled) \
    X(PFNGLLINKPROGRAMPROC, LinkProgram) \
    X(PFNGLMAPBUFFERRANGEPROC, MapBufferRange) \
    X(PFNGLPIXELSTOREIPROC, PixelStorei) \
    X(PFNGLPOLYGONMODEPROC, PolygonMode) \
    X(PFNGLREADPIXELSPROC, ReadPixels) \
    X(PFNGLSCISSORPROC, Scissor) \
    X(PFNGLSHADERSOURCEPROC, ShaderSource) \
    X(PFNGLTEXIMAGE2DPROC, TexImage2D) \
    X(PFNGLTEXPARAMETERIPROC, TexParameteri) \
    X(PFNGLTEXSUBIMAGE2DPROC, TexSubImage2D) \
    X(PFNGLUNIFORM1IPROC, Uniform1i) \
    X(PFNGLUNIFORMMATRIX4FVPROC, UniformMatrix4fv) \
    X(PFNGLUNMAPBUFFERPROC, UnmapBuffer) \
    X(PFNGLUSEPROGRAMPROC, UseProgram) \
    X(PFNGLVERTEXATTRIBPOINTERPROC, VertexAttribPointer) \
    X(PFNGLVIEWPORTPROC, Viewport)
// clang-format on

struct Functions {
#define GNOMON_GL_DECLARE(type, name) type name = nullptr;
    GNOMON_GL_FUNCTIONS(GNOMON_GL_DECLARE)
#undef GNOMON_GL_DECLARE
};

/// The one table (GL entry points are process-wide; a presenter loads it when it makes its
/// context, and only one presenter lives at a time).
extern Functions functions;

/// Loads every entry of the table through `getProc`. Returns "" on success, else one line
/// naming the functions the context does not provide.
std::string loadFunctions(GetProcAddress getProc);

/// "3.3 core" style check: the context's GL_MAJOR/MINOR_VERSION are at least major.minor.
bool versionAtLeast(int major, int minor);

/// GL_VERSION and GL_RENDERER of the current context, e.g. "4.5 (Core Profile) Mesa 22.3.6,
/// llvmpipe (LLVM 15.0.6, 256 bits)".
std::string versionString();

}  // namespace gnomon::engine::gl

// clang-format off
#define glActiveTexture ::gnomon::engine::gl::functions.ActiveTexture
#define glAttachShader ::gnomon::engine::gl::functions.AttachShader
#define glBindBuffer ::gnomon::engine::gl::functions.BindBuffer
#define glBindFramebuffer ::gnomon::engine::gl::functions.BindFramebuffer
#define glBindSampler ::gnomon::engine::gl::functions.BindSampler
#define glBindTexture ::gnomon::engine::gl::functions.BindTexture
#define glBindVertexArray ::gnomon::engine::gl::functions.BindVertexArray
#define glBlendEquation ::gnomon::engine::gl::functions.BlendEquation
#define glBlendEquationSeparate ::gnomon::engine::gl::functions.BlendEquationSeparate
#define glBlendFuncSeparate ::gnomon::engine::gl::functions.BlendFuncSeparate
#define glBufferData ::gnomon::engine::gl::functions.BufferData
#define glBufferSubData ::gnomon::engine::gl::functions.BufferSubData
#define glClear ::gnomon::engine::gl::functions.Clear
#define glClearColor ::gnomon::engine::gl::functions.ClearColor
#define glCompileShader ::gnomon::engine::gl::functions.CompileShader
#define glCreateProgram ::gnomon::engine::gl::functions.CreateProgram
#define glCreateShader ::gnomon::engine::gl::functions.CreateShader
#define glDeleteBuffers ::gnomon::engine::gl::functions.DeleteBuffers
#define glDeleteProgram ::gnomon::engine::gl::functions.DeleteProgram
#define glDeleteShader ::gnomon::engine::gl::functions.DeleteShader
#define glDeleteTextures ::gnomon::engine::gl::functions.DeleteTextures
#define glDeleteVertexArrays ::gnomon::engine::gl::functions.DeleteVertexArrays
#define glDetachShader ::gnomon::engine::gl::functions.DetachShader
#define glDisable ::gnomon::engine::gl::functions.Disable
#define glDrawArrays ::gnomon::engine::gl::functions.DrawArrays
#define glDrawElements ::gnomon::engine::gl::functions.DrawElements
#define glDrawElementsBaseVertex ::gnomon::engine::gl::functions.DrawElementsBaseVertex
#define glEnable ::gnomon::engine::gl::functions.Enable
#define glEnableVertexAttribArray ::gnomon::engine::gl::functions.EnableVertexAttribArray
#define glFinish ::gnomon::engine::gl::functions.Finish
#define glGenBuffers ::gnomon::engine::gl::functions.GenBuffers
#define glGenTextures ::gnomon::engine::gl::functions.GenTextures
#define glGenVertexArrays ::gnomon::engine::gl::functions.GenVertexArrays
#define glGetAttribLocation ::gnomon::engine::gl::functions.GetAttribLocation
#define glGetError ::gnomon::engine::gl::functions.GetError
#define glGetIntegerv ::gnomon::engine::gl::functions.GetIntegerv
#define glGetProgramInfoLog ::gnomon::engine::gl::functions.GetProgramInfoLog
#define glGetProgramiv ::gnomon::engine::gl::functions.GetProgramiv
#define glGetShaderInfoLog ::gnomon::engine::gl::functions.GetShaderInfoLog
#define glGetShaderiv ::gnomon::engine::gl::functions.GetShaderiv
#define glGetString ::gnomon::engine::gl::functions.GetString
#define glGetStringi ::gnomon::engine::gl::functions.GetStringi
#define glGetUniformLocation ::gnomon::engine::gl::functions.GetUniformLocation
#define glIsEnabled ::gnomon::engine::gl::functions.IsEnabled
#define glLinkProgram ::gnomon::engine::gl::functions.LinkProgram
#define glMapBufferRange ::gnomon::engine::gl::functions.MapBufferRange
#define glPixelStorei ::gnomon::engine::gl::functions.PixelStorei
#define glPolygonMode ::gnomon::engine::gl::functions.PolygonMode
#define glReadPixels ::gnomon::engine::gl::functions.ReadPixels
#define glScissor ::gnomon::engine::gl::functions.Scissor
#define glShaderSource ::gnomon::engine::gl::functions.ShaderSource
#define glTexImage2D ::gnomon::engine::gl::functions.TexImage2D
#define glTexParameteri ::gnomon::engine::gl::functions.TexParameteri
#define glTexSubImage2D ::gnomon::engine::gl::functions.TexSubImage2D
#define glUniform1i ::gnomon::engine::gl::functions.Uniform1i
#define glUniformMatrix4fv ::gnomon::engine::gl::functions.UniformMatrix4fv
#define glUnmapBuffer ::gnomon::engine::gl::functions.UnmapBuffer
#define glUseProgram ::gnomon::engine::gl::functions.UseProgram
#define glVertexAttribPointer ::gnomon::engine::gl::functions.VertexAttribPointer
#define glViewport ::gnomon::engine::gl::functions.Viewport
// clang-format on
