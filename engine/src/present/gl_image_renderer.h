#pragma once
// The GL code both presenters share: the traced image goes into a GL_RGBA8 texture through two
// pixel-unpack buffers used in turn, and is drawn with one fullscreen triangle
// (shaders/fullscreen.vert, shaders/present.frag).

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "gl_api.h"

namespace gnomon::engine {

class GlImageRenderer {
public:
    /// Needs a current OpenGL 3.3 core context with gl::functions loaded. Returns null with
    /// `error` set (shader file, compile or link log) on failure.
    static std::unique_ptr<GlImageRenderer> create(std::string& error);
    /// Deletes the GL objects: the context must still be current.
    ~GlImageRenderer();
    GlImageRenderer(const GlImageRenderer&) = delete;
    GlImageRenderer& operator=(const GlImageRenderer&) = delete;

    /// Copies the image into the next pixel buffer and starts the texture transfer from it.
    /// Filling buffer i never waits for the transfer out of buffer i - 1 (the driver may still
    /// be reading it). Resizes the texture when the image size changes. Returns false for an
    /// empty image (nothing is drawn then).
    bool upload(const std::uint8_t* rgba, std::uint32_t width, std::uint32_t height);

    /// Clears the framebuffer to black and stretches the last uploaded image over it.
    void draw(std::uint32_t framebufferWidth, std::uint32_t framebufferHeight);

    /// Reads the default framebuffer (what draw() and the UI wrote) as RGBA8 rows, top first.
    static void readFramebuffer(std::uint32_t width, std::uint32_t height,
                                std::vector<std::uint8_t>& rgba);

    /// Where the shaders came from (files, or the embedded copies).
    const std::string& shaderOrigin() const { return shaderOrigin_; }

private:
    GlImageRenderer() = default;

    GLuint program_ = 0;
    GLuint vertexArray_ = 0;  // core profiles draw nothing without a bound VAO
    GLuint texture_ = 0;
    std::array<GLuint, 2> pixelBuffers_{};
    std::size_t nextBuffer_ = 0;
    std::uint32_t width_ = 0, height_ = 0;  // texture size; 0 before the first upload
    bool hasImage_ = false;
    std::string shaderOrigin_;
};

}  // namespace gnomon::engine
