// courtyard-gen: writes the default scene, assets/courtyard.glb (see assets/README.md).
//
//   courtyard-gen OUT.glb [--seed N]
//
// Every solid mesh is checked to be closed and outward-facing, and every open one (leaf cards,
// cloth) to have sound triangles, before the file is written; the solids again after reading
// the file back, with the images, skins and animations; any failure is one line on stderr and
// exit status 1.

#include <cerrno>
#include <cinttypes>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <string>

#include <glm/vec4.hpp>

#include "closure_check.h"
#include "courtyard_layout.h"
#include "glb_readback.h"
#include "gltf_writer.h"
#include "surface_check.h"

namespace {

using namespace gnomon::courtyard;

constexpr const char* kUsage = "usage: courtyard-gen OUT.glb [--seed N]";

bool parseSeed(const std::string& text, std::uint64_t& seed) {
    if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos) return false;
    errno = 0;
    char* end = nullptr;
    const unsigned long long v = std::strtoull(text.c_str(), &end, 10);
    if (errno != 0 || *end != '\0') return false;
    seed = v;
    return true;
}

void printSummary(const CourtyardScene& scene, const std::vector<ClosureReport>& reports,
                  std::uintmax_t fileBytes) {
    const std::vector<MeshUse> uses = meshUses(scene);
    std::printf("%-24s %6s %5s %7s %5s  %s\n", "mesh", "tris", "inst", "total", "parts",
                "edge min/mean/max (m)");
    std::size_t total = 0, instances = 0, closedTotal = 0, closedMeshes = 0;
    glm::dvec3 lo(INFINITY), hi(-INFINITY);
    for (std::size_t m = 0; m < scene.meshes.size(); ++m) {
        const std::size_t tris = scene.meshes[m].triangleCount();
        const bool closed = scene.meshes[m].closed;
        char parts[16];
        std::snprintf(parts, sizeof parts, "%zu", reports[m].components);
        std::printf("%-24s %6zu %5zu %7zu %5s  %.2f/%.2f/%.2f\n", scene.meshes[m].name.c_str(),
                    tris, uses[m].instances, tris * uses[m].instances, closed ? parts : "open",
                    reports[m].minEdge, reports[m].meanEdge, reports[m].maxEdge);
        total += tris * uses[m].instances;
        if (closed) {
            closedTotal += tris * uses[m].instances;
            ++closedMeshes;
        }
        instances += uses[m].instances;
        if (uses[m].instances) {
            lo = glm::min(lo, uses[m].worldMin);
            hi = glm::max(hi, uses[m].worldMax);
        }
    }
    std::printf(
        "total: %zu triangles (%zu in closed meshes) in %zu mesh instances of %zu meshes (%zu "
        "closed, %zu open); %zu nodes; %zu skins; %zu animations; %zu images; %ju bytes\n",
        total, closedTotal, instances, scene.meshes.size(), closedMeshes,
        scene.meshes.size() - closedMeshes, scene.nodes.size(), scene.skins.size(),
        scene.animations.size(), scene.images.size(), fileBytes);
    std::printf("world bounds: (%.2f, %.2f, %.2f) .. (%.2f, %.2f, %.2f)\n", lo.x, lo.y, lo.z, hi.x,
                hi.y, hi.z);
    const std::vector<glm::dmat4> world = worldMatrices(scene);
    for (std::size_t n = 0; n < scene.nodes.size(); ++n) {
        const int c = scene.nodes[n].camera;
        if (c < 0) continue;
        const glm::dvec3 eye(world[n][3]);
        const glm::dvec3 forward(-world[n][2]);
        std::printf(
            "camera \"%s\": eye (%.2f, %.2f, %.2f), looking along (%.3f, %.3f, %.3f), "
            "yfov %.1f deg\n",
            scene.cameras[c].name.c_str(), eye.x, eye.y, eye.z, forward.x, forward.y, forward.z,
            scene.cameras[c].yfovRadians * 180.0 / 3.14159265358979323846);
    }
}

int run(int argc, char** argv) {
    std::string out;
    std::uint64_t seed = kDefaultSeed;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--seed") {
            if (i + 1 >= argc || !parseSeed(argv[i + 1], seed)) {
                std::fprintf(stderr, "courtyard-gen: --seed needs a non-negative integer\n");
                return 2;
            }
            ++i;
        } else if (arg == "-h" || arg == "--help") {
            std::printf("%s\n", kUsage);
            return 0;
        } else if (!arg.empty() && arg[0] == '-') {
            std::fprintf(stderr, "courtyard-gen: unknown flag %s (%s)\n", arg.c_str(), kUsage);
            return 2;
        } else if (out.empty()) {
            out = arg;
        } else {
            std::fprintf(stderr, "courtyard-gen: more than one output file (%s)\n", kUsage);
            return 2;
        }
    }
    if (out.empty()) {
        std::fprintf(stderr, "courtyard-gen: no output file (%s)\n", kUsage);
        return 2;
    }

    const CourtyardScene scene = buildCourtyard(seed);
    std::vector<ClosureReport> reports;
    for (const RenderMesh& mesh : scene.meshes) {
        const ClosureReport surface = checkSurface(mesh);
        if (!surface.ok) {
            std::fprintf(stderr, "courtyard-gen: %s\n", surface.error.c_str());
            return 1;
        }
        reports.push_back(mesh.closed ? checkClosure(mesh) : surface);
        if (!reports.back().ok) {
            std::fprintf(stderr, "courtyard-gen: not closed: %s\n", reports.back().error.c_str());
            return 1;
        }
    }
    if (const std::string error = writeGlb(scene, out); !error.empty()) {
        std::fprintf(stderr, "courtyard-gen: %s\n", error.c_str());
        return 1;
    }
    const Readback back = readGlb(out);
    if (!back.error.empty()) {
        std::fprintf(stderr, "courtyard-gen: %s\n", back.error.c_str());
        return 1;
    }
    if (back.meshes.size() != scene.meshes.size() || back.nodes != scene.nodes.size() ||
        back.cameras != scene.cameras.size() || back.skins != scene.skins.size() ||
        back.animations != scene.animations.size() || back.images.size() != scene.images.size()) {
        std::fprintf(stderr,
                     "courtyard-gen: %s: read back %zu meshes, %zu nodes, %zu cameras, %zu skins, "
                     "%zu animations, %zu images\n",
                     out.c_str(), back.meshes.size(), back.nodes, back.cameras, back.skins,
                     back.animations, back.images.size());
        return 1;
    }
    for (std::size_t i = 0; i < back.images.size(); ++i) {
        if (back.images[i] != scene.images[i].rgba) {
            std::fprintf(stderr, "courtyard-gen: %s: image %s decodes to other pixels\n",
                         out.c_str(), scene.images[i].name.c_str());
            return 1;
        }
    }
    for (std::size_t m = 0; m < back.meshes.size(); ++m) {
        if (!scene.meshes[m].closed) {
            if (back.meshes[m].triangleCount() != scene.meshes[m].triangleCount()) {
                std::fprintf(stderr, "courtyard-gen: %s: read back: triangle count differs\n",
                             out.c_str());
                return 1;
            }
            continue;
        }
        const ClosureReport again = checkClosure(back.meshes[m], 64);
        if (!again.ok || back.meshes[m].triangleCount() != scene.meshes[m].triangleCount()) {
            std::fprintf(stderr, "courtyard-gen: %s: read back: %s\n", out.c_str(),
                         again.ok ? "triangle count differs" : again.error.c_str());
            return 1;
        }
    }
    std::error_code ec;
    printSummary(scene, reports, std::filesystem::file_size(out, ec));
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    try {
        return run(argc, argv);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "courtyard-gen: %s\n", e.what());
        return 1;
    }
}
