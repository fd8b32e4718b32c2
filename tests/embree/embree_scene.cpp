#include "embree_scene.h"

#include <algorithm>
#include <cmath>

#include <embree3/rtcore.h>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

namespace gnomon::reference {
namespace {

// kTrace: accept what the semantics accept; kCollect: record every candidate, accept none.
enum class QueryKind { kTrace, kCollect };

// The intersect context Embree hands back to the filter: the base must come first.
struct QueryContext {
    RTCIntersectContext base;
    QueryKind kind = QueryKind::kTrace;
    std::uint32_t exclude = kNoTriangle;
    std::vector<EmbreeCrossing>* collected = nullptr;
};

struct AlphaTexture {
    std::vector<std::uint8_t> alpha;
    std::uint32_t width = 0, height = 0;
    float cutoff = 0.5f;
};

void recordError(void* user, RTCError code, const char* message) {
    auto* out = static_cast<std::string*>(user);
    if (out->empty())
        *out = "embree: error " + std::to_string(int(code)) + ": " + (message ? message : "");
}

}  // namespace

struct EmbreeScene::Impl {
    std::string error;
    RTCDevice device = nullptr;
    RTCScene scene = nullptr;
    std::vector<float> vertices;  // 3 floats per vertex + 1 of padding (Embree reads 16 bytes)
    std::vector<std::uint32_t> indices;
    std::vector<glm::dvec3> normals;
    std::vector<std::uint8_t> culls;
    std::vector<glm::vec2> uvs;        // 3 per triangle, or empty
    std::vector<std::uint16_t> alpha;  // texture index per triangle (kOpaque), or empty
    std::vector<AlphaTexture> textures;

    glm::dvec3 vertex(std::uint32_t t, int k) const {
        const float* v = &vertices[9 * std::size_t(t) + 3 * std::size_t(k)];
        return {v[0], v[1], v[2]};
    }

    // The CONTRACT's alpha test at the ray's crossing of the triangle's plane, barycentrics
    // taken in double (Embree's float u, v would move texel boundaries by its rounding).
    bool isHole(std::uint32_t t, const glm::dvec3& org, const glm::dvec3& dir) const {
        if (alpha.empty() || alpha[t] == kOpaque) return false;
        const AlphaTexture& tex = textures[alpha[t]];
        const glm::dvec3 v0 = vertex(t, 0), e1 = vertex(t, 1) - v0, e2 = vertex(t, 2) - v0;
        const glm::dvec3 p = glm::cross(dir, e2);
        const double det = glm::dot(e1, p);
        if (det == 0.0 || tex.width == 0 || tex.height == 0) return true;
        const glm::dvec3 s = org - v0;
        const double b1 = glm::dot(s, p) / det;
        const double b2 = glm::dot(dir, glm::cross(s, e1)) / det;
        const glm::dvec2 uv = (1.0 - b1 - b2) * glm::dvec2(uvs[3 * std::size_t(t)]) +
                              b1 * glm::dvec2(uvs[3 * std::size_t(t) + 1]) +
                              b2 * glm::dvec2(uvs[3 * std::size_t(t) + 2]);
        auto wrap = [](double c, std::uint32_t n) {
            const double f = std::floor(c * double(n));
            const double m = f - double(n) * std::floor(f / double(n));
            return std::min(std::uint32_t(m), n - 1);
        };
        const std::uint32_t x = wrap(uv.x, tex.width), y = wrap(uv.y, tex.height);
        return float(tex.alpha[std::size_t(y) * tex.width + x]) < tex.cutoff * 255.0f;
    }

    static void filter(const RTCFilterFunctionNArguments* args) {
        const Impl& self = *static_cast<const Impl*>(args->geometryUserPtr);
        auto& q = *reinterpret_cast<QueryContext*>(args->context);
        const unsigned n = args->N;
        for (unsigned i = 0; i < n; ++i) {
            if (args->valid[i] != -1) continue;
            const std::uint32_t t = RTCHitN_primID(args->hit, n, i);
            const glm::dvec3 org(RTCRayN_org_x(args->ray, n, i), RTCRayN_org_y(args->ray, n, i),
                                 RTCRayN_org_z(args->ray, n, i));
            const glm::dvec3 dir(RTCRayN_dir_x(args->ray, n, i), RTCRayN_dir_y(args->ray, n, i),
                                 RTCRayN_dir_z(args->ray, n, i));
            EmbreeCrossing c;
            c.triangle = t;
            c.t = RTCRayN_tfar(args->ray, n, i);  // the candidate's distance, during the filter
            c.excluded = t == q.exclude;
            c.hole = self.isHole(t, org, dir);
            // Edge-on (dot 0) counts as seen from behind, as for any zero-area view.
            c.culled = !c.hole && self.culls[t] && !(glm::dot(self.normals[t], dir) < 0.0);
            const bool degenerate = !(glm::dot(self.normals[t], self.normals[t]) > 0.0);
            if (q.kind == QueryKind::kCollect) {
                q.collected->push_back(c);
                args->valid[i] = 0;  // keep going: we want them all
            } else if (c.excluded || c.hole || c.culled || degenerate) {
                args->valid[i] = 0;
            }
        }
    }

    void create(const TriangleInput& in, unsigned buildThreads) {
        const std::string config =
            (buildThreads ? "threads=" + std::to_string(buildThreads) + "," : std::string()) +
            "verbose=0";
        device = rtcNewDevice(config.c_str());
        if (!device) {
            error = "embree: rtcNewDevice failed, error " +
                    std::to_string(int(rtcGetDeviceError(nullptr)));
            return;
        }
        rtcSetDeviceErrorFunction(device, recordError, &error);
        // A build with back-face culling compiled in would cull every triangle's back face,
        // also the two-sided ones; the filter needs to see every candidate.
        if (rtcGetDeviceProperty(device, RTC_DEVICE_PROPERTY_BACKFACE_CULLING_ENABLED)) {
            error = "embree: this Embree build culls back faces (EMBREE_BACKFACE_CULLING)";
            return;
        }
        if (!rtcGetDeviceProperty(device, RTC_DEVICE_PROPERTY_FILTER_FUNCTION_SUPPORTED)) {
            error = "embree: this Embree build has no filter functions";
            return;
        }
        const std::size_t count = in.count;
        vertices.assign(9 * count + 1, 0.0f);
        std::copy_n(&in.positions[0].x, 9 * count, vertices.begin());
        indices.resize(3 * count);
        for (std::size_t i = 0; i < indices.size(); ++i)
            indices[i] = std::uint32_t(i);
        normals.resize(count);
        culls.resize(count);
        const bool masked = in.alphaMask != nullptr && in.uvs != nullptr;
        if (masked) {
            uvs.assign(in.uvs, in.uvs + 3 * count);
            alpha.assign(in.alphaMask, in.alphaMask + count);
            for (const AlphaMask& m : in.alphaMasks) {
                AlphaTexture t;
                t.width = m.width;
                t.height = m.height;
                t.cutoff = m.cutoff;
                if (m.alpha) t.alpha.assign(m.alpha, m.alpha + std::size_t(m.width) * m.height);
                textures.push_back(std::move(t));
            }
            for (std::uint16_t& a : alpha)
                if (a != kOpaque && a >= textures.size()) a = kOpaque;
        }
        for (std::uint32_t t = 0; t < count; ++t) {
            const glm::dvec3 v0 = vertex(t, 0);
            const glm::dvec3 n = glm::cross(vertex(t, 1) - v0, vertex(t, 2) - v0);
            normals[t] = std::isfinite(n.x + n.y + n.z) ? n : glm::dvec3(0.0);
            const bool tested = masked && alpha[t] != kOpaque;
            culls[t] = !tested && in.flags != nullptr && (in.flags[t] & kTriangleClosed) != 0;
        }

        scene = rtcNewScene(device);
        rtcSetSceneFlags(scene, RTC_SCENE_FLAG_ROBUST);
        rtcSetSceneBuildQuality(scene, RTC_BUILD_QUALITY_HIGH);
        RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
        rtcSetSharedGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                   vertices.data(), 0, 3 * sizeof(float), 3 * count);
        rtcSetSharedGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                   indices.data(), 0, 3 * sizeof(std::uint32_t), count);
        rtcSetGeometryUserData(geometry, this);
        rtcSetGeometryIntersectFilterFunction(geometry, &Impl::filter);
        rtcSetGeometryOccludedFilterFunction(geometry, &Impl::filter);
        rtcCommitGeometry(geometry);
        rtcAttachGeometryByID(scene, geometry, 0);
        rtcReleaseGeometry(geometry);
        rtcCommitScene(scene);
    }

    bool ready() const { return error.empty() && scene != nullptr; }
};

namespace {

RTCRay makeRay(const glm::vec3& origin, const glm::vec3& dir, float tnear, float tfar) {
    RTCRay r;
    r.org_x = origin.x;
    r.org_y = origin.y;
    r.org_z = origin.z;
    r.dir_x = dir.x;
    r.dir_y = dir.y;
    r.dir_z = dir.z;
    r.tnear = tnear;
    r.tfar = tfar;
    r.time = 0.0f;
    r.mask = 0xffffffffu;
    r.id = 0;
    r.flags = 0;
    return r;
}

}  // namespace

EmbreeScene::EmbreeScene(const TriangleInput& triangles, unsigned buildThreads)
    : impl_(std::make_unique<Impl>()) {
    if (triangles.count == 0 || triangles.positions == nullptr) {
        impl_->error = "embree: no triangles";
        return;
    }
    impl_->create(triangles, buildThreads);
}

EmbreeScene::~EmbreeScene() {
    if (impl_->scene) rtcReleaseScene(impl_->scene);
    if (impl_->device) rtcReleaseDevice(impl_->device);
}

const std::string& EmbreeScene::error() const {
    return impl_->error;
}

std::size_t EmbreeScene::size() const {
    return impl_->normals.size();
}

EmbreeHit EmbreeScene::intersect(const glm::vec3& origin, const glm::vec3& dir) const {
    EmbreeHit out;
    if (!impl_->ready()) return out;
    QueryContext q;
    rtcInitIntersectContext(&q.base);
    q.kind = QueryKind::kTrace;
    RTCRayHit rh;
    rh.ray = makeRay(origin, dir, 0.0f, std::numeric_limits<float>::infinity());
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(impl_->scene, &q.base, &rh);
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return out;
    out.triangle = rh.hit.primID;
    out.distance = rh.ray.tfar;
    return out;
}

bool EmbreeScene::occluded(const glm::vec3& origin, const glm::vec3& dir, float tnear, float tfar,
                           std::uint32_t exclude) const {
    if (!impl_->ready()) return false;
    QueryContext q;
    rtcInitIntersectContext(&q.base);
    q.kind = QueryKind::kTrace;
    q.exclude = exclude;
    RTCRay ray = makeRay(origin, dir, tnear, tfar);
    rtcOccluded1(impl_->scene, &q.base, &ray);
    return ray.tfar < 0.0f;  // Embree marks an occluded ray with tfar = -inf
}

EmbreeHit EmbreeScene::nearestOccluder(const glm::vec3& origin, const glm::vec3& dir, float tnear,
                                       float tfar, std::uint32_t exclude) const {
    EmbreeHit out;
    if (!impl_->ready()) return out;
    QueryContext q;
    rtcInitIntersectContext(&q.base);
    q.kind = QueryKind::kTrace;
    q.exclude = exclude;
    RTCRayHit rh;
    rh.ray = makeRay(origin, dir, tnear, tfar);
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(impl_->scene, &q.base, &rh);
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return out;
    out.triangle = rh.hit.primID;
    out.distance = rh.ray.tfar;
    return out;
}

std::vector<EmbreeCrossing> EmbreeScene::crossings(const glm::vec3& origin, const glm::vec3& dir,
                                                   float tnear, float tfar,
                                                   std::uint32_t exclude) const {
    std::vector<EmbreeCrossing> out;
    if (!impl_->ready()) return out;
    QueryContext q;
    rtcInitIntersectContext(&q.base);
    q.kind = QueryKind::kCollect;
    q.exclude = exclude;
    q.collected = &out;
    RTCRayHit rh;
    rh.ray = makeRay(origin, dir, tnear, tfar);
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(impl_->scene, &q.base, &rh);
    std::sort(out.begin(), out.end(), [](const EmbreeCrossing& a, const EmbreeCrossing& b) {
        return a.t < b.t || (a.t == b.t && a.triangle < b.triangle);
    });
    // Robust traversal may report a triangle twice (from two BVH leaves); keep one.
    out.erase(std::unique(out.begin(), out.end(),
                          [](const EmbreeCrossing& a, const EmbreeCrossing& b) {
                              return a.triangle == b.triangle && a.t == b.t;
                          }),
              out.end());
    return out;
}

glm::dvec3 EmbreeScene::vertex(std::uint32_t triangle, int k) const {
    return impl_->vertex(triangle, k);
}

const glm::dvec3& EmbreeScene::normal(std::uint32_t triangle) const {
    return impl_->normals[triangle];
}

bool EmbreeScene::culls(std::uint32_t triangle) const {
    return impl_->culls[triangle] != 0;
}

}  // namespace gnomon::reference
