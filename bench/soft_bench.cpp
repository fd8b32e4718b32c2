#include "soft_bench.h"

#include "embree_geometry.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <ostream>
#include <span>

#include <embree3/rtcore.h>
#include <xmmintrin.h>
#include <glm/geometric.hpp>

#include "gnomon/engine/job_system.h"
#include "gnomon/shadow_system.h"
#include "medians.h"

namespace gnomon::bench {
namespace {

using Clock = std::chrono::steady_clock;
double msBetween(Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double, std::milli>(b - a).count();
}

constexpr std::uint32_t kSamples = 8;  // paper 5.3: eight soft-shadow rays per pixel
constexpr std::uint32_t kTile = 64;
constexpr double kPaperMraysPerCore = 5.3;  // Table 1, courtyard, one 2.66 GHz core

// The area light of a scene: a horizontal square of 2% of the diagonal at its point light.
gnomon::Light areaLightOf(const BenchScene& scene) {
    gnomon::Light l = scene.light;
    const float edge = 0.02f * scene.diagonal();
    l.shape = gnomon::AreaShape::kRect;
    l.edgeU = {edge, 0.0f, 0.0f};
    l.edgeV = {0.0f, 0.0f, edge};
    return l;
}

std::string lightSpec(const gnomon::Light& l) {
    char text[160];
    std::snprintf(text, sizeof text, "rect:%g,%g,%g:%g,0,0:0,0,%g", l.position.x, l.position.y,
                  l.position.z, l.edgeU.x, l.edgeV.z);
    return text;
}

std::uint32_t hash32(std::uint32_t x) {
    x ^= x >> 16;
    x *= 0x7feb352du;
    x ^= x >> 15;
    x *= 0x846ca68bu;
    x ^= x >> 16;
    return x;
}

class FlushDenormals {
public:
    FlushDenormals() : saved_(_mm_getcsr()) { _mm_setcsr(saved_ | 0x8040u); }
    ~FlushDenormals() { _mm_setcsr(saved_); }
    FlushDenormals(const FlushDenormals&) = delete;
    FlushDenormals& operator=(const FlushDenormals&) = delete;

private:
    unsigned int saved_;
};

// Embree on the same rays: eye rays in 16-ray packets (not timed as shadow rays), then per
// pixel the kSamples points of a jittered 4 x 2 grid over the light in front of the surface,
// traced four at a time with rtcOccluded4 from the hit (offset as the hard-shadow bench side
// does) to the light point.
class EmbreeSoft {
public:
    EmbreeSoft(const BenchScene& scene, engine::JobSystem& jobs) : scene_(scene), jobs_(jobs) {
        const std::string config =
            "threads=" + std::to_string(jobs.workerCount()) + ",set_affinity=0,verbose=0";
        device_ = rtcNewDevice(config.c_str());
        if (!device_) {
            error_ = "embree: rtcNewDevice failed";
            return;
        }
        rtcScene_ = rtcNewScene(device_);
        geometry_ =
            std::make_unique<EmbreeGeometry>(device_, rtcScene_, scene, RTC_BUILD_QUALITY_MEDIUM);
        if (!geometry_->error().empty()) {
            error_ = geometry_->error();
            return;
        }
        {
            FlushDenormals ftz;
            rtcCommitScene(rtcScene_);
        }
        epsilon_ = 2e-5f * std::max(scene.diagonal(), 1e-6f);
        const std::size_t pixels = std::size_t(scene.camera.width) * scene.camera.height;
        visible_.assign(pixels, 0.0f);
        ids_.assign(pixels, gnomon::kNoTriangle);
        shadowS_.assign(jobs.workerCount(), 0.0);
        busyS_.assign(jobs.workerCount(), 0.0);
        rays_.assign(jobs.workerCount(), 0);
    }
    ~EmbreeSoft() {
        geometry_.reset();
        if (rtcScene_) rtcReleaseScene(rtcScene_);
        if (device_) rtcReleaseDevice(device_);
    }
    EmbreeSoft(const EmbreeSoft&) = delete;
    EmbreeSoft& operator=(const EmbreeSoft&) = delete;

    const std::string& error() const { return error_; }
    const std::vector<float>& visible() const { return visible_; }
    const std::vector<std::uint32_t>& ids() const { return ids_; }

    /// One frame; the shadow rays' share of the tile pass, ms, and their count.
    double frame(const gnomon::Light& light, std::uint64_t& rays) {
        std::fill(shadowS_.begin(), shadowS_.end(), 0.0);
        std::fill(busyS_.begin(), busyS_.end(), 0.0);
        std::fill(rays_.begin(), rays_.end(), 0);
        const std::uint32_t w = scene_.camera.width, h = scene_.camera.height;
        const std::uint32_t tilesX = (w + kTile - 1) / kTile, tilesY = (h + kTile - 1) / kTile;
        const Clock::time_point t0 = Clock::now();
        jobs_.parallelFor(std::size_t(tilesX) * tilesY, 1,
                          [&](std::size_t b, std::size_t e, std::uint32_t worker) {
                              for (std::size_t t = b; t < e; ++t)
                                  traceTile(std::uint32_t(t), tilesX, worker, light);
                          });
        const double passMs = msBetween(t0, Clock::now());
        double shadow = 0.0, busy = 0.0;
        rays = 0;
        for (std::size_t i = 0; i < shadowS_.size(); ++i) {
            shadow += shadowS_[i];
            busy += busyS_[i];
            rays += rays_[i];
        }
        return passMs * shadow / std::max(busy, 1e-12);
    }

private:
    void traceTile(std::uint32_t tile, std::uint32_t tilesX, std::uint32_t worker,
                   const gnomon::Light& light) {
        FlushDenormals ftz;
        const gnomon::Camera& cam = scene_.camera;
        const std::uint32_t x0 = (tile % tilesX) * kTile, y0 = (tile / tilesX) * kTile;
        const std::uint32_t x1 = std::min(x0 + kTile, cam.width),
                            y1 = std::min(y0 + kTile, cam.height);
        const glm::vec3 forward = glm::normalize(cam.target - cam.eye);
        const glm::vec3 right = glm::normalize(glm::cross(forward, cam.up));
        const glm::vec3 up = glm::cross(right, forward);
        const float pixel = 2.0f * std::tan(0.5f * cam.fovYDegrees * 3.14159265358979f / 180.0f) /
                            float(cam.height);
        RTCIntersectContext context;
        rtcInitIntersectContext(&context);
        context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
        std::vector<glm::vec3>& point = point_[worker % kMaxWorkers];
        std::vector<glm::vec3>& normal = normal_[worker % kMaxWorkers];
        point.resize(std::size_t(kTile) * kTile);
        normal.resize(std::size_t(kTile) * kTile);

        const Clock::time_point t0 = Clock::now();
        for (std::uint32_t by = y0; by < y1; by += 4) {
            for (std::uint32_t bx = x0; bx < x1; bx += 4) {
                alignas(64) RTCRayHit16 rh;
                alignas(64) int valid[16];
                for (int i = 0; i < 16; ++i) {
                    const std::uint32_t px = bx + std::uint32_t(i & 3),
                                        py = by + std::uint32_t(i >> 2);
                    valid[i] = (px < x1 && py < y1) ? -1 : 0;
                    const glm::vec3 d = glm::normalize(
                        forward + ((float(px) + 0.5f - 0.5f * float(cam.width)) * pixel) * right -
                        ((float(py) + 0.5f - 0.5f * float(cam.height)) * pixel) * up);
                    rh.ray.org_x[i] = cam.eye.x;
                    rh.ray.org_y[i] = cam.eye.y;
                    rh.ray.org_z[i] = cam.eye.z;
                    rh.ray.dir_x[i] = d.x;
                    rh.ray.dir_y[i] = d.y;
                    rh.ray.dir_z[i] = d.z;
                    rh.ray.tnear[i] = 0.0f;
                    rh.ray.tfar[i] = std::numeric_limits<float>::infinity();
                    rh.ray.time[i] = 0.0f;
                    rh.ray.mask[i] = 0xffffffffu;
                    rh.ray.id[i] = unsigned(i);
                    rh.ray.flags[i] = 0;
                    rh.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
                    rh.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
                }
                rtcIntersect16(valid, rtcScene_, &context, &rh);
                for (int i = 0; i < 16; ++i) {
                    if (!valid[i]) continue;
                    const std::uint32_t px = bx + std::uint32_t(i & 3),
                                        py = by + std::uint32_t(i >> 2);
                    const std::size_t o = std::size_t(py) * cam.width + px;
                    const std::size_t p = std::size_t(py - y0) * kTile + (px - x0);
                    if (rh.hit.geomID[i] == RTC_INVALID_GEOMETRY_ID) {
                        ids_[o] = gnomon::kNoTriangle;
                        continue;
                    }
                    const glm::vec3 d(rh.ray.dir_x[i], rh.ray.dir_y[i], rh.ray.dir_z[i]);
                    glm::vec3 n =
                        glm::normalize(glm::vec3(rh.hit.Ng_x[i], rh.hit.Ng_y[i], rh.hit.Ng_z[i]));
                    if (glm::dot(n, d) > 0.0f) n = -n;
                    ids_[o] = geometry_->triangle(rh.hit.geomID[i], rh.hit.primID[i]);
                    point[p] = cam.eye + rh.ray.tfar[i] * d;
                    normal[p] = n;
                }
            }
        }
        const Clock::time_point t1 = Clock::now();
        std::uint64_t rays = 0;
        for (std::uint32_t py = y0; py < y1; ++py) {
            for (std::uint32_t px = x0; px < x1; ++px) {
                const std::size_t o = std::size_t(py) * cam.width + px;
                const std::size_t p = std::size_t(py - y0) * kTile + (px - x0);
                visible_[o] = 0.0f;
                if (ids_[o] == gnomon::kNoTriangle) continue;
                const glm::vec3 P = point[p] + epsilon_ * normal[p];
                const std::uint32_t scramble = hash32(px * 0x9e3779b9u ^ hash32(py));
                alignas(16) RTCRay4 ray;
                alignas(16) int valid[4];
                int count = 0;
                std::uint32_t seen = 0;
                auto flush = [&] {
                    for (int k = count; k < 4; ++k)
                        valid[k] = 0;
                    rtcOccluded4(valid, rtcScene_, &context, &ray);
                    for (int k = 0; k < count; ++k)
                        seen += ray.tfar[k] < 0.0f ? 0u : 1u;  // a hit sets tfar to -inf
                    rays += std::uint64_t(count);
                    count = 0;
                };
                for (std::uint32_t i = 0; i < kSamples; ++i) {
                    const std::uint32_t h1 = hash32(scramble ^ (2u * i + 1u) * 0x85ebca6bu);
                    const std::uint32_t h2 = hash32(h1 ^ 0xc2b2ae35u);
                    const float a = (float(i % 4) + float(h1 >> 8) * 0x1p-24f) / 4.0f;
                    const float b = (float(i / 4) + float(h2 >> 8) * 0x1p-24f) / 2.0f;
                    const glm::vec3 s =
                        light.position + (a - 0.5f) * light.edgeU + (b - 0.5f) * light.edgeV;
                    const glm::vec3 d = s - P;
                    if (!(glm::dot(d, normal[p]) > 0.0f)) continue;
                    valid[count] = -1;
                    ray.org_x[count] = P.x;
                    ray.org_y[count] = P.y;
                    ray.org_z[count] = P.z;
                    ray.dir_x[count] = d.x;
                    ray.dir_y[count] = d.y;
                    ray.dir_z[count] = d.z;
                    ray.tnear[count] = 0.0f;
                    ray.tfar[count] = 1.0f - 1e-4f;
                    ray.time[count] = 0.0f;
                    ray.mask[count] = 0xffffffffu;
                    ray.id[count] = unsigned(count);
                    ray.flags[count] = 0;
                    if (++count == 4) flush();
                }
                if (count > 0) flush();
                visible_[o] = float(seen) / float(kSamples);
            }
        }
        const Clock::time_point t2 = Clock::now();
        shadowS_[worker] += std::chrono::duration<double>(t2 - t1).count();
        busyS_[worker] += std::chrono::duration<double>(t2 - t0).count();
        rays_[worker] += rays;
    }

    static constexpr std::uint32_t kMaxWorkers = 256;
    const BenchScene& scene_;
    engine::JobSystem& jobs_;
    std::string error_;
    RTCDevice device_ = nullptr;
    RTCScene rtcScene_ = nullptr;
    std::unique_ptr<EmbreeGeometry> geometry_;  // opaque and alpha-tested (embree_geometry.h)
    float epsilon_ = 0.0f;
    std::vector<float> visible_;
    std::vector<std::uint32_t> ids_;
    std::vector<double> shadowS_, busyS_;
    std::vector<std::uint64_t> rays_;
    std::vector<glm::vec3> point_[kMaxWorkers], normal_[kMaxWorkers];
};

SoftBenchRow measure(const BenchOptions& options, const BenchScene& scene, std::uint32_t threads) {
    SoftBenchRow row;
    row.scene = scene.label;
    row.threads = threads;
    row.samples = kSamples;
    const gnomon::Light light = areaLightOf(scene);
    row.light = lightSpec(light);
    engine::JobSystem jobs(threads);

    gnomon::Options o;
    o.shadows = gnomon::ShadowMode::kSoft;
    o.softSamples = kSamples;
    gnomon::ShadowSystem system(o);
    const std::size_t pixels = std::size_t(scene.camera.width) * scene.camera.height;
    std::vector<std::uint8_t> masks(pixels), color(4 * pixels);
    std::vector<std::uint32_t> ids(pixels);
    gnomon::FrameOutput out;
    out.masks = masks.data();
    out.color = color.data();
    out.triangleIds = ids.data();
    gnomon::FrameInput input;
    input.triangles = scene.input();
    input.camera = scene.camera;
    input.lights = std::span<const gnomon::Light>(&light, 1);
    gnomon::FrameStats st;
    std::vector<double> ms;
    for (std::uint32_t f = 0; f < std::max(options.warmupFrames, 1u) + options.frames; ++f) {
        const gnomon::RenderResult r = system.renderFrame(input, jobs, out, &st);
        if (!r.ok()) {
            row.error = r.message;
            return row;
        }
        if (f >= std::max(options.warmupFrames, 1u)) ms.push_back(st.shadowMs);
    }
    row.rays = st.softRays;
    row.gnomonShadowMs = median(ms);
    row.gnomonMrays = double(st.softRays) / (row.gnomonShadowMs * 1e3);
    // The Table 5 counts, from one more (untimed) frame with the measurement on.
    o.softRegularGridStats = true;
    system.setOptions(o);
    if (system.renderFrame(input, jobs, out, &st).ok() && st.softRays > 0) {
        const double n = double(st.softRays);
        row.cellsPerRay = double(st.softCellVisits) / n;
        row.stepsPerRay = double(st.softTraversalSteps) / n;
        row.testsPerRay = double(st.softTriangleTests) / n;
        row.regularCellsPerRay = double(st.softRegularCellVisits) / n;
        row.regularFaceCellsPerRay = double(st.softRegularFaceCellVisits) / n;
        row.gridCells = st.softGridCells;
        row.regularCells = st.softRegularCells;
        row.regularFaceCells = st.softRegularFaceCells;
    }

    EmbreeSoft embree(scene, jobs);
    if (!embree.error().empty()) {
        row.embreeError = embree.error();
        return row;
    }
    ms.clear();
    for (std::uint32_t f = 0; f < std::max(options.warmupFrames, 1u) + options.frames; ++f) {
        const double t = embree.frame(light, row.embreeRays);
        if (f >= std::max(options.warmupFrames, 1u)) ms.push_back(t);
    }
    row.embreeShadowMs = median(ms);
    row.embreeMrays = double(row.embreeRays) / (row.embreeShadowMs * 1e3);
    std::size_t common = 0;
    double diff = 0.0;
    for (std::size_t p = 0; p < pixels; ++p) {
        if (ids[p] == gnomon::kNoTriangle || ids[p] != embree.ids()[p]) continue;
        const double g = std::round(masks[p] * double(kSamples) / 255.0) / double(kSamples);
        diff += std::abs(g - double(embree.visible()[p]));
        ++common;
    }
    row.meanAbsDifference = common ? diff / double(common) : 0.0;
    return row;
}

}  // namespace

std::vector<SoftBenchRow> runSoftBench(const BenchOptions& options, const SceneSet& scenes,
                                       std::ostream& progress) {
    std::vector<std::uint32_t> threadCounts = {1};
    const std::uint32_t most = *std::max_element(options.threads.begin(), options.threads.end());
    if (most > 1) threadCounts.push_back(most);
    std::vector<SoftBenchRow> rows;
    for (const BenchScene& scene : scenes.scenes) {
        for (std::uint32_t t : threadCounts) {
            rows.push_back(measure(options, scene, t));
            const SoftBenchRow& r = rows.back();
            char line[320];
            std::snprintf(line, sizeof line,
                          "soft shadows, %s, %u thread%s: gnomon %.1f ms (%.2f Mrays/s), embree "
                          "%.1f ms (%.2f Mrays/s); cells per ray %.2f, regular grid %.2f / %.2f\n",
                          r.scene.c_str(), t, t == 1 ? "" : "s", r.gnomonShadowMs, r.gnomonMrays,
                          r.embreeShadowMs, r.embreeMrays, r.cellsPerRay, r.regularCellsPerRay,
                          r.regularFaceCellsPerRay);
            progress << line << std::flush;
        }
    }
    return rows;
}

void writeSoftMarkdown(std::ostream& out, const std::vector<SoftBenchRow>& rows) {
    if (rows.empty()) return;
    out << "\n## Soft shadows (paper 5.3, Table 5)\n\n"
        << "An area light (a horizontal square of 2% of the scene's diagonal at the scene's point "
           "light), "
        << kSamples
        << " rays per pixel stratified over it, packets of the 4 rays of one pixel. Shadow-ray "
           "time only (the tile pass's share); Embree traces the same hit points with "
           "rtcOccluded4 on a BVH built once. Paper: "
        << kPaperMraysPerCore
        << " Mray/s per core on its courtyard (2.66 GHz Core2), 12.7 cells per ray in a "
           "200x200x4 perspective grid against 52.0 in a 54^3 regular grid.\n\n"
        << "| scene | threads | rays/frame | Gnomon ms | Gnomon Mrays/s | Embree ms | Embree "
           "Mrays/s | cells/ray | regular, same cells | regular, one face's cells | tests/ray "
           "| mean abs diff |\n"
        << "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    for (const SoftBenchRow& r : rows) {
        char line[512];
        if (!r.error.empty()) {
            out << "| " << r.scene << " | " << r.threads << " | failed: " << r.error
                << " |||||||||\n";
            continue;
        }
        char embreeMs[32] = "-", embreeMrays[32] = "-";
        if (r.embreeError.empty()) {
            std::snprintf(embreeMs, sizeof embreeMs, "%.1f", r.embreeShadowMs);
            std::snprintf(embreeMrays, sizeof embreeMrays, "%.2f", r.embreeMrays);
        }
        std::snprintf(line, sizeof line,
                      "| %s | %u | %llu | %.1f | %.2f | %s | %s | %.2f | %.2f (%llu) | %.2f "
                      "(%llu) | %.2f | %.4f |\n",
                      r.scene.c_str(), r.threads, static_cast<unsigned long long>(r.rays),
                      r.gnomonShadowMs, r.gnomonMrays, embreeMs, embreeMrays, r.cellsPerRay,
                      r.regularCellsPerRay, static_cast<unsigned long long>(r.regularCells),
                      r.regularFaceCellsPerRay, static_cast<unsigned long long>(r.regularFaceCells),
                      r.testsPerRay, r.meanAbsDifference);
        out << line;
    }
    out << "\nLight SPECs (gnomon-render --light):";
    for (const SoftBenchRow& r : rows)
        if (r.threads == 1) out << " " << r.scene << " `" << r.light << "`;";
    out << "\n";
}

nlohmann::json softJson(const std::vector<SoftBenchRow>& rows) {
    nlohmann::json a = nlohmann::json::array();
    for (const SoftBenchRow& r : rows) {
        nlohmann::json j;
        j["scene"] = r.scene;
        j["light"] = r.light;
        j["threads"] = r.threads;
        j["samples"] = r.samples;
        j["rays"] = r.rays;
        j["gnomon_shadow_ms"] = r.gnomonShadowMs;
        j["gnomon_mrays_per_s"] = r.gnomonMrays;
        j["embree_rays"] = r.embreeRays;
        j["embree_shadow_ms"] = r.embreeShadowMs;
        j["embree_mrays_per_s"] = r.embreeMrays;
        j["embree_error"] = r.embreeError;
        j["cells_per_ray"] = r.cellsPerRay;
        j["steps_per_ray"] = r.stepsPerRay;
        j["tests_per_ray"] = r.testsPerRay;
        j["regular_cells_per_ray"] = r.regularCellsPerRay;
        j["regular_face_cells_per_ray"] = r.regularFaceCellsPerRay;
        j["grid_cells"] = r.gridCells;
        j["regular_cells"] = r.regularCells;
        j["regular_face_cells"] = r.regularFaceCells;
        j["mean_abs_difference"] = r.meanAbsDifference;
        j["paper_mrays_per_s_per_core"] = kPaperMraysPerCore;
        j["error"] = r.error;
        a.push_back(j);
    }
    return a;
}

}  // namespace gnomon::bench
