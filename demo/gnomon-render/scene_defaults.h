#pragma once
// What gnomon-render uses when the command line leaves something out: the scene file, the
// camera (the scene's first glTF camera, else a view of the bounds) and one light.

#include <filesystem>
#include <string>
#include <vector>

#include "gnomon/camera.h"
#include "gnomon/engine/scene.h"
#include "gnomon/light.h"

namespace gnomon::demo {

inline constexpr const char* kDefaultScene = "assets/courtyard.glb";

/// The scene to load: `given` if not empty, else kDefaultScene relative to the current
/// directory, else relative to `sourceDir` (so the default also works from build/).
/// `tried` receives every candidate looked at, for the error message.
std::filesystem::path resolveScenePath(const std::filesystem::path& given,
                                       const std::filesystem::path& sourceDir,
                                       std::vector<std::filesystem::path>& tried);

/// The scene's first camera: eye at its node's world translation, looking down the node's -Z
/// with the node's +Y up (glTF). Returns false when the scene has no usable camera.
bool sceneCamera(const engine::Scene& scene, gnomon::Camera& out);

/// A view of `bounds` from outside them (above, front right), looking at the centre, with the
/// bounding sphere inside both fields of view of a `width` x `height` image.
gnomon::Camera boundsCamera(const engine::Bounds& bounds, float fovYDegrees, std::uint32_t width,
                            std::uint32_t height);

/// One white point light slightly off the centre of the bounds, at 90% of their height: inside
/// the top of an enclosed courtyard, so its floor is lit. A nearly flat scene gets the light at
/// least 10% of its width above its lowest point.
gnomon::Light defaultLight(const engine::Bounds& bounds);

/// When `up` is parallel to the view direction (looking straight along it), replaces it by -Z
/// (or +Y when the view runs along Z) and returns true; otherwise changes nothing. For an up
/// that is only a default (not given with --up): the view is valid, only its roll was unset.
bool replaceParallelUp(gnomon::Camera& camera);

/// Why the camera cannot form an image (eye equals target, zero up, up parallel to the view
/// direction), or "".
std::string cameraProblem(const gnomon::Camera& camera);

}  // namespace gnomon::demo
