#pragma once
// The example's stand-in for an engine's GPU renderer: OpenGL 3.3 core through OSMesa
// (headless). A surface pass writes the depth buffer (GL_DEPTH_COMPONENT32F), flat geometric
// normals (RGBA32F) and triangle ids (R32UI) into a framebuffer object; a shading pass draws
// the scene again over that depth and lights it with the shadow masks Gnomon returned.

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "gnomon/frame_output.h"
#include "gnomon/light.h"
#include "gnomon/triangle_input.h"

namespace gnomon::example {

/// What the surface pass read back, OpenGL's rows (row 0 at the bottom).
struct SurfaceBuffers {
    std::vector<float> depth;        ///< width * height window-space depths, 1 on background
    std::vector<float> normals;      ///< width * height RGBA: the geometric normal, then 0
    std::vector<std::uint32_t> ids;  ///< width * height input triangle ids, kNoTriangle
};

class GlRaster {
public:
    /// A headless context and the framebuffers for a width x height view; null with `error`.
    static std::unique_ptr<GlRaster> create(std::uint32_t width, std::uint32_t height,
                                            std::string& error);
    ~GlRaster();
    GlRaster(const GlRaster&) = delete;
    GlRaster& operator=(const GlRaster&) = delete;

    /// GL_VERSION and GL_RENDERER.
    std::string rendererName() const;

    /// Uploads the triangles as Gnomon sees them: closed opaque ones back-face culled, the
    /// others two-sided, alpha-tested ones cut out at the nearest texel with wrap-around
    /// (TriangleInput's rule). "" on success.
    std::string upload(const TriangleInput& triangles);

    /// The surface pass from `viewProjection` (an OpenGL projection times view), read back.
    void drawSurfaces(const glm::mat4& viewProjection, SurfaceBuffers& out);

    /// The shading pass over the last surface pass's depth: per pixel albedo times (ambient +
    /// the sum over lights whose mask says lit of colour * max(0, N.L)), tone-mapped by
    /// `toneScale` and sRGB-encoded, like the module's own shading. `masks` holds
    /// lights.size() images of width * height bytes, row 0 at the bottom. At most kMaxLights.
    /// Writes RGBA8 rows top first into `rgba`.
    std::string shade(const glm::mat4& viewProjection, const glm::vec3& eye,
                      std::span<const Light> lights, const std::uint8_t* masks, float ambient,
                      float toneScale, std::vector<std::uint8_t>& rgba);

    static constexpr std::size_t kMaxLights = 8;

private:
    GlRaster() = default;
    struct State;
    std::unique_ptr<State> state_;
};

}  // namespace gnomon::example
