#include "embree_side.h"

#include "embree_geometry.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include <embree3/rtcore.h>
#include <xmmintrin.h>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

namespace gnomon::bench {
namespace {

using Clock = std::chrono::steady_clock;
double msBetween(Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double, std::milli>(b - a).count();
}

constexpr std::uint32_t kTile = 64;   // pixels per tile edge: Gnomon's default eye tile
constexpr std::uint32_t kPacket = 4;  // 4x4 pixels per 16-ray packet
constexpr std::uint32_t kTilePixels = kTile * kTile;
constexpr std::uint8_t kLit = 255, kShadowed = 0, kBackground = 128;
constexpr std::uint8_t kBackgroundColor[4] = {26, 30, 40, 255};  // Gnomon's background
constexpr float kAmbient = 0.08f;                                // Gnomon's default ambient

// Embree's guidance for every thread that traces: flush denormals to zero. The previous mode is
// restored so the same workers run Gnomon's frames with the default floating-point state.
class FlushDenormals {
public:
    FlushDenormals() : saved_(_mm_getcsr()) { _mm_setcsr(saved_ | 0x8040u); }  // FTZ | DAZ
    ~FlushDenormals() { _mm_setcsr(saved_); }
    FlushDenormals(const FlushDenormals&) = delete;
    FlushDenormals& operator=(const FlushDenormals&) = delete;

private:
    unsigned int saved_;
};

// Linear [0, 1] to 8-bit sRGB through a table, as Gnomon's shading does.
class SrgbTable {
public:
    SrgbTable() {
        for (int i = 0; i <= kSteps; ++i) {
            const float c = float(i) / float(kSteps);
            const float s =
                c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
            table_[std::size_t(i)] = std::uint8_t(std::lround(std::clamp(s, 0.0f, 1.0f) * 255.0f));
        }
    }
    std::uint8_t encode(float linear) const {
        const float c = linear * float(kSteps);
        const int i = c > 0.0f ? (c < float(kSteps) ? int(c + 0.5f) : kSteps) : 0;
        return table_[std::size_t(i)];
    }

private:
    static constexpr int kSteps = 4096;
    std::array<std::uint8_t, kSteps + 1> table_{};
};

// The pixel-ray formula of CONTRACT.md (the same basis Gnomon's eye grid uses).
struct View {
    glm::vec3 eye, right, up, forward;
    float pixelSize, halfWidth, halfHeight;
    explicit View(const gnomon::Camera& c) {
        eye = c.eye;
        forward = glm::normalize(c.target - c.eye);
        right = glm::normalize(glm::cross(forward, c.up));
        up = glm::cross(right, forward);
        halfWidth = 0.5f * float(c.width);
        halfHeight = 0.5f * float(c.height);
        pixelSize =
            2.0f * std::tan(0.5f * c.fovYDegrees * 3.14159265358979f / 180.0f) / float(c.height);
    }
    glm::vec3 direction(float px, float py) const {
        return forward + ((px - halfWidth) * pixelSize) * right -
               ((py - halfHeight) * pixelSize) * up;
    }
};

// One worker's hit buffers for a tile, and its phase clocks (seconds busy per phase).
struct alignas(64) WorkerScratch {
    std::vector<std::uint32_t> tri = std::vector<std::uint32_t>(kTilePixels);
    std::vector<float> t = std::vector<float>(kTilePixels);
    std::vector<glm::vec2> bary = std::vector<glm::vec2>(kTilePixels);
    std::vector<glm::vec3> normal = std::vector<glm::vec3>(kTilePixels);  // towards the eye
    std::vector<glm::vec3> point = std::vector<glm::vec3>(kTilePixels);
    std::vector<std::uint8_t> lit = std::vector<std::uint8_t>(kTilePixels);
    double eyeS = 0.0, shadowS = 0.0, shadeS = 0.0;
    std::uint64_t shadowQueries = 0;
};

void errorCallback(void* user, RTCError code, const char* message) {
    auto* out = static_cast<std::string*>(user);
    if (out->empty())
        *out = "embree: error " + std::to_string(int(code)) + ": " + (message ? message : "");
}

}  // namespace

struct EmbreeSide::Impl {
    const BenchScene& scene;
    engine::JobSystem& jobs;
    std::string error;
    RTCDevice device = nullptr;
    RTCScene rtcScene = nullptr;
    std::unique_ptr<EmbreeGeometry> geometry;  // opaque and alpha-tested (embree_geometry.h)
    std::vector<WorkerScratch> scratch;
    FrameImages images;
    SrgbTable srgb;
    View view;
    float epsilon;

    Impl(const BenchScene& s, engine::JobSystem& j)
        : scene(s), jobs(j), view(s.camera), epsilon(2e-5f * std::max(s.diagonal(), 1e-6f)) {}

    void create();
    void traceTile(std::uint32_t tile, std::uint32_t worker, Mode mode);
};

void EmbreeSide::Impl::create() {
    const std::string config =
        "threads=" + std::to_string(jobs.workerCount()) + ",set_affinity=0,verbose=0";
    device = rtcNewDevice(config.c_str());
    if (!device) {
        error = "embree: rtcNewDevice(\"" + config + "\") failed: error " +
                std::to_string(int(rtcGetDeviceError(nullptr)));
        return;
    }
    rtcSetDeviceErrorFunction(device, errorCallback, &error);

    rtcScene = rtcNewScene(device);
    rtcSetSceneFlags(rtcScene, RTC_SCENE_FLAG_DYNAMIC);
    rtcSetSceneBuildQuality(rtcScene, RTC_BUILD_QUALITY_LOW);
    geometry = std::make_unique<EmbreeGeometry>(device, rtcScene, scene, RTC_BUILD_QUALITY_LOW);
    if (!geometry->error().empty()) {
        error = geometry->error();
        return;
    }
    rtcCommitScene(rtcScene);

    scratch.resize(jobs.workerCount());
    images.resize(scene.camera.width, scene.camera.height);
}

void EmbreeSide::Impl::traceTile(std::uint32_t tile, std::uint32_t worker, Mode mode) {
    FlushDenormals ftz;
    WorkerScratch& s = scratch[worker];
    const std::uint32_t width = scene.camera.width, height = scene.camera.height;
    const std::uint32_t tilesX = (width + kTile - 1) / kTile;
    const std::uint32_t x0 = (tile % tilesX) * kTile, y0 = (tile / tilesX) * kTile;
    const std::uint32_t x1 = std::min(x0 + kTile, width), y1 = std::min(y0 + kTile, height);
    const glm::vec3 lightPos = scene.light.position;

    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;

    const Clock::time_point t0 = Clock::now();
    // Eye rays: a 16-ray packet per 4x4 block, normalised directions so t is the depth.
    for (std::uint32_t by = y0; by < y1; by += kPacket) {
        for (std::uint32_t bx = x0; bx < x1; bx += kPacket) {
            alignas(64) RTCRayHit16 rh;
            alignas(64) int valid[16];
            for (int i = 0; i < 16; ++i) {
                const std::uint32_t px = bx + std::uint32_t(i & 3), py = by + std::uint32_t(i >> 2);
                valid[i] = (px < x1 && py < y1) ? -1 : 0;
                const glm::vec3 d =
                    glm::normalize(view.direction(float(px) + 0.5f, float(py) + 0.5f));
                rh.ray.org_x[i] = view.eye.x;
                rh.ray.org_y[i] = view.eye.y;
                rh.ray.org_z[i] = view.eye.z;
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
            rtcIntersect16(valid, rtcScene, &context, &rh);
            for (int i = 0; i < 16; ++i) {
                if (!valid[i]) continue;
                const std::uint32_t px = bx + std::uint32_t(i & 3), py = by + std::uint32_t(i >> 2);
                const std::uint32_t p = (py - y0) * kTile + (px - x0);
                if (rh.hit.geomID[i] == RTC_INVALID_GEOMETRY_ID) {
                    s.tri[p] = gnomon::kNoTriangle;
                    continue;
                }
                s.tri[p] = geometry->triangle(rh.hit.geomID[i], rh.hit.primID[i]);
                s.t[p] = rh.ray.tfar[i];
                if (mode == Mode::kEye) continue;  // visibility only (frame_images.h)
                const glm::vec3 d(rh.ray.dir_x[i], rh.ray.dir_y[i], rh.ray.dir_z[i]);
                glm::vec3 n(rh.hit.Ng_x[i], rh.hit.Ng_y[i], rh.hit.Ng_z[i]);
                const float len = glm::length(n);
                n = len > 0.0f ? n / len : n;
                if (glm::dot(n, d) > 0.0f) n = -n;  // the side the eye sees, as Gnomon does
                s.bary[p] = glm::vec2(rh.hit.u[i], rh.hit.v[i]);
                s.normal[p] = n;
                s.point[p] = view.eye + rh.ray.tfar[i] * d;
            }
        }
    }
    const Clock::time_point t1 = Clock::now();

    // An eye-only frame is eye visibility: depth and triangle ids, like llvmpipe's depth pass.
    if (mode == Mode::kEye) {
        for (std::uint32_t y = y0; y < y1; ++y) {
            for (std::uint32_t x = x0; x < x1; ++x) {
                const std::uint32_t p = (y - y0) * kTile + (x - x0);
                const std::size_t o = std::size_t(y) * width + x;
                images.triangleIds[o] = s.tri[p];
                images.depth[o] = s.tri[p] == gnomon::kNoTriangle
                                      ? std::numeric_limits<float>::infinity()
                                      : s.t[p];
            }
        }
        s.eyeS += std::chrono::duration<double>(Clock::now() - t0).count();
        return;
    }

    // Shadow rays from the hit points towards the light, with Gnomon's facing-away early-out.
    for (std::uint32_t by = y0; by < y1; by += kPacket) {
        for (std::uint32_t bx = x0; bx < x1; bx += kPacket) {
            alignas(64) RTCRay16 ray;
            alignas(64) int valid[16];
            bool any = false;
            for (int i = 0; i < 16; ++i) {
                const std::uint32_t px = bx + std::uint32_t(i & 3), py = by + std::uint32_t(i >> 2);
                valid[i] = 0;
                if (px >= x1 || py >= y1) continue;
                const std::uint32_t p = (py - y0) * kTile + (px - x0);
                if (s.tri[p] == gnomon::kNoTriangle) {
                    s.lit[p] = kBackground;
                    continue;
                }
                ++s.shadowQueries;
                const glm::vec3 toLight = lightPos - s.point[p];
                if (!(glm::dot(s.normal[p], -toLight) < 0.0f)) {
                    s.lit[p] = kShadowed;  // faces away (or edge-on): no ray
                    continue;
                }
                s.lit[p] = kLit;
                const float length = glm::length(toLight);
                const float offset = epsilon / std::max(length, 1e-30f);
                valid[i] = -1;
                any = true;
                ray.org_x[i] = s.point[p].x;
                ray.org_y[i] = s.point[p].y;
                ray.org_z[i] = s.point[p].z;
                ray.dir_x[i] = toLight.x;
                ray.dir_y[i] = toLight.y;
                ray.dir_z[i] = toLight.z;
                ray.tnear[i] = offset;
                ray.tfar[i] = 1.0f - offset;
                ray.time[i] = 0.0f;
                ray.mask[i] = 0xffffffffu;
                ray.id[i] = unsigned(i);
                ray.flags[i] = 0;
            }
            if (!any) continue;
            rtcOccluded16(valid, rtcScene, &context, &ray);
            for (int i = 0; i < 16; ++i) {
                if (!valid[i]) continue;
                const std::uint32_t px = bx + std::uint32_t(i & 3), py = by + std::uint32_t(i >> 2);
                const std::uint32_t p = (py - y0) * kTile + (px - x0);
                if (ray.tfar[i] < 0.0f) s.lit[p] = kShadowed;  // Embree marks a hit with -inf
            }
        }
    }
    const Clock::time_point t2 = Clock::now();

    // Shading and the outputs Gnomon writes: colour, depth, mask, triangle id.
    const gnomon::TriangleInput in = scene.input();
    for (std::uint32_t y = y0; y < y1; ++y) {
        for (std::uint32_t x = x0; x < x1; ++x) {
            const std::uint32_t p = (y - y0) * kTile + (x - x0);
            const std::size_t o = std::size_t(y) * width + x;
            const std::uint32_t id = s.tri[p];
            images.triangleIds[o] = id;
            images.mask[o] = id == gnomon::kNoTriangle ? kBackground : s.lit[p];
            std::uint8_t* c = &images.color[4 * o];
            if (id == gnomon::kNoTriangle) {
                images.depth[o] = std::numeric_limits<float>::infinity();
                std::copy_n(kBackgroundColor, 4, c);
                continue;
            }
            images.depth[o] = s.t[p];
            const glm::vec2 b = s.bary[p];
            const float b0 = 1.0f - b.x - b.y;
            const std::size_t v = 3 * std::size_t(id);
            const glm::vec3 albedo =
                in.colors ? b0 * in.colors[v] + b.x * in.colors[v + 1] + b.y * in.colors[v + 2]
                          : glm::vec3(1.0f);
            glm::vec3 n = s.normal[p];
            if (in.normals) {
                const glm::vec3 sn =
                    b0 * in.normals[v] + b.x * in.normals[v + 1] + b.y * in.normals[v + 2];
                const float len = glm::length(sn);
                if (len > 0.0f) n = glm::dot(sn, n) < 0.0f ? -sn / len : sn / len;
            }
            glm::vec3 irradiance(kAmbient);
            if (s.lit[p] == kLit) {
                const glm::vec3 l = glm::normalize(lightPos - s.point[p]);
                irradiance += scene.light.color * std::max(0.0f, glm::dot(n, l));
            }
            const glm::vec3 rgb = albedo * irradiance;
            c[0] = srgb.encode(rgb.r);
            c[1] = srgb.encode(rgb.g);
            c[2] = srgb.encode(rgb.b);
            c[3] = 255;
        }
    }
    const Clock::time_point t3 = Clock::now();
    s.eyeS += std::chrono::duration<double>(t1 - t0).count();
    s.shadowS += std::chrono::duration<double>(t2 - t1).count();
    s.shadeS += std::chrono::duration<double>(t3 - t2).count();
}

EmbreeSide::EmbreeSide(const BenchScene& scene, engine::JobSystem& jobs)
    : impl_(std::make_unique<Impl>(scene, jobs)) {
    impl_->create();
}

EmbreeSide::~EmbreeSide() {
    impl_->geometry.reset();
    if (impl_->rtcScene) rtcReleaseScene(impl_->rtcScene);
    if (impl_->device) rtcReleaseDevice(impl_->device);
}

const std::string& EmbreeSide::error() const {
    return impl_->error;
}
const FrameImages& EmbreeSide::images() const {
    return impl_->images;
}
float EmbreeSide::shadowEpsilon() const {
    return impl_->epsilon;
}

bool EmbreeSide::renderFrame(Mode mode, PhaseTimes& times, std::string& error) {
    Impl& m = *impl_;
    if (!m.error.empty()) {
        error = m.error;
        return false;
    }
    const Clock::time_point frameStart = Clock::now();
    {
        // The rebuild: the vertex buffer is marked modified, so the commit builds a new BVH
        // (RTC_BUILD_QUALITY_LOW: the fast, lower-quality build meant for dynamic scenes) on
        // Embree's own threads; measured: a commit without the update costs microseconds.
        FlushDenormals ftz;
        m.geometry->update();
        rtcCommitScene(m.rtcScene);
    }
    const Clock::time_point buildEnd = Clock::now();

    for (WorkerScratch& s : m.scratch) {
        s.eyeS = s.shadowS = s.shadeS = 0.0;
        s.shadowQueries = 0;
    }
    const std::uint32_t tilesX = (m.scene.camera.width + kTile - 1) / kTile;
    const std::uint32_t tilesY = (m.scene.camera.height + kTile - 1) / kTile;
    m.jobs.parallelFor(std::size_t(tilesX) * tilesY, 1,
                       [&](std::size_t begin, std::size_t end, std::uint32_t worker) {
                           for (std::size_t t = begin; t < end; ++t)
                               m.traceTile(std::uint32_t(t), worker, mode);
                       });
    const Clock::time_point passEnd = Clock::now();
    if (!m.error.empty()) {
        error = m.error;
        return false;
    }

    // Per-phase times as shares of the tile pass, exactly as Gnomon reports its own.
    double eyeS = 0.0, shadowS = 0.0, shadeS = 0.0;
    std::uint64_t queries = 0;
    for (const WorkerScratch& s : m.scratch) {
        eyeS += s.eyeS;
        shadowS += s.shadowS;
        shadeS += s.shadeS;
        queries += s.shadowQueries;
    }
    const double busy = std::max(eyeS + shadowS + shadeS, 1e-12);
    const double passMs = msBetween(buildEnd, passEnd);
    times.buildMs = msBetween(frameStart, buildEnd);
    times.eyeMs = passMs * eyeS / busy;
    times.shadowMs = passMs * shadowS / busy;
    times.shadeMs = passMs * shadeS / busy;
    times.frameMs = msBetween(frameStart, passEnd);
    times.eyeRays = std::uint64_t(m.scene.camera.width) * m.scene.camera.height;
    times.shadowRays = mode == Mode::kHard ? queries : 0;
    return true;
}

}  // namespace gnomon::bench
