#pragma once
// Test scenes loaded from files through the host engine: the courtyard asset and the
// Stanford bunny (on a generated ground). Missing files give a reason to skip, never a failure.

#include <filesystem>
#include <optional>
#include <string>

#include "test_scenes.h"

namespace gnomon::testing {

/// A file of the source tree (tests run from the build tree).
std::filesystem::path sourcePath(const std::string& relative);

/// assets/courtyard.glb with its first glTF camera (or a view of its bounds), a point light
/// above the yard and a spot light from a corner. Empty, with `why` set, if the file is
/// missing or does not load.
std::optional<TestScene> courtyardScene(std::string& why);
/// tests/data/stanford_bunny/bunny.glb on an added ground quad, with the view and light of
/// /work/shared/scenes/INDEX.md plus a spot light.
std::optional<TestScene> bunnyScene(std::string& why);

}  // namespace gnomon::testing
