#include "json_report.h"

#include <algorithm>
#include <cstdio>
#include <functional>

namespace gnomon::demo {

double median(std::vector<double> values) {
    if (values.empty()) return 0.0;
    std::sort(values.begin(), values.end());
    const std::size_t mid = values.size() / 2;
    return values.size() % 2 == 1 ? values[mid] : 0.5 * (values[mid - 1] + values[mid]);
}

MedianTimings medianTimings(const std::vector<engine::FrameTimings>& frames) {
    const std::size_t first = frames.size() > 1 ? 1 : 0;
    auto over = [&](const std::function<double(const engine::FrameTimings&)>& field) {
        std::vector<double> values;
        for (std::size_t i = first; i < frames.size(); ++i)
            values.push_back(field(frames[i]));
        return median(std::move(values));
    };
    MedianTimings m;
    m.updateMs = over([](const auto& t) { return t.updateMs; });
    m.flattenMs = over([](const auto& t) { return t.flattenMs; });
    m.shadowsMs = over([](const auto& t) { return t.shadowsMs; });
    m.outputMs = over([](const auto& t) { return t.outputMs; });
    m.frameMs = over([](const auto& t) { return t.frameMs; });
    m.buildMs = over([](const auto& t) { return t.module.buildMs; });
    m.eyeMs = over([](const auto& t) { return t.module.eyeMs; });
    m.shadowMs = over([](const auto& t) { return t.module.shadowMs; });
    m.shadeMs = over([](const auto& t) { return t.module.shadeMs; });
    m.moduleMs = over([](const auto& t) { return t.module.totalMs; });
    return m;
}

nlohmann::ordered_json mraysPerSecond(std::uint64_t rays, double ms) {
    if (!(ms > 0.0)) return nullptr;
    // rays / (ms * 1e-3 s) / 1e6
    return static_cast<double>(rays) / (ms * 1e3);
}

nlohmann::ordered_json jsonReport(const RunReport& report) {
    const MedianTimings m = medianTimings(report.frames);
    // Counters are identical every frame of a static scene; report the last frame's.
    const gnomon::FrameStats last =
        report.frames.empty() ? gnomon::FrameStats{} : report.frames.back().module;
    nlohmann::ordered_json j;
    j["scene"] = report.scene;
    j["triangles"] = report.triangles;
    j["width"] = report.width;
    j["height"] = report.height;
    j["threads"] = report.threads;
    j["frames"] = report.frames.size();
    j["lights"] = report.lights;
    j["shadows"] = report.shadows;
    j["build_ms"] = m.buildMs;
    j["eye_ms"] = m.eyeMs;
    j["shadow_ms"] = m.shadowMs;
    j["shade_ms"] = m.shadeMs;
    j["frame_ms"] = m.frameMs;
    j["eye_mrays_per_s"] = mraysPerSecond(last.eyeRays, m.eyeMs);
    j["shadow_mrays_per_s"] = mraysPerSecond(last.shadowQueries, m.shadowMs);
    j["fps"] = m.frameMs > 0.0 ? nlohmann::ordered_json(1000.0 / m.frameMs) : nullptr;
    // Extras beyond CONTRACT.md.
    j["flatten_ms"] = m.flattenMs;
    j["update_ms"] = m.updateMs;
    j["module_ms"] = m.moduleMs;
    j["output_ms"] = m.outputMs;
    j["grid_bytes"] = last.gridBytes;
    // Grids keep their capacity between frames, so the peak is what the run had to hold.
    std::size_t peakGridBytes = 0;
    for (const engine::FrameTimings& frame : report.frames)
        peakGridBytes = std::max(peakGridBytes, frame.module.gridBytes);
    j["peak_grid_bytes"] = peakGridBytes;
    j["eye_rays"] = last.eyeRays;
    j["shadow_queries"] = last.shadowQueries;
    j["shadow_rays_traced"] = last.shadowRaysTraced;
    j["shadow_early_lit"] = last.shadowEarlyLit;
    j["shadow_back_facing"] = last.shadowBackFacing;
    j["eye_triangle_refs"] = last.eyeTriangleRefs;
    j["eye_alpha_lookups"] = last.alphaTests;
    j["eye_depth_ordered"] = last.eyeDepthOrdered;
    j["light_triangle_refs"] = last.lightTriangleRefs;
    j["skipped_triangles"] = last.skippedTriangles;
    j["kernel_path"] = last.kernelPath ? last.kernelPath : "";
    j["tile_size"] = report.tileSize;
    j["light_grid_resolution"] = report.lightGridResolution;
    j["spot_grid_resolution"] = report.spotGridResolution;
    j["light_resolutions"] = report.lightResolutions;
    j["warnings"] = report.warnings;
    // Soft shadows (paper 5.3; Table 5 compares cells per ray with a regular grid's).
    auto perRay = [&](std::uint64_t count) -> nlohmann::ordered_json {
        if (last.softRays == 0) return nullptr;
        return static_cast<double>(count) / static_cast<double>(last.softRays);
    };
    j["soft_samples"] = report.softSamples;
    j["soft_lights"] = last.softLights;
    j["soft_rays"] = last.softRays;
    j["soft_mrays_per_s"] = last.softRays ? mraysPerSecond(last.softRays, m.shadowMs) : nullptr;
    j["soft_cells_per_ray"] = perRay(last.softCellVisits);
    j["soft_steps_per_ray"] = perRay(last.softTraversalSteps);
    j["soft_tests_per_ray"] = perRay(last.softTriangleTests);
    j["soft_grid_cells"] = last.softGridCells;
    j["soft_regular_cells_per_ray"] =
        last.softRegularCells ? perRay(last.softRegularCellVisits) : nullptr;
    j["soft_regular_cells"] = last.softRegularCells;
    j["soft_regular_face_cells_per_ray"] =
        last.softRegularFaceCells ? perRay(last.softRegularFaceCellVisits) : nullptr;
    j["soft_regular_face_cells"] = last.softRegularFaceCells;
    j["soft_filter_ms"] = last.softFilterMs;
    j["soft_accumulated_frames"] = last.softAccumulated;
    return j;
}

std::string humanSummary(const RunReport& report) {
    const MedianTimings m = medianTimings(report.frames);
    const gnomon::FrameStats last =
        report.frames.empty() ? gnomon::FrameStats{} : report.frames.back().module;
    char line[512];
    std::string text;
    std::snprintf(line, sizeof line,
                  "%s: %zu triangles, %ux%u, %zu light%s, %s shadows, %u thread%s\n",
                  report.scene.c_str(), report.triangles, report.width, report.height,
                  report.lights, report.lights == 1 ? "" : "s", report.shadows.c_str(),
                  report.threads, report.threads == 1 ? "" : "s");
    text += line;
    const char* over = report.frames.size() > 1 ? "median of frames 2.." : "one frame";
    std::snprintf(line, sizeof line,
                  "frame %.2f ms (%s): build %.2f, eye %.2f, shadow %.2f, shade %.2f, "
                  "flatten %.2f\n",
                  m.frameMs, over, m.buildMs, m.eyeMs, m.shadowMs, m.shadeMs, m.flattenMs);
    text += line;
    auto rate = [](const nlohmann::ordered_json& v) { return v.is_null() ? 0.0 : v.get<double>(); };
    std::snprintf(line, sizeof line, "%.1f fps, eye %.1f Mrays/s, shadow %.1f Mrays/s\n",
                  m.frameMs > 0.0 ? 1000.0 / m.frameMs : 0.0,
                  rate(mraysPerSecond(last.eyeRays, m.eyeMs)),
                  rate(mraysPerSecond(last.shadowQueries, m.shadowMs)));
    text += line;
    return text;
}

}  // namespace gnomon::demo
