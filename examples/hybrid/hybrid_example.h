#pragma once
// The whole example, callable from main() and from the test: load a scene through the engine,
// rasterize it with OpenGL, get Gnomon's shadow masks for that depth buffer, shade with them,
// and measure them against the full Gnomon frame of the same view.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "depth_precision.h"
#include "gnomon/frame_output.h"
#include "gnomon/light.h"
#include "mask_agreement.h"

namespace gnomon::example {

struct ExampleOptions {
    std::filesystem::path scene;  ///< .glb, .gltf or .obj
    std::uint32_t width = 960, height = 600;
    /// The OpenGL projection's planes; the courtyard's own glTF camera uses 0.05 and 200.
    float nearPlane = 0.05f, farPlane = 200.0f;
    std::uint32_t threads = 0;        ///< job system threads; 0: hardware threads
    std::filesystem::path hybridPng;  ///< the OpenGL image shaded with the masks, or empty
    std::filesystem::path gnomonPng;  ///< the full Gnomon frame, or empty
};

struct ExampleResult {
    std::string error;  ///< one line; empty on success
    std::string renderer;
    std::size_t triangles = 0;
    std::vector<Light> lights;
    DepthPrecision depth;          ///< OpenGL's stored depth against the exact plane depth
    MaskAgreement engineNormals;   ///< masks from depth + the surface pass's normals
    MaskAgreement derivedNormals;  ///< masks from depth alone (normals from the neighbourhood)
    FrameStats hybridStats, fullStats;
    std::string hybridMessage;  ///< RenderResult::message of the hybrid frame
};

ExampleResult runHybridExample(const ExampleOptions& options);

}  // namespace gnomon::example
