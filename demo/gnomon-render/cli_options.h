#pragma once
// gnomon-render's command line (CONTRACT.md): parsed with CLI11, every value validated here so
// that a bad one is reported as one line naming the flag and the value.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "gnomon/engine/scene.h"
#include "light_spec.h"

namespace gnomon::demo {

enum class ShadowRequest { kOff, kHard, kSoft };

/// Everything the command line says; unset optionals mean "take the default".
struct RenderOptions {
    std::filesystem::path scene;  ///< empty: the default assets/courtyard.glb
    std::uint32_t width = 1920;
    std::uint32_t height = 1200;
    std::optional<glm::vec3> eye, target, up;
    std::optional<float> fovYDegrees;     ///< vertical, degrees, in (0, 180)
    std::vector<std::string> lightTexts;  ///< each --light as given, parallel to lights
    std::vector<LightSpec> lights;        ///< empty: the default light
    ShadowRequest shadows = ShadowRequest::kHard;
    std::uint32_t samples = 8;  ///< soft-shadow rays per pixel
    std::uint32_t threads = 0;  ///< 0: hardware threads
    std::uint32_t frames = 1;
    /// Extension: the time, in seconds, at which the scene's glTF animations are posed (each
    /// looped on its own duration); unset: the scene as loaded, no animation sampled.
    std::optional<double> timeSeconds;
    std::optional<std::uint32_t> tileSize;        ///< eye tile edge, pixels
    std::optional<std::uint32_t> cubeResolution;  ///< cells per cube-face edge (point lights)
    std::optional<std::uint32_t> spotResolution;  ///< cells per edge of a spot light's grid
    std::optional<std::uint32_t> softResolution;  ///< cells per face edge of area-light grids
    std::optional<std::uint32_t> softSlices;      ///< depth slices of area-light grids
    std::optional<std::uint32_t> softSeed;        ///< soft-shadow sample scramble seed
    bool fixedLightRes = false;    ///< point and spot grids at exactly the given resolutions
    bool denoise = false;          ///< edge-aware filter of the soft visibility
    bool temporal = false;         ///< accumulate soft visibility over still frames
    bool softRegularGrid = false;  ///< measure the same rays in a regular grid (paper Table 5)
    /// Which meshes count as closed: the edge-manifold check (auto) or forced for all.
    engine::ClosureOverride closure = engine::ClosureOverride::kAuto;
    std::filesystem::path outColor, outDepth, outMask;  ///< empty: not written
    bool json = false;
};

/// What main should do after parsing.
struct ParseOutcome {
    enum class Action { kRun, kExit };
    Action action = Action::kRun;
    int exitCode = 0;      ///< for kExit: 0 after --help, 1 for bad input
    std::string message;   ///< for kExit with exitCode != 0: the one stderr line (no newline)
    std::string helpText;  ///< for --help: what goes to stdout
    RenderOptions options;
};

inline constexpr int kExitBadInput = 1;
inline constexpr int kExitUnsupported = 2;
inline constexpr std::uint32_t kMaxImageEdge = 16384;
inline constexpr std::uint32_t kMaxThreads = 1024;

/// Parses and validates argv. Never throws, never prints.
ParseOutcome parseCommandLine(int argc, const char* const* argv);

/// Options that parse but are not implemented: the one stderr line for exit status 2, or ""
/// when everything asked for is supported (today every option is).
std::string unsupportedRequest(const RenderOptions& options);

}  // namespace gnomon::demo
