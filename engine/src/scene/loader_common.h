#pragma once
// What the glTF and OBJ loaders share: file reading, the one-line error convention, the
// closed-mesh decision and the checks every loaded mesh goes through.

#include <cstddef>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <new>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "gnomon/engine/scene.h"
#include "gnomon/engine/scene_loader.h"

namespace gnomon::engine::detail {

/// Thrown inside a loader for input it cannot use; the loader's entry point catches it and
/// turns it into LoadResult::error as "<file>: <reason>". Never escapes the loader.
struct LoadFailure {
    std::string reason;
};

/// The whole file, or LoadFailure ("cannot open file: ...", "file is empty").
std::vector<std::uint8_t> readFileBytes(const std::filesystem::path& path);

/// Collapses a multi-line library message into one line ("a; b").
std::string singleLine(const std::string& text);

/// Appends each non-empty line of a library's warning text to `warnings`, prefixed.
void appendWarningLines(const std::string& text, const std::string& prefix,
                        std::vector<std::string>& warnings);

/// Sets mesh.closed: forced by `closure` if it is not kAuto, else the asset's own statement
/// (`assetClosed`) if it has one, else the edge-manifold check.
void decideClosure(Mesh& mesh, ClosureOverride closure, std::optional<bool> assetClosed);

/// Number of positions with a NaN or infinite coordinate.
std::size_t countNonFinitePositions(const Mesh& mesh);

/// The checks and notes every loader ends with: warns about non-finite vertices (the module
/// skips their triangles) and fills `result.ok`.
void finishScene(LoadResult& result);

/// Runs `body` and converts LoadFailure and library exceptions into an error naming `path`.
template <class Body>
LoadResult runLoader(const std::filesystem::path& path, Body&& body) {
    LoadResult result;
    std::string reason;
    try {
        body(result);
        finishScene(result);
        return result;
    } catch (const LoadFailure& failure) {
        reason = failure.reason;
    } catch (const std::bad_alloc&) {
        reason = "out of memory while loading";
    } catch (const std::exception& e) {
        reason = std::string("unexpected error: ") + e.what();
    } catch (...) {
        reason = "unexpected error";
    }
    LoadResult failed;
    failed.ok = false;
    failed.error = path.string() + ": " + singleLine(reason);
    failed.warnings = std::move(result.warnings);
    return failed;
}

}  // namespace gnomon::engine::detail
