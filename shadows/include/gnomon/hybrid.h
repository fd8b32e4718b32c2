#pragma once
// Hybrid mode: the engine rasterizes the view itself and gives Gnomon its depth buffer (and
// optionally its normals); Gnomon traces only the shadow rays, one per surface pixel and light,
// and returns a shadow mask per light for the engine's own shading pass
// (ShadowSystem::renderShadowMasks). Masks are hard shadows in every ShadowMode but kOff (an
// area light's are those of the point at its centre); kOff gives the facing, cone and range
// tests alone.

#include <cstddef>
#include <cstdint>
#include <span>

#include <glm/mat4x4.hpp>

#include "gnomon/camera.h"
#include "gnomon/light.h"
#include "gnomon/mesh_input.h"
#include "gnomon/triangle_input.h"

namespace gnomon {

/// What the values of a depth buffer mean.
enum class DepthEncoding {
    /// OpenGL window-space depth in [0, 1] (glDepthRange(0, 1)) of a standard perspective
    /// projection (glm::perspective / gluPerspective: right-handed, clip z in [-w, w]) with
    /// DepthBuffer::nearPlane and farPlane, stored as float (GL_DEPTH_COMPONENT32F read back with
    /// GL_FLOAT), without polygon offset. Values >= 1 (1 is the usual clear value) are
    /// background. The reconstruction assumes each value is the surface's depth at the pixel
    /// centre to within 4 ulps plus its final rounding (llvmpipe: within 3.9).
    kGlWindow,
    /// Distance from the eye along the normalised pixel ray, FrameOutput::depth's convention;
    /// +inf is background.
    kRayDistance,
};

/// An image the engine owns, camera.width x camera.height pixels: pixel (x, y) of memory row r
/// is at (const std::byte*)data + r * rowStride + x * pixelStride; no alignment is asked.
struct PixelView {
    const void* data = nullptr;
    std::size_t rowStride = 0;    ///< bytes from a row to the next; 0: width * pixelStride
    std::size_t pixelStride = 0;  ///< bytes from a pixel to the next; 0: the element's size
    /// Memory row 0 is the image's bottom row (OpenGL's glReadPixels), not its top.
    bool bottomRowFirst = false;
};

/// The engine's depth buffer: one float per pixel, sampled at pixel centres (single-sampled: a
/// multisample resolve that averages depths is no surface's depth).
struct DepthBuffer {
    PixelView pixels;
    DepthEncoding encoding = DepthEncoding::kGlWindow;
    float nearPlane = 0.1f;   ///< kGlWindow: the projection's near plane distance, > 0
    float farPlane = 100.0f;  ///< kGlWindow: the projection's far plane distance, > near
};

/// Everything one hybrid frame is traced from.
struct HybridInput {
    /// The geometry the engine rasterized (the shadow casters), as in FrameInput: `triangles`
    /// followed by every mesh's.
    TriangleInput triangles;
    std::span<const MeshInput> meshes;
    /// The view the depth buffer was rendered with, same convention as FrameInput::camera
    /// (cameraFromGlMatrices converts an OpenGL view and projection); width and height are the
    /// depth buffer's size.
    Camera camera;
    std::span<const Light> lights;
    DepthBuffer depth;  ///< required
    /// Optional world-space geometric normals, three floats (x, y, z) per pixel; any length and
    /// either side (each is normalised and turned towards the eye). They make the masks match
    /// a full Gnomon frame's; interpolated shading normals would tilt the facing test. Null, or a
    /// zero or non-finite normal at a pixel: the normal of the depth neighbourhood (the plane
    /// through the pixel and, in x and in y, whichever neighbour has the smaller depth jump).
    PixelView normals;
};

/// Caller-owned output of a hybrid frame.
struct HybridOutput {
    /// lightCount * width * height bytes, light i at offset i * width * height, the values of
    /// FrameOutput::masks: 255 lit, 0 shadowed (or facing away, outside a spot cone or beyond
    /// the light's range), 128 where the depth says background. May be null (statistics only).
    std::uint8_t* masks = nullptr;
    /// Row 0 of each mask is the image's bottom row (ready for glTexImage2D), not its top.
    bool bottomRowFirst = false;
};

/// An OpenGL camera in Gnomon's terms: view = lookAt(eye, target, up) and projection =
/// perspective(fovY, width / height, near, far) give back those values (up comes back
/// orthogonalised). False, with nothing written, unless `view` is a rigid transform and
/// `projection` a symmetric right-handed OpenGL perspective whose aspect ratio is width / height
/// (no jitter, skew or oblique near plane: the pixel rays would differ). Near and far are what
/// DepthBuffer needs for kGlWindow.
bool cameraFromGlMatrices(const glm::mat4& view, const glm::mat4& projection, std::uint32_t width,
                          std::uint32_t height, Camera& camera, float& nearPlane, float& farPlane);

}  // namespace gnomon
