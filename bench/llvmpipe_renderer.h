#pragma once
// The rasterising side, inside an llvmpipe child process: an OSMesa OpenGL 3.3 core context
// that renders the benchmark view with a depth buffer (eye visibility) and with a 2048^2-per-face
// cube shadow map for the point light. Every phase ends in glFinish so its time is its own.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "gnomon/camera.h"
#include "phase_times.h"

namespace gnomon::bench {

/// Everything the child needs of a scene.
struct RasterScene {
    gnomon::Camera camera;
    glm::vec3 lightPosition{0.0f};
    glm::vec3 lightColor{1.0f};
    glm::vec3 boundsMin{0.0f}, boundsMax{0.0f};
    std::uint32_t shadowMapSize = 2048;
    /// 3 vertices per triangle; the first closedTriangles are closed (back-face culled in the
    /// eye passes, front-face culled in the shadow passes, Gnomon's paper 5.2 rule), the rest
    /// two-sided.
    std::vector<glm::vec3> positions;
    std::uint64_t closedTriangles = 0;
    /// The alpha-tested triangles come last (two-sided, never culled), grouped by mask:
    /// alphaTriangles[m] of mask m, in mask order. alphaUvs holds 3 texture coordinates per
    /// vertex of them; each mask is maskWidth[m] x maskHeight[m] texels of maskTexels (masks in
    /// order, rows from v = 0), solid where alpha >= maskCutoff[m] * 255. Empty: all opaque.
    std::vector<std::uint64_t> alphaTriangles;
    std::vector<glm::vec2> alphaUvs;
    std::vector<std::uint32_t> maskWidth, maskHeight;
    std::vector<float> maskCutoff;
    std::vector<std::uint8_t> maskTexels;
};

class LlvmpipeRenderer {
public:
    LlvmpipeRenderer();
    ~LlvmpipeRenderer();
    LlvmpipeRenderer(const LlvmpipeRenderer&) = delete;
    LlvmpipeRenderer& operator=(const LlvmpipeRenderer&) = delete;

    /// Creates the OSMesa context (LP_NUM_THREADS must be set before: Mesa reads it once per
    /// process). False with `error` set if OSMesa or GL 3.3 core is unavailable.
    bool createContext(std::string& error);
    std::string rendererName() const;  ///< GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"

    /// Takes the scene and sizes the framebuffers; false with `error` on a GL failure.
    bool setScene(RasterScene scene, std::string& error);

    /// One frame: upload, depth pass; in hard mode also the six shadow faces and the
    /// shadow-map lookup pass.
    PhaseTimes frame(Mode mode);

    /// After a hard frame: the shadow mask of the view, row 0 at the top, 255 lit, 0 shadowed
    /// (or facing away), 128 background.
    std::vector<std::uint8_t> readMask();

private:
    struct Gl;
    std::unique_ptr<Gl> gl_;
};

}  // namespace gnomon::bench
