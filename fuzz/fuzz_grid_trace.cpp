// libFuzzer target: grid build and trace on fuzzer-chosen triangles, closed boxes, lights,
// camera and grid settings, checked against the brute-force reference under the tie policy
// of tests/shadows/tie_policy.h. Coordinates come from a lattice of step 1/8 in [-16, 16), so
// coincidences the float code must get right (shared edges and vertices, coplanar overlaps,
// lights and eyes in planes) are common. One mode byte switches to raw float coordinates
// (NaN, infinity, 1e38): those frames are checked for invariants only (no crash, a clear
// status, valid mask values), since the reference cannot rule on them.
//
// Abort on: a mismatch beyond ties; an invalid mask value; a background pixel with a mask
// other than 128; a failed frame without a kInvalidArgument and a message.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <span>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "brute_force_tracer.h"
#include "frame_compare.h"
#include "gnomon/shadow_system.h"
#include "test_scenes.h"
#include "tie_policy.h"

namespace {

using namespace gnomon;
using namespace gnomon::testing;

class Bytes {
public:
    Bytes(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
    std::uint8_t next() { return at_ < size_ ? data_[at_++] : 0; }
    bool done() const { return at_ >= size_; }
    float lattice() { return float(std::int8_t(next())) / 8.0f; }
    float raw() {
        std::uint32_t bits = 0;
        for (int i = 0; i < 4; ++i)
            bits = bits << 8 | next();
        float f;
        std::memcpy(&f, &bits, sizeof f);
        return f;
    }
    glm::vec3 vec(bool rawFloats) {
        if (rawFloats) return {raw(), raw(), raw()};
        const float x = lattice(), y = lattice();
        return {x, y, lattice()};
    }

private:
    const std::uint8_t* data_;
    std::size_t size_, at_ = 0;
};

[[noreturn]] void fail(const std::string& what) {
    std::fprintf(stderr, "fuzz_grid_trace: %s\n", what.c_str());
    std::abort();
}

bool inside(const glm::vec3& p, const glm::vec3& centre, const glm::vec3& half) {
    const glm::vec3 d = glm::abs(p - centre);
    const float margin = 1e-3f;  // on a wall is not inside, but too close to call
    return d.x < half.x + margin && d.y < half.y + margin && d.z < half.z + margin;
}

void checkInvariants(const ModuleFrame& m, std::size_t lights, std::size_t triangles) {
    if (!m.result.ok()) {
        if (m.result.status != Status::kInvalidArgument || m.result.message.empty())
            fail("frame failed without a clear reason: " + m.result.message);
        return;
    }
    if (m.stats.skippedTriangles > triangles) fail("more triangles skipped than given");
    const std::size_t n = m.ids.size();
    for (std::size_t i = 0; i < n; ++i) {
        const bool background = m.ids[i] == kNoTriangle;
        if (!background && m.ids[i] >= triangles) fail("triangle id out of range");
        if (background != (std::isinf(m.depth[i]) && m.depth[i] > 0.0f))
            fail("depth and id disagree about the background");
        for (std::size_t l = 0; l < lights; ++l) {
            const std::uint8_t v = m.masks[l * n + i];
            if (v != 0 && v != 128 && v != 255) fail("mask value not 0/128/255");
            if (background != (v == 128)) fail("mask 128 exactly on the background");
        }
    }
}

// A tie the reference does not name (found by this fuzzer): the eye lies on the hit
// triangle. The reference's t > 0 holds by a rounding (a hit at ~1e-16), where the module
// clips the triangle at its near plane. Such pixels take the reference's answer here (in every
// output) so that the comparison judges the rest. (Two more classes it found are now named by
// the reference itself: a near miss just behind the hit, and OriginView::missDistance for a
// triangle with a vertex behind the ray's origin; see tests/reference.)
ModuleFrame excuseUnnamedTies(const reference::Frame& ref, const ModuleFrame& m,
                              std::size_t lightCount) {
    ModuleFrame out = m;
    const std::size_t n = m.ids.size();
    for (std::size_t i = 0; i < n; ++i) {
        const reference::EyeHit& h = ref.eye[i];
        if (m.ids[i] == h.triangle || isEyeTie(h)) continue;
        const bool eyeOnIt = h.hit() && h.distance < 1e-9 * (1.0 + glm::length(ref.camera.eye));
        if (!eyeOnIt) continue;
        out.ids[i] = h.triangle;
        out.depth[i] = float(h.distance);
        for (std::size_t l = 0; l < lightCount; ++l)
            out.masks[l * n + i] = reference::maskValue(h, ref.shadows[l][i]);
    }
    return out;
}

// The shadow ray's counterpart of a near miss just behind the hit: the reference counts near
// misses of triangles crossed between the light and P only, so one just behind P (within
// kEndTie of the segment) that the segment grazes (within the edge tie) is a tie it does not
// name. The pixel takes the reference's answer.
template <class View, class Ray>
bool grazesJustBehind(const View& view, std::uint32_t hitTriangle, const Ray& ray, double tie) {
    for (std::size_t k = 0; k < view.size(); ++k) {
        if (k == hitTriangle) continue;
        const reference::LineTest t = view.test(k, ray);
        if (std::abs(t.edge) < tie && t.t >= 1.0 && t.t < 1.0 + kEndTie) return true;
    }
    return false;
}

// A sun's edge test against an occluder crossed upstream of the point, closer to the ray than
// the module's rounding of that test can decide (kSunEdgeRounding x the occluder's largest
// coordinate, on top of the shadow tie, both absolute): a tie the reference does not name (its
// sun margins are relative to the scene, its tie to the point). The pixel takes its answer.
bool sunEdgeWithinRounding(const reference::ParallelView& view, const reference::Triangles& tris,
                           std::uint32_t hitTriangle, const glm::dvec3& p, double tie) {
    for (std::size_t k = 0; k < view.size(); ++k) {
        if (k == hitTriangle) continue;
        const reference::LineTest t = view.test(k, p);
        if (!(t.t > 0.0 && t.t < 1.0)) continue;  // crossed between the light and p only
        double maxAbs = 0.0;
        for (int v = 0; v < 3; ++v) {
            const glm::dvec3 a = glm::abs(tris.vertex(k, v));
            maxAbs = std::max(maxAbs, std::max(a.x, std::max(a.y, a.z)));
        }
        if (std::abs(t.edge) * view.scale() < tie * view.scale() + kSunEdgeRounding * maxAbs)
            return true;
    }
    return false;
}

void excuseUnnamedShadowTies(const TestScene& scene, const reference::Frame& ref,
                             std::span<const Light> lights, ModuleFrame& m) {
    const reference::Triangles tris = reference::toDouble(scene.input());
    const std::size_t n = m.ids.size();
    for (std::size_t l = 0; l < lights.size(); ++l) {
        const Light& light = lights[l];
        const bool sun = light.type == LightType::kDirectional;
        const reference::OriginView fromPoint(tris, glm::dvec3(light.position));
        const reference::ParallelView fromSun(tris, glm::dvec3(light.direction),
                                              reference::sceneScale(tris));
        for (std::size_t i = 0; i < n; ++i) {
            const reference::EyeHit& h = ref.eye[i];
            const reference::ShadowHit& sh = ref.shadows[l][i];
            if (!h.hit() || m.ids[i] != h.triangle) continue;
            const std::uint8_t want = reference::maskValue(h, sh);
            if (m.masks[l * n + i] == want || isShadowTie(h, sh, ref.camera.eye, light)) continue;
            const double tie =
                kShadowTie * shadowUncertainty(h, sh, ref.camera.eye, glm::dvec3(light.position));
            const bool grazes = sun ? grazesJustBehind(fromSun, h.triangle, h.point, tie)
                                    : grazesJustBehind(fromPoint, h.triangle,
                                                       h.point - glm::dvec3(light.position), tie);
            // The sun's tie as shadowTieKind takes it (no light position).
            const double sunTie =
                kShadowTie * shadowUncertainty(h, sh, ref.camera.eye, glm::dvec3(0.0));
            if (grazes ||
                (sun && sunEdgeWithinRounding(fromSun, tris, h.triangle, h.point, sunTie)))
                m.masks[l * n + i] = want;
        }
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    Bytes in(data, size);
    Camera cam;
    cam.width = 1 + in.next() % 24;
    cam.height = 1 + in.next() % 24;
    Options options;
    options.eyeTileSize = 4 + in.next() % 61;
    options.cubeFaceResolution = 1 + in.next() % 24;
    options.spotResolution = 1 + in.next() % 24;
    options.directionalResolution = 1 + in.next() % 24;
    const std::uint8_t mode = in.next();
    const bool rawFloats = (mode & 0x80) != 0;

    std::vector<Light> lights(1 + in.next() % 3);
    for (Light& l : lights) {
        const std::uint8_t kind = in.next() % 3;
        l.type = kind == 0   ? LightType::kPoint
                 : kind == 1 ? LightType::kSpot
                             : LightType::kDirectional;
        l.position = in.vec(rawFloats);
        l.direction = in.vec(rawFloats);
        if (l.direction == glm::vec3(0.0f)) l.direction = {0, -1, 0};
        l.coneAngleDegrees = float(1 + in.next() % 170);
    }
    cam.eye = in.vec(rawFloats);
    cam.target = in.vec(rawFloats);
    cam.fovYDegrees = float(5 + in.next() % 150);

    TestScene scene;
    bool eyeInsideClosed = false;
    for (int b = in.next() % 3; b > 0; --b) {
        const glm::vec3 centre = in.vec(false);
        const glm::vec3 half(0.25f + float(in.next() % 16) / 8.0f,
                             0.25f + float(in.next() % 16) / 8.0f,
                             0.25f + float(in.next() % 16) / 8.0f);
        scene.add(transformed(box(half), glm::translate(glm::mat4(1.0f), centre)), true);
        eyeInsideClosed = eyeInsideClosed || inside(cam.eye, centre, half);
    }
    for (int t = 0; t < 64 && !in.done(); ++t) {
        const glm::vec3 a = in.vec(rawFloats), b = in.vec(rawFloats), c = in.vec(rawFloats);
        scene.positions.insert(scene.positions.end(), {a, b, c});
        scene.flags.push_back(0);
    }

    SerialScheduler serial;
    const ModuleFrame m = renderWithModule(scene.input(), cam, lights, options, serial);
    checkInvariants(m, lights.size(), scene.triangleCount());
    // The reference rules only on lattice scenes with a valid camera and the eye outside every
    // closed box (from inside, the module's front-face culling of casters does not shadow
    // receivers inside the box: docs/robustness.md).
    if (rawFloats || eyeInsideClosed || !m.result.ok()) return 0;
    const reference::Frame ref =
        reference::renderFrame(reference::toDouble(scene.input()), cam, lights, 1);
    if (ref.eye.size() != m.ids.size()) return 0;  // the reference rejects the camera
    ModuleFrame judged = excuseUnnamedTies(ref, m, lights.size());
    excuseUnnamedShadowTies(scene, ref, lights, judged);
    std::vector<Tally> tallies = {compareEye(ref, judged)};
    tallies.back().label = "eye";
    for (std::size_t l = 0; l < lights.size(); ++l) {
        tallies.push_back(compareMask(ref, judged, l, lights[l]));
        tallies.back().label = "mask of light " + std::to_string(l);
    }
    for (const Tally& t : tallies) {
        if (t.beyondTies == 0) continue;
        std::string detail = t.summary();
        for (const std::string& b : t.beyond)
            detail += "\n  " + b;
        // GNOMON_FUZZ_DISAGREEMENTS=report: print and go on (scripts/run-sanitizers.sh, so a
        // short CI run fails on crashes, sanitizer reports and broken invariants only; the
        // known classes of reference blind spots are in docs/robustness.md).
        static const bool reportOnly = [] {
            const char* v = std::getenv("GNOMON_FUZZ_DISAGREEMENTS");
            return v && std::string(v) == "report";
        }();
        if (!reportOnly) fail("module and reference disagree beyond ties: " + detail);
        static int reported = 0;
        if (reported++ < 20)
            std::fprintf(stderr, "fuzz_grid_trace: disagreement (reported, not fatal): %s\n",
                         detail.c_str());
    }
    return 0;
}
