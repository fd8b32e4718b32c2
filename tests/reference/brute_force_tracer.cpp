#include "brute_force_tracer.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <functional>
#include <thread>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace gnomon::reference {

namespace {

constexpr double kPi = 3.14159265358979323846;

double capped(double margin) {
    return std::min(std::abs(margin), kMarginCap);
}

// Rows are handed out one at a time: per-row cost varies a lot (sky versus dense geometry).
void forEachRow(std::uint32_t rows, unsigned threads,
                const std::function<void(std::uint32_t)>& body) {
    if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
    threads = std::min<unsigned>(threads, std::max<std::uint32_t>(rows, 1));
    std::atomic<std::uint32_t> next{0};
    auto work = [&] {
        for (std::uint32_t y; (y = next.fetch_add(1)) < rows;)
            body(y);
    };
    std::vector<std::thread> pool;
    for (unsigned i = 1; i < threads; ++i)
        pool.emplace_back(work);
    work();
    for (std::thread& t : pool)
        t.join();
}

}  // namespace

Triangles toDouble(const TriangleInput& input) {
    Triangles out;
    out.vertices.resize(3 * input.count);
    out.closed.resize(input.count);
    for (std::size_t i = 0; i < 3 * input.count; ++i)
        out.vertices[i] = glm::dvec3(input.positions[i]);
    if (input.alphaMask) {
        out.alpha.resize(input.count, nullptr);
        out.uvs.resize(3 * input.count);
        for (std::size_t i = 0; i < input.count; ++i)
            if (input.alphaMask[i] != kOpaque) out.alpha[i] = &input.alphaMasks[input.alphaMask[i]];
        for (std::size_t i = 0; i < 3 * input.count; ++i)
            out.uvs[i] = glm::dvec2(input.uvs[i]);
    }
    for (std::size_t i = 0; i < input.count; ++i)
        out.closed[i] = input.flags != nullptr && (input.flags[i] & kTriangleClosed) != 0 &&
                        out.mask(i) == nullptr;
    return out;
}

bool alphaSolid(const Triangles& triangles, std::size_t tri, const glm::dvec3& w, double& margin) {
    const AlphaMask& m = *triangles.mask(tri);
    const glm::dvec2 uv = w.x * triangles.uvs[3 * tri] + w.y * triangles.uvs[3 * tri + 1] +
                          w.z * triangles.uvs[3 * tri + 2];
    if (!std::isfinite(uv.x) || !std::isfinite(uv.y)) {
        margin = kMarginCap;
        return true;
    }
    const double x = uv.x * m.width, y = uv.y * m.height;
    const double fx = std::floor(x), fy = std::floor(y);
    margin = std::min(std::min(x - fx, fx + 1.0 - x), std::min(y - fy, fy + 1.0 - y));
    auto wrap = [](double v, std::uint32_t n) {
        const double r = v - double(n) * std::floor(v / double(n));
        return std::min<std::uint32_t>(std::uint32_t(r), n - 1);
    };
    const std::uint8_t a = m.alpha[std::size_t(wrap(fy, m.height)) * m.width + wrap(fx, m.width)];
    return double(a) >= double(m.cutoff) * 255.0;
}

glm::dvec3 PixelCamera::direction(std::uint32_t x, std::uint32_t y) const {
    const double px = (double(x) + 0.5 - 0.5 * double(width)) * pixelSize;
    const double py = (double(y) + 0.5 - 0.5 * double(height)) * pixelSize;
    return glm::normalize(forward + px * right - py * up);
}

std::optional<PixelCamera> makePixelCamera(const Camera& camera) {
    PixelCamera pc;
    pc.eye = glm::dvec3(camera.eye);
    const glm::dvec3 f = glm::dvec3(camera.target) - pc.eye;
    const double fl = glm::length(f);
    if (!(fl > 0.0) || !std::isfinite(fl)) return std::nullopt;
    pc.forward = f / fl;
    const glm::dvec3 r = glm::cross(pc.forward, glm::dvec3(camera.up));
    const double rl = glm::length(r);
    if (!(rl > 0.0) || !std::isfinite(rl)) return std::nullopt;
    pc.right = r / rl;
    pc.up = glm::cross(pc.right, pc.forward);
    const double fov = camera.fovYDegrees;
    if (!(fov > 0.0 && fov < 180.0) || camera.width == 0 || camera.height == 0) return std::nullopt;
    pc.width = camera.width;
    pc.height = camera.height;
    pc.pixelSize = 2.0 * std::tan(0.5 * fov * kPi / 180.0) / double(camera.height);
    return pc;
}

OriginView::OriginView(const Triangles& triangles, const glm::dvec3& origin)
    : triangles_(&triangles), origin_(origin) {
    entries_.resize(triangles.size());
    for (std::size_t i = 0; i < triangles.size(); ++i) {
        Entry& e = entries_[i];
        const glm::dvec3 a = triangles.vertex(i, 0) - origin;
        const glm::dvec3 b = triangles.vertex(i, 1) - origin;
        const glm::dvec3 c = triangles.vertex(i, 2) - origin;
        const glm::dvec3 planes[3] = {glm::cross(b, c), glm::cross(c, a), glm::cross(a, b)};
        const glm::dvec3 n = glm::cross(triangles.vertex(i, 1) - triangles.vertex(i, 0),
                                        triangles.vertex(i, 2) - triangles.vertex(i, 0));
        const double nl = glm::length(n);
        if (!(nl > 0.0) || !std::isfinite(nl)) {
            for (glm::dvec3& p : e.edgePlane)
                p = glm::dvec3(0.0);
            e.normal = glm::dvec3(0.0);
            e.planeDistance = std::numeric_limits<double>::quiet_NaN();
            continue;
        }
        e.normal = n / nl;
        e.planeDistance = glm::dot(e.normal, a);
        // Inside the ray cone of the triangle all three triple products share the sign of det.
        const double sign = glm::dot(a, planes[0]) >= 0.0 ? 1.0 : -1.0;
        for (int k = 0; k < 3; ++k) {
            const double l = glm::length(planes[k]);
            e.edgePlane[k] = l > 0.0 ? planes[k] * (sign / l) : glm::dvec3(0.0);
        }
    }
}

LineTest OriginView::test(std::size_t tri, const glm::dvec3& d, double inverseLength) const {
    const Entry& e = entries_[tri];
    LineTest r;
    if (std::isnan(e.planeDistance)) return r;  // degenerate: never hit, never near a tie
    r.edge = kInf;
    for (int k = 0; k < 3; ++k) {
        r.edge = std::min(r.edge, glm::dot(d, e.edgePlane[k]) * inverseLength);
        if (r.edge < -kMarginCap) return r;  // a clear miss: no margin, no distance needed
    }
    const double nd = glm::dot(e.normal, d);
    r.cosine = nd * inverseLength;
    if (nd != 0.0) r.t = e.planeDistance / nd;
    return r;
}

double OriginView::missDistance(std::size_t tri, const glm::dvec3& d, int ignoreEdge) const {
    const Entry& e = entries_[tri];
    if (std::isnan(e.planeDistance)) return 1.0;
    const glm::dvec3 u = glm::normalize(d);
    double s[3];
    for (int k = 0; k < 3; ++k)
        s[k] = k == ignoreEdge ? 1.0 : glm::dot(u, e.edgePlane[k]);
    // Inside: a hit, or, with `ignoreEdge`, a miss decided by that edge alone.
    if (s[0] >= 0.0 && s[1] >= 0.0 && s[2] >= 0.0) return ignoreEdge < 0 ? 0.0 : 1.0;
    // The nearest point of a convex cone lies on a face whose projection is feasible, or on
    // one of its edge rays (the vertex directions).
    double best = 1.0;
    for (int k = 0; k < 3; ++k) {
        const glm::dvec3 v = triangles_->vertex(tri, k) - origin_;
        if (glm::dot(u, v) > 0.0)
            best = std::min(best, glm::length(glm::cross(u, glm::normalize(v))));
        if (s[k] >= 0.0) continue;
        // The face of edge k is {b v_(k+1) + c v_(k+2) : b, c >= 0}; its other two planes
        // each contain one of those vertices, so their signs at the projection p are those
        // of c and b. That is the whole test: a vertex behind the origin (v . u < 0) still
        // spans the face, which is why no "p in front of a vertex" condition belongs here.
        const glm::dvec3 p = u - s[k] * e.edgePlane[k];
        bool feasible = true;
        for (int j = 0; j < 3; ++j)
            feasible =
                feasible && (j == k || j == ignoreEdge || glm::dot(p, e.edgePlane[j]) >= 0.0);
        if (feasible) best = std::min(best, -s[k]);
    }
    return best;
}

glm::dvec3 OriginView::barycentric(std::size_t tri, const glm::dvec3& d) const {
    const glm::dvec3 a = triangles_->vertex(tri, 0) - origin_;
    const glm::dvec3 b = triangles_->vertex(tri, 1) - origin_;
    const glm::dvec3 c = triangles_->vertex(tri, 2) - origin_;
    const glm::dvec3 w(glm::dot(d, glm::cross(b, c)), glm::dot(d, glm::cross(c, a)),
                       glm::dot(d, glm::cross(a, b)));
    return w / (w.x + w.y + w.z);
}

double OriginView::crossingCondition(std::size_t tri) const {
    const Entry& e = entries_[tri];
    const double plane = std::abs(e.planeDistance);
    if (!(plane > 0.0)) return kInf;
    // A float normal rounded once per component is off by ~eps |n_i| in each, plus ~eps^2 of
    // the products it is the difference of (m_i / |N|, large only for slivers whose normal
    // component cancels), so the plane's distance from the origin is known to
    // ~eps x sum_i |v_i| (|n_i| + 2^-26 m_i / |N|) at a vertex v, not to eps x |v|: an occluder
    // in a plane of constant y is placed to ~eps of its own height however wide it is.
    const glm::dvec3 v0 = triangles_->vertex(tri, 0);
    const glm::dvec3 e1 = glm::abs(triangles_->vertex(tri, 1) - v0);
    const glm::dvec3 e2 = glm::abs(triangles_->vertex(tri, 2) - v0);
    const glm::dvec3 m(e1.y * e2.z + e1.z * e2.y, e1.z * e2.x + e1.x * e2.z,
                       e1.x * e2.y + e1.y * e2.x);
    const double length =
        glm::length(glm::cross(triangles_->vertex(tri, 1) - v0, triangles_->vertex(tri, 2) - v0));
    const glm::dvec3 weight = glm::abs(e.normal) + (0x1p-26 / length) * m;
    double extent = 0.0;
    for (int k = 0; k < 3; ++k)
        extent = std::max(extent, glm::dot(glm::abs(triangles_->vertex(tri, k) - origin_), weight));
    return std::max(1.0, extent / plane);
}

ParallelView::ParallelView(const Triangles& triangles, const glm::dvec3& travel, double scale)
    : triangles_(&triangles), u_(-glm::normalize(travel)), scale_(scale) {
    entries_.resize(triangles.size());
    for (std::size_t i = 0; i < triangles.size(); ++i) {
        Entry& e = entries_[i];
        const glm::dvec3 v[3] = {triangles.vertex(i, 0), triangles.vertex(i, 1),
                                 triangles.vertex(i, 2)};
        const glm::dvec3 n = glm::cross(v[1] - v[0], v[2] - v[0]);
        const double nl = glm::length(n);
        e.degenerate = !(nl > 0.0) || !std::isfinite(nl) || glm::dot(n, u_) == 0.0;
        if (e.degenerate) continue;
        e.normal = n / nl;
        const glm::dvec3 centroid = (v[0] + v[1] + v[2]) / 3.0;
        for (int k = 0; k < 3; ++k) {
            const glm::dvec3& a = v[(k + 1) % 3];
            const glm::dvec3 m = glm::cross(v[(k + 2) % 3] - a, u_);
            const double l = glm::length(m);
            e.edgePlane[k] = l > 0.0 ? m / l : glm::dvec3(0.0);
            e.edgeOffset[k] = glm::dot(e.edgePlane[k], a);
            if (glm::dot(e.edgePlane[k], centroid) - e.edgeOffset[k] < 0.0) {
                e.edgePlane[k] = -e.edgePlane[k];
                e.edgeOffset[k] = -e.edgeOffset[k];
            }
        }
    }
}

LineTest ParallelView::test(std::size_t tri, const glm::dvec3& p) const {
    const Entry& e = entries_[tri];
    LineTest r;
    if (e.degenerate) return r;
    r.edge = kInf;
    for (int k = 0; k < 3; ++k) {
        r.edge = std::min(r.edge, (glm::dot(e.edgePlane[k], p) - e.edgeOffset[k]) / scale_);
        if (r.edge < -kMarginCap) return r;
    }
    const double nu = glm::dot(e.normal, u_);
    r.cosine = -nu;  // along the light's travel, as OriginView's light-to-point rays
    const double s = glm::dot(e.normal, triangles_->vertex(tri, 0) - p) / nu;
    const double x = 1.0 + s / scale_;
    r.t = x > 0.0 ? 1.0 / x : -1.0;
    return r;
}

double ParallelView::missDistance(std::size_t tri, const glm::dvec3& p, int ignoreEdge) const {
    const Entry& e = entries_[tri];
    if (e.degenerate) return 1.0;
    double best = 0.0;
    bool outside = false;
    for (int k = 0; k < 3; ++k) {
        const double d = (glm::dot(e.edgePlane[k], p) - e.edgeOffset[k]) / scale_;
        if (d >= 0.0 || k == ignoreEdge) continue;
        outside = true;
        best = std::max(best, -d);  // each violated half-space bounds the distance from below
    }
    if (!outside) return ignoreEdge < 0 ? 0.0 : 1.0;
    return best;
}

glm::dvec3 ParallelView::barycentric(std::size_t tri, const glm::dvec3& p) const {
    const glm::dvec3 v[3] = {triangles_->vertex(tri, 0), triangles_->vertex(tri, 1),
                             triangles_->vertex(tri, 2)};
    const glm::dvec3 n = glm::cross(v[1] - v[0], v[2] - v[0]);
    const glm::dvec3 x = p + (glm::dot(n, v[0] - p) / glm::dot(n, u_)) * u_;
    glm::dvec3 w;
    for (int k = 0; k < 3; ++k)
        w[k] = glm::dot(n, glm::cross(v[(k + 2) % 3] - v[(k + 1) % 3], x - v[(k + 1) % 3]));
    return w / (w.x + w.y + w.z);
}

double sceneScale(const Triangles& triangles) {
    glm::dvec3 lo(kInf), hi(-kInf);
    for (const glm::dvec3& v : triangles.vertices) {
        if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) continue;
        lo = glm::min(lo, v);
        hi = glm::max(hi, v);
    }
    const double d = lo.x <= hi.x ? glm::length(hi - lo) : 0.0;
    return d > 0.0 ? d : 1.0;
}

std::vector<Crossing> crossings(const OriginView& view, const Triangles& triangles,
                                const glm::dvec3& d, Culling culling) {
    std::vector<Crossing> out;
    const double inv = 1.0 / glm::length(d);
    for (std::size_t i = 0; i < view.size(); ++i) {
        const LineTest lt = view.test(i, d, inv);
        if (!lt.hits()) continue;
        if (triangles.closed[i] && culling == Culling::kEye && !(lt.cosine < 0.0)) continue;
        if (triangles.closed[i] && culling == Culling::kCasterBack && !(lt.cosine > 0.0)) continue;
        out.push_back({std::uint32_t(i), lt.t, lt.edge});
    }
    return out;
}

namespace {

struct Candidate {
    std::uint32_t id;
    LineTest lt;
};

// Per-ray state of the nearest-hit search: the two nearest accepted hits and the triangles
// that may matter for a margin.
struct EyeSearch {
    glm::dvec3 dir;
    double inv;
    EyeHit hit;
    double second = kInf;
    LineTest best, runnerUp;
    std::vector<Candidate> near;
    std::vector<std::pair<double, double>> alphaTests;  // (t, margin) of alpha-tested hits
};

void visitEye(EyeSearch& r, const OriginView& fromEye, const Triangles& triangles, std::uint32_t i,
              const LineTest& lt, bool closed) {
    if (!(lt.t > 0.0)) return;
    bool accepted = lt.hits() && !(closed && !(lt.cosine < 0.0));
    if (accepted && triangles.mask(i)) {
        double margin = kMarginCap;
        accepted = alphaSolid(triangles, i, fromEye.barycentric(i, r.dir), margin);
        r.alphaTests.emplace_back(lt.t, margin);
    }
    if (accepted) {
        // Strict '<' in ascending id order: equal distances go to the lower id.
        if (lt.t < r.hit.distance) {
            r.second = r.hit.distance;
            r.hit.secondTriangle = r.hit.triangle;
            r.runnerUp = r.best;
            r.hit.distance = lt.t;
            r.hit.triangle = i;
            r.best = lt;
        } else if (lt.t < r.second) {
            r.second = lt.t;
            r.hit.secondTriangle = i;
            r.runnerUp = lt;
        }
    }
    if (std::abs(lt.edge) < kMarginCap || (closed && lt.hits() && std::abs(lt.cosine) < kMarginCap))
        r.near.push_back({i, lt});
}

EyeHit finishEye(EyeSearch& r, const OriginView& fromEye, const Triangles& triangles) {
    EyeHit& hit = r.hit;
    for (const Candidate& c : r.near) {
        const bool closed = triangles.closed[c.id] != 0;
        if (c.id == hit.triangle) {
            hit.edgeMargin = std::min(hit.edgeMargin, capped(c.lt.edge));
            if (closed) hit.cullMargin = std::min(hit.cullMargin, capped(c.lt.cosine));
        } else if (c.lt.t <= hit.distance) {
            if (!c.lt.hits()) {
                hit.edgeMargin =
                    std::min(hit.edgeMargin, capped(fromEye.missDistance(c.id, r.dir)));
            } else if (closed && !(c.lt.cosine < 0.0)) {
                hit.cullMargin = std::min(hit.cullMargin, capped(c.lt.cosine));
            }
        } else if (!c.lt.hits() && hit.hit()) {
            // A near miss just behind the hit, e.g. across the edge two triangles share at a
            // crease: it takes the pixel only if both the miss and the depth order flip, so
            // it is as far from a tie as the larger of the two (depth gap scaled by the
            // grazing factor, as EyeHit::depthGap is judged).
            const double grazing = std::min(std::abs(r.best.cosine), std::abs(c.lt.cosine));
            const double gap = (c.lt.t - hit.distance) / hit.distance * grazing;
            hit.edgeMargin =
                std::min(hit.edgeMargin, capped(std::max(fromEye.missDistance(c.id, r.dir), gap)));
        }
    }
    for (const auto& [t, margin] : r.alphaTests)
        if (t <= hit.distance) hit.alphaMargin = std::min(hit.alphaMargin, capped(margin));
    if (!hit.hit()) return hit;
    if (std::isfinite(r.second)) hit.depthGap = capped((r.second - hit.distance) / hit.distance);
    hit.grazing = std::abs(r.best.cosine);
    if (hit.secondTriangle != kNoHit) hit.secondGrazing = std::abs(r.runnerUp.cosine);
    hit.barycentric = fromEye.barycentric(hit.triangle, r.dir);
    hit.point = hit.barycentric.x * triangles.vertex(hit.triangle, 0) +
                hit.barycentric.y * triangles.vertex(hit.triangle, 1) +
                hit.barycentric.z * triangles.vertex(hit.triangle, 2);
    return hit;
}

// The edge (index of the opposite vertex) triangle `tri` shares with the triangle whose
// vertices are `other`, by exact position, or -1.
int sharedEdge(const Triangles& triangles, std::size_t tri, const glm::dvec3* other) {
    int shared = 0, lone = -1;
    for (int k = 0; k < 3; ++k) {
        const glm::dvec3& v = triangles.vertex(tri, k);
        if (v == other[0] || v == other[1] || v == other[2])
            ++shared;
        else
            lone = k;
    }
    return shared == 2 ? lone : -1;
}

// Per-ray state of a shadow query.
struct ShadowSearch {
    glm::dvec3 q;  // from the light to P: P is at t = 1
    double inv;
    std::uint32_t exclude;
    glm::dvec3 hitVertices[3];
    double nearestToP = 0.0;
    // Occluders: the best edge margin among those well inside the segment, and over all of
    // them the best edge margin and the best distance to the segment's ends.
    struct Occluders {
        double robustEdge = -1.0, anyEdge = -1.0, end = -1.0;
    } decisive, frontOfSolid;
    // Lit: the nearest near miss, and the nearest crossing just behind P.
    double missEdge = kInf, behindP = kInf;
    // Alpha: the most robust solid occluder's margin, and the least robust hole crossed.
    double occluderAlpha = -1.0, holeAlpha = kInf;
    ShadowHit s;
};

// The ray argument of a view's tests: the light-to-point vector for a point light, the point
// itself for a directional light.
const glm::dvec3& rayOf(const ShadowSearch& r, const OriginView&) {
    return r.q;
}
glm::dvec3 rayOf(const ShadowSearch& r, const ParallelView&) {
    return r.q;
}

template <class View>
void visitShadow(ShadowSearch& r, const View& view, const Triangles& triangles, std::uint32_t i,
                 const LineTest& lt) {
    if (i == r.exclude || !(lt.t > 0.0)) return;
    if (lt.hits() && lt.t < 1.0 && triangles.mask(i)) {
        double margin = kMarginCap;
        const bool solid = alphaSolid(triangles, i, view.barycentric(i, rayOf(r, view)), margin);
        if (!solid) {
            r.holeAlpha = std::min(r.holeAlpha, margin);
            return;
        }
        r.occluderAlpha = std::max(r.occluderAlpha, margin);
    } else if (lt.hits() && lt.t < 1.0) {
        r.occluderAlpha = kMarginCap;
    }
    if (lt.hits()) {
        if (lt.t < 1.0) {
            r.s.occluded = true;
            if (lt.t > r.nearestToP) {
                r.nearestToP = lt.t;
                r.s.occluder = i;
            }
            // A closed solid blocks the segment iff the segment crosses one of its faces that
            // show their back to the light (the exit), so the robustness of a solid's
            // occlusion is that of its back-face crossings; front faces of closed meshes only
            // decide when nothing else does (P inside a solid).
            const bool decisive = !triangles.closed[i] || lt.cosine > 0.0;
            const double end = std::min(lt.t, 1.0 - lt.t) / view.crossingCondition(i);
            ShadowSearch::Occluders& o = decisive ? r.decisive : r.frontOfSolid;
            if (end >= kMarginCap) o.robustEdge = std::max(o.robustEdge, lt.edge);
            o.anyEdge = std::max(o.anyEdge, lt.edge);
            o.end = std::max(o.end, end);
        } else {
            r.behindP = std::min(r.behindP, (lt.t - 1.0) / view.crossingCondition(i));
        }
    } else if (lt.t < 1.0 && std::abs(lt.edge) < kMarginCap) {
        r.missEdge =
            std::min(r.missEdge,
                     view.missDistance(i, rayOf(r, view), sharedEdge(triangles, i, r.hitVertices)));
    }
}

// An occluded point stays occluded while any one occluder is robust; a lit point stays lit
// while no near miss or crossing just behind P flips.
ShadowHit finishShadow(ShadowSearch& r) {
    if (r.s.occluded) {
        const ShadowSearch::Occluders& o = r.decisive.anyEdge >= 0.0 ? r.decisive : r.frontOfSolid;
        if (o.robustEdge >= 0.0) {
            r.s.edgeMargin = capped(o.robustEdge);
            r.s.endMargin = kMarginCap;
        } else {
            r.s.edgeMargin = capped(o.anyEdge);
            r.s.endMargin = capped(o.end);
        }
        r.s.alphaMargin = capped(r.occluderAlpha);
    } else {
        r.s.edgeMargin = capped(r.missEdge);
        r.s.endMargin = capped(r.behindP);
        r.s.alphaMargin = capped(r.holeAlpha);
    }
    return r.s;
}

// The facing and cone parts of a shadow query, and the segment to trace.
// `l` is the light's position, or for a directional light (scale > 0) the unit vector towards
// it; the search's ray is then the point itself (ParallelView's argument).
ShadowSearch startShadow(const glm::dvec3& l, const Triangles& triangles, const Light& light,
                         const glm::dvec3& eye, const EyeHit& hit, double scale = 0.0) {
    ShadowSearch r;
    ShadowHit& s = r.s;
    const glm::dvec3 p = hit.point;
    const glm::dvec3 v0 = triangles.vertex(hit.triangle, 0);
    glm::dvec3 n = glm::normalize(
        glm::cross(triangles.vertex(hit.triangle, 1) - v0, triangles.vertex(hit.triangle, 2) - v0));
    if (glm::dot(n, eye - p) < 0.0) n = -n;
    r.exclude = hit.triangle;
    for (int k = 0; k < 3; ++k)
        r.hitVertices[k] = triangles.vertex(hit.triangle, k);
    if (light.type == LightType::kDirectional) {
        s.lightDistance = scale;
        const double facing = glm::dot(n, l);
        s.facingAway = facing <= 0.0;
        s.facingMargin = capped(facing);
        r.q = p;
        r.inv = 1.0;
        return r;
    }
    const glm::dvec3 toLight = l - p;
    s.lightDistance = glm::length(toLight);
    const double facing = s.lightDistance > 0.0 ? glm::dot(n, toLight) / s.lightDistance : 0.0;
    s.facingAway = facing <= 0.0;
    s.facingMargin = capped(facing);
    if (light.range > 0.0f) {
        s.outsideRange = s.lightDistance > double(light.range);
        s.rangeMargin = capped((s.lightDistance - double(light.range)) / s.lightDistance);
    }
    if (light.type == LightType::kSpot) {
        const glm::dvec3 axis = glm::normalize(glm::dvec3(light.direction));
        const double c = std::clamp(glm::dot(axis, -toLight) / s.lightDistance, -1.0, 1.0);
        const double angle = std::acos(c);
        const double half = 0.5 * double(light.coneAngleDegrees) * kPi / 180.0;
        s.outsideCone = angle > half;
        s.coneMargin = capped(angle - half);
    }
    r.q = -toLight;
    r.inv = 1.0 / s.lightDistance;
    return r;
}

// Rays in batches, triangles in the outer loop: the triangle table streams through the cache
// once per batch instead of once per ray (the table of a 70k-triangle scene is ~7 MB).
constexpr std::size_t kBatch = 64;

// What differs between a point (or spot) light and a directional one: where the segment
// starts and how a triangle is tested against it.
ShadowSearch startShadowFrom(const OriginView& fromLight, const Triangles& triangles,
                             const Light& light, const glm::dvec3& eye, const EyeHit& hit) {
    return startShadow(fromLight.origin(), triangles, light, eye, hit);
}
ShadowSearch startShadowFrom(const ParallelView& fromLight, const Triangles& triangles,
                             const Light& light, const glm::dvec3& eye, const EyeHit& hit) {
    return startShadow(fromLight.towardLight(), triangles, light, eye, hit, fromLight.scale());
}
LineTest testSegment(const OriginView& fromLight, std::size_t tri, const ShadowSearch& r) {
    return fromLight.test(tri, r.q, r.inv);
}
LineTest testSegment(const ParallelView& fromLight, std::size_t tri, const ShadowSearch& r) {
    return fromLight.test(tri, r.q);
}

template <class View>
ShadowHit traceShadowOf(const View& fromLight, const Triangles& triangles, const Light& light,
                        const glm::dvec3& eye, const EyeHit& hit) {
    if (!hit.hit()) return {};
    ShadowSearch r = startShadowFrom(fromLight, triangles, light, eye, hit);
    for (std::size_t i = 0; i < fromLight.size(); ++i)
        visitShadow(r, fromLight, triangles, std::uint32_t(i), testSegment(fromLight, i, r));
    return finishShadow(r);
}

template <class View>
void traceShadowBatchOf(const View& fromLight, const Triangles& triangles, const Light& light,
                        const glm::dvec3& eye, std::span<const EyeHit> hits,
                        std::span<ShadowHit> out) {
    std::vector<ShadowSearch> rays;
    std::vector<std::size_t> slot;
    for (std::size_t b = 0; b < hits.size(); b += kBatch) {
        const std::size_t n = std::min(kBatch, hits.size() - b);
        rays.clear();
        slot.clear();
        for (std::size_t k = 0; k < n; ++k) {
            if (!hits[b + k].hit()) {
                out[b + k] = ShadowHit{};
                continue;
            }
            rays.push_back(startShadowFrom(fromLight, triangles, light, eye, hits[b + k]));
            slot.push_back(b + k);
        }
        for (std::size_t i = 0; i < fromLight.size(); ++i)
            for (ShadowSearch& r : rays)
                visitShadow(r, fromLight, triangles, std::uint32_t(i),
                            testSegment(fromLight, i, r));
        for (std::size_t k = 0; k < rays.size(); ++k)
            out[slot[k]] = finishShadow(rays[k]);
    }
}

}  // namespace

EyeHit traceEye(const OriginView& fromEye, const Triangles& triangles, const glm::dvec3& dir) {
    EyeSearch r;
    r.dir = dir;
    r.inv = 1.0 / glm::length(dir);
    for (std::size_t i = 0; i < fromEye.size(); ++i)
        visitEye(r, fromEye, triangles, std::uint32_t(i), fromEye.test(i, dir, r.inv),
                 triangles.closed[i] != 0);
    return finishEye(r, fromEye, triangles);
}

void traceEyeBatch(const OriginView& fromEye, const Triangles& triangles,
                   std::span<const glm::dvec3> dirs, std::span<EyeHit> out) {
    std::vector<EyeSearch> rays(std::min(kBatch, dirs.size()));
    for (std::size_t b = 0; b < dirs.size(); b += kBatch) {
        const std::size_t n = std::min(kBatch, dirs.size() - b);
        for (std::size_t k = 0; k < n; ++k) {
            rays[k] = EyeSearch{};
            rays[k].dir = dirs[b + k];
            rays[k].inv = 1.0 / glm::length(dirs[b + k]);
        }
        for (std::size_t i = 0; i < fromEye.size(); ++i) {
            const bool closed = triangles.closed[i] != 0;
            for (std::size_t k = 0; k < n; ++k)
                visitEye(rays[k], fromEye, triangles, std::uint32_t(i),
                         fromEye.test(i, rays[k].dir, rays[k].inv), closed);
        }
        for (std::size_t k = 0; k < n; ++k)
            out[b + k] = finishEye(rays[k], fromEye, triangles);
    }
}

ShadowHit traceShadow(const OriginView& fromLight, const Triangles& triangles, const Light& light,
                      const glm::dvec3& eye, const EyeHit& hit) {
    return traceShadowOf(fromLight, triangles, light, eye, hit);
}

void traceShadowBatch(const OriginView& fromLight, const Triangles& triangles, const Light& light,
                      const glm::dvec3& eye, std::span<const EyeHit> hits,
                      std::span<ShadowHit> out) {
    traceShadowBatchOf(fromLight, triangles, light, eye, hits, out);
}

ShadowHit traceShadow(const ParallelView& fromLight, const Triangles& triangles, const Light& light,
                      const glm::dvec3& eye, const EyeHit& hit) {
    return traceShadowOf(fromLight, triangles, light, eye, hit);
}

void traceShadowBatch(const ParallelView& fromLight, const Triangles& triangles, const Light& light,
                      const glm::dvec3& eye, std::span<const EyeHit> hits,
                      std::span<ShadowHit> out) {
    traceShadowBatchOf(fromLight, triangles, light, eye, hits, out);
}

std::uint8_t maskValue(const EyeHit& hit, const ShadowHit& shadow) {
    if (!hit.hit()) return 128;
    return shadow.shadowed() ? 0 : 255;
}

Frame renderFrame(const Triangles& triangles, const Camera& camera, std::span<const Light> lights,
                  unsigned threads) {
    Frame frame;
    const std::optional<PixelCamera> pc = makePixelCamera(camera);
    if (!pc) return frame;
    frame.camera = *pc;
    const std::uint32_t w = pc->width, h = pc->height;
    frame.eye.resize(std::size_t(w) * h);
    const OriginView fromEye(triangles, pc->eye);
    forEachRow(h, threads, [&](std::uint32_t y) {
        std::vector<glm::dvec3> dirs(w);
        for (std::uint32_t x = 0; x < w; ++x)
            dirs[x] = pc->direction(x, y);
        traceEyeBatch(fromEye, triangles, dirs,
                      std::span<EyeHit>(frame.eye.data() + std::size_t(y) * w, w));
    });
    for (const Light& light : lights) {
        std::vector<ShadowHit>& out = frame.shadows.emplace_back(frame.eye.size());
        auto trace = [&](const auto& fromLight) {
            forEachRow(h, threads, [&](std::uint32_t y) {
                const std::size_t row = std::size_t(y) * w;
                traceShadowBatch(fromLight, triangles, light, pc->eye,
                                 std::span<const EyeHit>(frame.eye.data() + row, w),
                                 std::span<ShadowHit>(out.data() + row, w));
            });
        };
        if (light.type == LightType::kDirectional)
            trace(ParallelView(triangles, glm::dvec3(light.direction), sceneScale(triangles)));
        else
            trace(OriginView(triangles, glm::dvec3(light.position)));
    }
    return frame;
}

namespace {

// Does the open segment p -> p + d (t in (0, 1)) cross triangle `tri` (edges inclusive)? The
// crossing's barycentric weights go to `w`. Moeller and Trumbore, in double.
bool segmentCrosses(const Triangles& triangles, std::size_t tri, const glm::dvec3& p,
                    const glm::dvec3& d, glm::dvec3& w) {
    const glm::dvec3& v0 = triangles.vertex(tri, 0);
    const glm::dvec3 e1 = triangles.vertex(tri, 1) - v0, e2 = triangles.vertex(tri, 2) - v0;
    const glm::dvec3 pv = glm::cross(d, e2);
    const double det = glm::dot(e1, pv);
    if (det == 0.0 || !std::isfinite(det)) return false;  // parallel or degenerate
    const double inv = 1.0 / det;
    const glm::dvec3 s = p - v0;
    const double u = glm::dot(s, pv) * inv;
    if (u < 0.0 || u > 1.0) return false;
    const glm::dvec3 qv = glm::cross(s, e1);
    const double v = glm::dot(d, qv) * inv;
    if (v < 0.0 || u + v > 1.0) return false;
    const double t = glm::dot(e2, qv) * inv;
    if (!(t > 0.0 && t < 1.0)) return false;
    w = glm::dvec3(1.0 - u - v, u, v);
    return true;
}

}  // namespace

double areaVisibility(const Triangles& triangles, const glm::dvec3& eye, const EyeHit& hit,
                      std::span<const glm::dvec3> samples) {
    if (!hit.hit() || samples.empty()) return 0.0;
    const glm::dvec3 p = hit.point;
    const glm::dvec3 v0 = triangles.vertex(hit.triangle, 0);
    glm::dvec3 n =
        glm::cross(triangles.vertex(hit.triangle, 1) - v0, triangles.vertex(hit.triangle, 2) - v0);
    if (glm::dot(n, eye - p) < 0.0) n = -n;
    // Every segment lies in the cone from p over the samples' bounding ball (centre c, radius
    // r): a triangle whose own bounding ball stays farther than r from the segment p -> c
    // cannot cross any of them (a conservative filter; each survivor is tested per sample).
    glm::dvec3 c(0.0);
    for (const glm::dvec3& s : samples)
        c += s;
    c /= double(samples.size());
    double r = 0.0;
    for (const glm::dvec3& s : samples)
        r = std::max(r, glm::length(s - c));
    std::vector<std::uint32_t> near;
    const glm::dvec3 axis = c - p;
    const double axis2 = glm::dot(axis, axis);
    for (std::size_t i = 0; i < triangles.size(); ++i) {
        if (i == hit.triangle) continue;
        const glm::dvec3 a = triangles.vertex(i, 0), b = triangles.vertex(i, 1),
                         e = triangles.vertex(i, 2);
        const glm::dvec3 m = (a + b + e) / 3.0;
        const double rho =
            std::max(glm::length(a - m), std::max(glm::length(b - m), glm::length(e - m)));
        if (!std::isfinite(rho)) continue;
        const double t = axis2 > 0.0 ? std::clamp(glm::dot(m - p, axis) / axis2, 0.0, 1.0) : 0.0;
        if (glm::length(m - (p + t * axis)) <= rho + r * 1.000001 + 1e-12)
            near.push_back(std::uint32_t(i));
    }
    std::size_t visible = 0;
    for (const glm::dvec3& s : samples) {
        const glm::dvec3 d = s - p;
        if (!(glm::dot(n, d) > 0.0)) continue;
        bool blocked = false;
        for (std::uint32_t i : near) {
            glm::dvec3 w;
            if (!segmentCrosses(triangles, i, p, d, w)) continue;
            double margin = 0.0;
            if (triangles.mask(i) && !alphaSolid(triangles, i, w, margin)) continue;
            blocked = true;
            break;
        }
        visible += blocked ? 0 : 1;
    }
    return double(visible) / double(samples.size());
}

double pointTriangleDistance(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b,
                             const glm::dvec3& c) {
    // Closest point by Voronoi regions (Ericson, Real-Time Collision Detection, 5.1.5).
    const glm::dvec3 ab = b - a, ac = c - a, ap = p - a;
    const double d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
    if (d1 <= 0.0 && d2 <= 0.0) return glm::length(p - a);
    const glm::dvec3 bp = p - b;
    const double d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
    if (d3 >= 0.0 && d4 <= d3) return glm::length(p - b);
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return glm::length(p - (a + ab * (d1 / (d1 - d3))));
    const glm::dvec3 cp = p - c;
    const double d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
    if (d6 >= 0.0 && d5 <= d6) return glm::length(p - c);
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return glm::length(p - (a + ac * (d2 / (d2 - d6))));
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0)
        return glm::length(p - (b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)))));
    const double denom = 1.0 / (va + vb + vc);
    const glm::dvec3 closest = a + ab * (vb * denom) + ac * (vc * denom);
    return glm::length(p - closest);
}

}  // namespace gnomon::reference
