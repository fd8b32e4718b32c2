#pragma once
// Loading another scene while the walkthrough runs (issue 9: bad input keeps the last good
// state). Everything that can fail happens in prepareScene(), before the walkthrough touches
// anything it shows: reading the file through the engine's glTF/OBJ loaders and rejecting a
// scene with no triangles. What comes back is either one error line naming the file, or a scene
// ready to swap in with the view and the light placement that go with it. No Dear ImGui here:
// the panel only asks, the walkthrough applies (tests/present run it headless).

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "gnomon/camera.h"
#include "gnomon/engine/scene.h"
#include "gnomon/light.h"
#include "light_rig.h"

namespace gnomon::walkthrough {

/// A scene that loaded and has triangles, with what the walkthrough needs to show it.
struct PreparedScene {
    /// On the heap: the trace session and the prop animator refer to it across moves.
    std::unique_ptr<engine::Scene> scene;
    std::string name;       ///< the file name, for the panel and the report
    engine::Bounds bounds;  ///< world bounds in the stored (rest) pose, never empty
    std::size_t triangles = 0;
    /// The scene's first glTF camera, else a view of its bounds from outside (as gnomon-render
    /// picks without camera flags). Its width and height are the frame's, set per frame.
    gnomon::Camera view;
    std::string viewSource;  ///< "the scene's camera" or "a view of its bounds"
};

/// The outcome of one load attempt.
struct SceneLoadAttempt {
    std::string path;                    ///< as asked
    std::optional<PreparedScene> scene;  ///< set when the load succeeded
    /// One line naming the file and the reason when `scene` is empty: the loader's own
    /// ("x.glb: accessor 3: ..."), or "x.obj: the scene has no triangles to render" (with the
    /// loader's first warning, which usually says why).
    std::string error;
    /// The loader's non-fatal notes (skipped primitives and the like), counted as gnomon-render
    /// counts them; kept on failure too.
    std::vector<std::string> warnings;
    bool ok() const { return scene.has_value(); }
};

/// Loads `path` (.glb, .gltf or .obj) and checks it can be shown. `fovYDegrees` is the
/// bounds view's field of view when the scene has no camera, `width` x `height` the image it
/// frames. Never throws on bad input; touches nothing but its result.
SceneLoadAttempt prepareScene(const std::filesystem::path& path, float fovYDegrees,
                              std::uint32_t width, std::uint32_t height);

/// The last scene load attempted while running, for the panel and the report.
struct SceneLoadStatus {
    bool attempted = false;
    bool ok = false;
    std::string path;   ///< as asked
    std::string error;  ///< one line naming the file, when !ok
    /// The loader's warnings (skipped items), counted; the first shown in the panel.
    std::size_t warnings = 0;
    std::string firstWarning;
    std::string viewSource;  ///< ok: "the scene's camera" or "a view of its bounds"
};

/// Where the light rig goes in a new scene: the map that takes the old scene's bounds onto the
/// new one's, p -> to + scale (p - from), with one scale for all axes (the ratio of the bounds'
/// diagonals), so that the rig's arrangement (torches low by the walls, the lamp over the
/// middle, the sun's angle) and the spot's cone survive and only the size changes.
struct RigPlacement {
    glm::vec3 from{0.0f}, to{0.0f};  ///< the old and new bounds' centres
    float scale = 1.0f;
};
RigPlacement placementBetween(const engine::Bounds& from, const engine::Bounds& to);
/// Positions mapped, lengths (area radius, edges, range) scaled, directions and colours kept.
gnomon::Light placeLight(const gnomon::Light& light, const RigPlacement& placement);
/// Every rig light's base and current value, and the torches' flame movement.
void placeRig(LightRig& rig, const RigPlacement& placement);

}  // namespace gnomon::walkthrough
