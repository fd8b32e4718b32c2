#include "gl_image_renderer.h"

#include <cstring>

#include "shader_source.h"

namespace gnomon::engine {
namespace {

// First line of a (possibly multi-line) driver log, so errors stay one line.
std::string firstLine(std::string text) {
    const std::size_t end = text.find('\n');
    if (end != std::string::npos) text.resize(end);
    return text;
}

GLuint compileShader(GLenum stage, const ShaderSource& source, std::string& error) {
    if (source.text.empty()) {
        error = source.origin + ": empty shader source";
        return 0;
    }
    const GLuint shader = glCreateShader(stage);
    const char* text = source.text.c_str();
    glShaderSource(shader, 1, &text, nullptr);
    glCompileShader(shader);
    GLint ok = GL_FALSE;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (ok != GL_TRUE) {
        std::string log(1024, '\0');
        GLsizei length = 0;
        glGetShaderInfoLog(shader, static_cast<GLsizei>(log.size()), &length, log.data());
        log.resize(static_cast<std::size_t>(length));
        error = source.origin + ": does not compile: " + firstLine(log);
        glDeleteShader(shader);
        return 0;
    }
    return shader;
}

GLuint linkProgram(GLuint vertex, GLuint fragment, std::string& error) {
    const GLuint program = glCreateProgram();
    glAttachShader(program, vertex);
    glAttachShader(program, fragment);
    glLinkProgram(program);
    glDetachShader(program, vertex);
    glDetachShader(program, fragment);
    GLint ok = GL_FALSE;
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    if (ok != GL_TRUE) {
        std::string log(1024, '\0');
        GLsizei length = 0;
        glGetProgramInfoLog(program, static_cast<GLsizei>(log.size()), &length, log.data());
        log.resize(static_cast<std::size_t>(length));
        error = "presenter shaders do not link: " + firstLine(log);
        glDeleteProgram(program);
        return 0;
    }
    return program;
}

}  // namespace

std::unique_ptr<GlImageRenderer> GlImageRenderer::create(std::string& error) {
    const ShaderSource vertexSource = loadShaderSource("fullscreen.vert");
    const ShaderSource fragmentSource = loadShaderSource("present.frag");
    const GLuint vertex = compileShader(GL_VERTEX_SHADER, vertexSource, error);
    if (vertex == 0) return nullptr;
    const GLuint fragment = compileShader(GL_FRAGMENT_SHADER, fragmentSource, error);
    if (fragment == 0) {
        glDeleteShader(vertex);
        return nullptr;
    }
    const GLuint program = linkProgram(vertex, fragment, error);
    glDeleteShader(vertex);
    glDeleteShader(fragment);
    if (program == 0) return nullptr;

    std::unique_ptr<GlImageRenderer> renderer(new GlImageRenderer());
    renderer->program_ = program;
    renderer->shaderOrigin_ = vertexSource.origin + ", " + fragmentSource.origin;
    glUseProgram(program);
    glUniform1i(glGetUniformLocation(program, "image"), 0);
    glUseProgram(0);
    glGenVertexArrays(1, &renderer->vertexArray_);
    glGenTextures(1, &renderer->texture_);
    glBindTexture(GL_TEXTURE_2D, renderer->texture_);
    // Linear filtering for a traced image smaller than the window (render scale); at equal
    // sizes every fragment samples a texel centre, so the bytes come through unchanged.
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glBindTexture(GL_TEXTURE_2D, 0);
    glGenBuffers(static_cast<GLsizei>(renderer->pixelBuffers_.size()),
                 renderer->pixelBuffers_.data());
    return renderer;
}

GlImageRenderer::~GlImageRenderer() {
    glDeleteBuffers(static_cast<GLsizei>(pixelBuffers_.size()), pixelBuffers_.data());
    glDeleteTextures(1, &texture_);
    glDeleteVertexArrays(1, &vertexArray_);
    glDeleteProgram(program_);
}

bool GlImageRenderer::upload(const std::uint8_t* rgba, std::uint32_t width, std::uint32_t height) {
    if (rgba == nullptr || width == 0 || height == 0) {
        hasImage_ = false;
        return false;
    }
    const GLsizeiptr bytes = static_cast<GLsizeiptr>(width) * height * 4;
    glBindTexture(GL_TEXTURE_2D, texture_);
    if (width != width_ || height != height_) {
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, static_cast<GLsizei>(width),
                     static_cast<GLsizei>(height), 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
        width_ = width;
        height_ = height;
    }
    const GLuint buffer = pixelBuffers_[nextBuffer_];
    nextBuffer_ = (nextBuffer_ + 1) % pixelBuffers_.size();
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, buffer);
    // Orphan then map with invalidate: if the driver still reads this buffer's old storage,
    // it hands out fresh storage instead of making us wait.
    glBufferData(GL_PIXEL_UNPACK_BUFFER, bytes, nullptr, GL_STREAM_DRAW);
    void* mapped = glMapBufferRange(GL_PIXEL_UNPACK_BUFFER, 0, bytes,
                                    GL_MAP_WRITE_BIT | GL_MAP_INVALIDATE_BUFFER_BIT);
    bool copied = false;
    if (mapped != nullptr) {
        std::memcpy(mapped, rgba, static_cast<std::size_t>(bytes));
        // GL_FALSE means the store was lost while mapped (display mode change): resend below.
        copied = glUnmapBuffer(GL_PIXEL_UNPACK_BUFFER) == GL_TRUE;
    }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);  // rows are 4 * width bytes
    if (copied) {
        // Offset 0 into the bound pixel buffer: the transfer runs from GL's copy.
        glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, static_cast<GLsizei>(width),
                        static_cast<GLsizei>(height), GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
        glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
    } else {
        // Unbound first, so the pointer is read as client memory.
        glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
        glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, static_cast<GLsizei>(width),
                        static_cast<GLsizei>(height), GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    }
    glBindTexture(GL_TEXTURE_2D, 0);
    hasImage_ = true;
    return true;
}

void GlImageRenderer::draw(std::uint32_t framebufferWidth, std::uint32_t framebufferHeight) {
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, static_cast<GLsizei>(framebufferWidth),
               static_cast<GLsizei>(framebufferHeight));
    glDisable(GL_BLEND);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_CULL_FACE);
    glDisable(GL_FRAMEBUFFER_SRGB);  // see shaders/present.frag: sRGB is encoded once, upstream
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    if (!hasImage_) return;
    glUseProgram(program_);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, texture_);
    glBindVertexArray(vertexArray_);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
    glBindTexture(GL_TEXTURE_2D, 0);
    glUseProgram(0);
}

void GlImageRenderer::readFramebuffer(std::uint32_t width, std::uint32_t height,
                                      std::vector<std::uint8_t>& rgba) {
    const std::size_t row = std::size_t{width} * 4;
    rgba.resize(row * height);
    if (rgba.empty()) return;
    glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(0, 0, static_cast<GLsizei>(width), static_cast<GLsizei>(height), GL_RGBA,
                 GL_UNSIGNED_BYTE, rgba.data());
    // GL's row 0 is the bottom; ours is the top.
    std::vector<std::uint8_t> swap(row);
    for (std::uint32_t y = 0; y < height / 2; ++y) {
        std::uint8_t* top = rgba.data() + y * row;
        std::uint8_t* bottom = rgba.data() + (height - 1 - y) * row;
        std::memcpy(swap.data(), top, row);
        std::memcpy(top, bottom, row);
        std::memcpy(bottom, swap.data(), row);
    }
}

}  // namespace gnomon::engine
