#include "frame_compare.h"

#include <cmath>
#include <cstdio>
#include <ios>
#include <sstream>

#include <gtest/gtest.h>

#include "gnomon/task_scheduler.h"
#include "tie_policy.h"

namespace gnomon::testing {

namespace {

constexpr std::size_t kMaxReported = 12;

// Keeps the first few examples of each kind, so rare kinds are not hidden by a common one.
void report(Tally& t, const std::string& line, bool depthOnly = false) {
    ++t.beyondTies;
    t.depthOnly += depthOnly;
    const std::size_t seen = depthOnly ? t.depthOnly : t.beyondTies - t.depthOnly;
    if (seen <= kMaxReported / 2) t.beyond.push_back(line);
}

std::string describeEye(const reference::EyeHit& h) {
    std::ostringstream s;
    s.precision(9);
    if (!h.hit()) {
        s << "background (edge margin " << h.edgeMargin << ")";
        return s.str();
    }
    s << "triangle " << h.triangle << " depth " << h.distance << " (edge margin " << h.edgeMargin
      << ", depth gap " << h.depthGap << " to triangle " << h.secondTriangle << ", cull margin "
      << h.cullMargin << ", |cos| " << h.grazing << ")";
    return s.str();
}

}  // namespace

ModuleFrame renderWithModule(const TriangleInput& triangles, const Camera& camera,
                             std::span<const Light> lights, const Options& options,
                             TaskScheduler& scheduler, ModuleOutputs outputs) {
    ShadowSystem system(options);
    ModuleFrame f = renderWithModule(system, triangles, camera, lights, scheduler, outputs);
    // The stats' spans point into the system, which ends here: empty rather than dangling.
    f.stats.lights = {};
    f.stats.eyeTileTriangles = {};
    return f;
}

ModuleFrame renderWithModule(ShadowSystem& system, const TriangleInput& triangles,
                             const Camera& camera, std::span<const Light> lights,
                             TaskScheduler& scheduler, ModuleOutputs outputs) {
    ModuleFrame f;
    const std::size_t n = std::size_t(camera.width) * camera.height;
    f.ids.assign(n, 0xdeadbeefu);
    f.depth.assign(n, -1.0f);
    f.masks.assign(lights.size() * n, 77);
    f.color.assign(4 * n, 0);
    FrameInput input;
    input.triangles = triangles;
    input.camera = camera;
    input.lights = lights;
    FrameOutput out;
    out.triangleIds = f.ids.data();
    out.depth = f.depth.data();
    if (outputs == ModuleOutputs::kAll) {
        out.masks = f.masks.data();
        out.color = f.color.data();
    }
    f.result = system.renderFrame(input, scheduler, out, &f.stats);
    return f;
}

std::string Tally::summary() const {
    std::ostringstream s;
    s << label << ": " << compared << " compared, " << ties << " ties (";
    s.setf(std::ios::fixed);
    s.precision(3);
    s << 100.0 * tieFraction() << "%";
    const char* sep = ": ";
    for (const auto& [kind, count] : tieKinds) {
        s << sep << kind << " " << count;
        sep = ", ";
    }
    s << "), " << mismatchesAtTies << " mismatches at ties, " << beyondTies << " beyond ties";
    if (depthOnly) s << " (" << depthOnly << " same triangle, depth only)";
    return s.str();
}

Tally compareEye(const reference::Frame& ref, const ModuleFrame& module) {
    Tally t;
    const std::uint32_t w = ref.camera.width;
    for (std::size_t i = 0; i < ref.eye.size(); ++i) {
        const reference::EyeHit& h = ref.eye[i];
        ++t.compared;
        const char* kind = eyeTieKind(h);
        const bool tie = kind != nullptr;
        if (tie) {
            ++t.ties;
            ++t.tieKinds[kind];
        }
        const std::uint32_t id = module.ids[i];
        const double depth = module.depth[i];
        bool same = id == h.triangle;
        bool depthTie = false;
        if (same && h.hit()) {
            same = std::abs(depth - h.distance) <= kDepthTolerance * h.distance;
            depthTie = h.grazing < kGrazingTie;
        } else if (same) {
            same = std::isinf(depth) && depth > 0.0;
        }
        if (same) continue;
        if (tie || depthTie) {
            ++t.mismatchesAtTies;
            continue;
        }
        std::ostringstream s;
        s.precision(9);
        s << "pixel (" << i % w << ", " << i / w << "): module triangle "
          << (id == kNoTriangle ? std::string("none") : std::to_string(id)) << " depth " << depth
          << "; reference " << describeEye(h);
        report(t, s.str(), id == h.triangle);
    }
    return t;
}

Tally compareMask(const reference::Frame& ref, const ModuleFrame& module, std::size_t lightIndex,
                  const Light& light) {
    Tally t;
    const std::uint32_t w = ref.camera.width;
    const std::size_t n = ref.eye.size();
    const std::vector<reference::ShadowHit>& shadows = ref.shadows[lightIndex];
    for (std::size_t i = 0; i < n; ++i) {
        const reference::EyeHit& h = ref.eye[i];
        const std::uint8_t got = module.masks[lightIndex * n + i];
        if (module.ids[i] != h.triangle) {
            // The mask belongs to another surface: fine only where the eye ray itself is a tie.
            ++t.compared;
            if (const char* kind = eyeTieKind(h)) {
                ++t.ties;
                ++t.mismatchesAtTies;
                ++t.tieKinds[std::string("eye ") + kind];
            } else {
                std::ostringstream s;
                s << "pixel (" << i % w << ", " << i / w << "): eye mismatch beyond ties, module "
                  << "triangle " << module.ids[i] << ", reference " << describeEye(h);
                report(t, s.str());
            }
            continue;
        }
        if (!h.hit()) {
            if (got != 128) {
                std::ostringstream s;
                s << "pixel (" << i % w << ", " << i / w << "): background, module mask "
                  << int(got);
                report(t, s.str());
            }
            continue;
        }
        ++t.compared;
        const reference::ShadowHit& sh = shadows[i];
        const char* kind = shadowTieKind(h, sh, ref.camera.eye, light);
        const bool tie = kind != nullptr;
        if (tie) {
            ++t.ties;
            ++t.tieKinds[kind];
        }
        const std::uint8_t want = reference::maskValue(h, sh);
        if (got == want) continue;
        if (tie) {
            ++t.mismatchesAtTies;
            continue;
        }
        std::ostringstream s;
        s.precision(9);
        s << "pixel (" << i % w << ", " << i / w << ") triangle " << h.triangle << " at ("
          << h.point.x << ", " << h.point.y << ", " << h.point.z << "): module mask " << int(got)
          << ", reference " << int(want) << " [facing away " << sh.facingAway << " margin "
          << sh.facingMargin << "; outside cone " << sh.outsideCone << " margin " << sh.coneMargin
          << "; occluded " << sh.occluded;
        if (sh.occluded) s << " by " << sh.occluder;
        s << "; edge margin " << sh.edgeMargin << "; end margin " << sh.endMargin
          << "; tie threshold "
          << kShadowTie * shadowUncertainty(h, sh, ref.camera.eye,
                                            light.type == LightType::kDirectional
                                                ? glm::dvec3(0.0)
                                                : glm::dvec3(light.position))
          << "]";
        report(t, s.str());
    }
    return t;
}

std::vector<NamedOptions> comparisonOptions() {
    std::vector<NamedOptions> out(3);
    out[0].name = "default";
    out[1].name = "coarse";
    out[1].options.eyeTileSize = 16;
    out[1].options.cubeFaceResolution = 7;
    out[1].options.spotResolution = 5;
    out[1].options.directionalResolution = 6;
    out[2].name = "single-cell";
    out[2].options.eyeTileSize = 13;
    out[2].options.cubeFaceResolution = 1;
    out[2].options.spotResolution = 1;
    out[2].options.directionalResolution = 1;
    return out;
}

namespace {

void expectMatches(const TestScene& scene, std::uint32_t width, std::uint32_t height,
                   bool shadows) {
    const reference::Triangles tris = reference::toDouble(scene.input());
    const std::span<const Light> lights(scene.lights);
    SerialScheduler serial;
    for (std::size_t v = 0; v < scene.views.size(); ++v) {
        Camera cam = scene.views[v];
        cam.width = width;
        cam.height = height;
        const reference::Frame ref =
            reference::renderFrame(tris, cam, shadows ? lights : std::span<const Light>{});
        ASSERT_EQ(ref.eye.size(), std::size_t(width) * height) << scene.name << ": bad camera";
        for (const NamedOptions& o : comparisonOptions()) {
            // Eye comparisons render without lights: visibility does not depend on them.
            const ModuleFrame m = renderWithModule(
                scene.input(), cam, shadows ? lights : std::span<const Light>{}, o.options, serial);
            ASSERT_TRUE(m.result.ok()) << scene.name << ": " << m.result.message;
            const std::string where = scene.name + " view " + std::to_string(v) + " " + o.name;
            std::vector<Tally> tallies;
            if (!shadows) {
                tallies.push_back(compareEye(ref, m));
                tallies.back().label = "[eye] " + where;
                // The same visibility from a frame given the scene's lights but only depth and
                // ids to write: it skips every shadow query and the shading.
                const ModuleFrame vis = renderWithModule(scene.input(), cam, lights, o.options,
                                                         serial, ModuleOutputs::kVisibility);
                ASSERT_TRUE(vis.result.ok()) << scene.name << ": " << vis.result.message;
                EXPECT_EQ(vis.stats.shadowQueries, 0u) << where;
                EXPECT_EQ(vis.stats.lightsTraced, 0u) << where << ": no light grid is needed";
                EXPECT_EQ(vis.stats.lightTriangleRefs, 0u) << where;
                tallies.push_back(compareEye(ref, vis));
                tallies.back().label = "[eye, visibility frame] " + where;
            } else {
                for (std::size_t l = 0; l < lights.size(); ++l) {
                    tallies.push_back(compareMask(ref, m, l, lights[l]));
                    tallies.back().label =
                        "[mask] " + where + " light " + std::to_string(l) +
                        (lights[l].type == LightType::kSpot          ? " (spot)"
                         : lights[l].type == LightType::kDirectional ? " (directional)"
                                                                     : " (point)");
                }
            }
            for (const Tally& t : tallies) {
                std::printf("%s\n", t.summary().c_str());
                std::string detail;
                for (const std::string& b : t.beyond)
                    detail += "\n  " + b;
                if (t.beyondTies > t.beyond.size()) detail += "\n  ...";
                EXPECT_EQ(t.beyondTies, 0u) << t.summary() << detail;
                EXPECT_LE(t.tieFraction(), kMaxTieFraction) << t.summary();
            }
        }
    }
}

}  // namespace

void expectEyeMatchesReference(const TestScene& scene, std::uint32_t width, std::uint32_t height) {
    expectMatches(scene, width, height, false);
}

void expectMasksMatchReference(const TestScene& scene, std::uint32_t width, std::uint32_t height) {
    expectMatches(scene, width, height, true);
}

}  // namespace gnomon::testing
