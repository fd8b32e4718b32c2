#include "run_report.h"

#include <cstdio>

#include "json_report.h"

namespace gnomon::walkthrough {
namespace {

demo::RunReport traceReport(const RunFacts& facts, const std::vector<FrameRecord>& frames) {
    demo::RunReport report;
    report.scene = facts.scene;
    report.triangles = facts.triangles;
    if (!frames.empty()) {
        report.width = frames.back().width;
        report.height = frames.back().height;
        report.lights = frames.back().lights;
    }
    report.threads = facts.threads;
    report.shadows = facts.shadows;
    for (const FrameRecord& f : frames)
        report.frames.push_back(f.trace);
    report.tileSize = facts.tileSize;
    report.lightGridResolution = facts.cubeResolution;
    report.spotGridResolution = facts.spotResolution;
    report.lightResolutions = facts.lightResolutions;
    return report;
}

}  // namespace

nlohmann::ordered_json runJson(const RunFacts& facts, const std::vector<FrameRecord>& frames) {
    nlohmann::ordered_json j = demo::jsonReport(traceReport(facts, frames));
    const PhaseSummary m = medianSummary(frames);
    // gnomon-render's frame_ms is the traced frame; here a frame also uploads, draws the panel
    // and presents, so frame_ms and fps cover all of it and trace_ms keeps the traced part.
    j["trace_ms"] = j["frame_ms"];
    j["frame_ms"] = m.frameMs;
    j["fps"] = m.frameMs > 0.0 ? nlohmann::ordered_json(m.fps()) : nullptr;
    j["upload_ms"] = m.uploadMs;
    j["ui_ms"] = m.uiMs;
    j["present_ms"] = m.presentMs;
    j["build_share"] = m.buildShare();
    j["mode"] = facts.mode;
    j["animated_props"] = facts.animatedProps;
    j["animations"] = facts.animations;
    j["skinned_meshes"] = facts.skinnedMeshes;
    j["animate_ms"] = m.animateMs;
    j["skin_ms"] = m.skinMs;
    j["out_dir"] = facts.outDir;
    j["frames_written"] = facts.framesWritten;
    j["write_ms"] = facts.writeMs;
    return j;
}

std::string runSummary(const RunFacts& facts, const std::vector<FrameRecord>& frames) {
    const PhaseSummary m = medianSummary(frames);
    std::string text;
    char line[512];
    const std::uint32_t w = frames.empty() ? 0 : frames.back().width;
    const std::uint32_t h = frames.empty() ? 0 : frames.back().height;
    std::snprintf(line, sizeof line,
                  "courtyard (%s): %s, %zu triangles, %ux%u, %zu lights, %s shadows, %u "
                  "thread%s, %zu frames\n",
                  facts.mode.c_str(), facts.scene.c_str(), facts.triangles, w, h,
                  frames.empty() ? std::size_t{0} : frames.back().lights, facts.shadows.c_str(),
                  facts.threads, facts.threads == 1 ? "" : "s", frames.size());
    text += line;
    std::snprintf(line, sizeof line,
                  "median ms%s: animate %.2f, props %.2f, skin %.2f, flatten %.2f, build %.2f, "
                  "eye %.2f, shadows %.2f, shade %.2f, upload %.2f, ui %.2f, present %.2f; frame "
                  "%.2f (build %.0f%% of it)\n",
                  frames.size() > 1 ? " (frames 2..)" : "", m.animateMs, m.updateMs, m.skinMs,
                  m.flattenMs, m.buildMs, m.eyeMs, m.shadowMs, m.shadeMs, m.uploadMs, m.uiMs,
                  m.presentMs, m.frameMs, 100.0 * m.buildShare());
    text += line;
    std::snprintf(line, sizeof line, "%.1f fps, eye %.1f Mrays/s, shadow %.1f Mrays/s\n", m.fps(),
                  m.eyeMraysPerS, m.shadowMraysPerS);
    text += line;
    if (!facts.outDir.empty()) {
        std::snprintf(line, sizeof line,
                      "wrote %zu frames to %s (frame_0000.png ...), %.1f ms each to read back "
                      "and write\n",
                      facts.framesWritten, facts.outDir.c_str(), facts.writeMs);
        text += line;
    }
    return text;
}

}  // namespace gnomon::walkthrough
