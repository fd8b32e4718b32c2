#include "report_json.h"

#include <cmath>
#include <fstream>

namespace gnomon::bench {

using nlohmann::json;

json jsonNumber(double v) {
    return std::isfinite(v) ? json(v) : json(nullptr);
}

json jsonTimes(const PhaseTimes& t) {
    return {
        {"build_ms", jsonNumber(t.buildMs)},
        {"eye_ms", jsonNumber(t.eyeMs)},
        {"shadow_ms", jsonNumber(t.shadowMs)},
        {"shade_ms", jsonNumber(t.shadeMs)},
        {"frame_ms", jsonNumber(t.frameMs)},
        {"fps", jsonNumber(fps(t))},
        {"build_percent", jsonNumber(buildPercent(t))},
        {"eye_rays", t.eyeRays},
        {"shadow_rays", t.shadowRays},
        {"frame_mrays_per_s", jsonNumber(frameMraysPerSecond(t))},
        {"eye_mrays_per_s", jsonNumber(t.eyeMs > 0.0 ? double(t.eyeRays) / (t.eyeMs * 1e3) : NAN)},
        {"shadow_mrays_per_s",
         jsonNumber(t.shadowMs > 0.0 && t.shadowRays ? double(t.shadowRays) / (t.shadowMs * 1e3)
                                                     : NAN)}};
}

json jsonRunHeader(const BenchOptions& o, const MachineInfo& m) {
    json report;
    report["tool"] = "gnomon-bench";
    report["format_version"] = 1;
    report["command"] = o.commandLine;
    report["machine"] = {
        {"cpu", m.cpuModel},  {"cores", m.cores},       {"hardware_threads", m.hardwareThreads},
        {"kernel", m.kernel}, {"compiler", m.compiler}, {"embree", m.embreeVersion}};
    report["settings"] = {{"width", o.width},
                          {"height", o.height},
                          {"threads", o.threads},
                          {"rounds", o.rounds},
                          {"frames_per_round", o.frames},
                          {"warmup_frames", o.warmupFrames},
                          {"shadow_map_size", o.shadowMapSize},
                          {"quick", o.quick},
                          {"sweep_defaults", o.sweepDefaults}};
    return report;
}

namespace {

json vec3(const glm::vec3& v) {
    return json::array({v.x, v.y, v.z});
}

json side(const SideResult& r) {
    json j = {{"ran", r.ran}};
    if (!r.ran) {
        j["error"] = r.error;
        return j;
    }
    j["median"] = jsonTimes(r.median);
    json rounds = json::array();
    for (const PhaseTimes& t : r.roundMedians)
        rounds.push_back(jsonTimes(t));
    j["rounds"] = rounds;
    return j;
}

json agreement(const Agreement& a) {
    if (!a.measured) return nullptr;
    return {{"pixels", a.pixels},
            {"triangle_id_differs", a.triangleDiffers},
            {"triangle_id_ties", a.triangleTies},
            {"mask_differs", a.maskDiffers},
            {"either_differs", a.eitherDiffers},
            {"differs_percent", a.percent()}};
}

json maskAgreement(const reference::MaskAgreement& a) {
    return {{"compared", a.compared},
            {"in_band", a.inBand},
            {"differ", a.differ},
            {"away_from_band", a.awayDiffer},
            {"differ_percent", a.differPercent()},
            {"away_from_band_percent", a.awayPercent()}};
}

json referenceAgreement(const ReferenceAgreement& a) {
    if (!a.measured) return {{"measured", false}, {"error", a.error}};
    return {
        {"measured", true},
        {"gnomon", maskAgreement(a.gnomon)},
        {"llvmpipe_shadow_map", a.llvmpipeMeasured ? maskAgreement(a.llvmpipe) : json(nullptr)}};
}

}  // namespace

json jsonReport(const BenchResults& r, const std::vector<TargetResult>& targets) {
    const BenchOptions& o = r.options;
    json report = jsonRunHeader(o, r.machine);
    report["machine"]["llvmpipe"] = r.llvmpipeRenderer;
    json lp = json::array();
    for (const LlvmpipeInfo& l : r.llvmpipe)
        lp.push_back({{"lp_num_threads", l.threads}, {"context_threads", l.contextThreads}});
    report["llvmpipe_processes"] = lp;
    report["definitions"] = {
        {"ratio",
         "Gnomon's speed over the other side's: other side's ms / Gnomon's ms, per round, "
         "median over rounds"},
        {"frame_mrays_per_s", "(eye rays + shadow rays) / frame time, build included (Table 1)"},
        {"shadow_rays", "pixel-light pairs on visible surfaces, facing-away ones included"},
        {"phases",
         "build: grids / rtcCommitScene / vertex upload; eye: eye rays / depth pass; shadow: "
         "shadow rays / six cube-face depth passes; shade: shading / shadow-map lookup pass"}};
    report["elapsed_s"] = r.elapsedSeconds;
    report["load_average_before"] = r.loadBefore;
    report["load_average_after"] = r.loadAfter;
    report["foreign_cpu_share"] = jsonNumber(r.foreignCpuShare);

    json scenes = json::array();
    for (const SceneResult& s : r.scenes) {
        const BenchScene& b = *s.scene;
        json js = {{"key", b.key},
                   {"label", b.label},
                   {"source", b.source},
                   {"triangles", b.triangleCount()},
                   {"closed_triangles", b.closedTriangleCount()},
                   {"alpha_tested_triangles", b.alphaTestedTriangleCount()},
                   {"notes", b.notes},
                   {"foreign_cpu_share", jsonNumber(s.foreignCpuShare)},
                   {"camera",
                    {{"eye", vec3(b.camera.eye)},
                     {"target", vec3(b.camera.target)},
                     {"up", vec3(b.camera.up)},
                     {"fov_y_degrees", b.camera.fovYDegrees},
                     {"source", b.cameraSource}}},
                   {"light",
                    {{"type", "point"},
                     {"position", vec3(b.light.position)},
                     {"gnomon_grid_resolution", s.gnomonLightResolution}}},
                   {"agreement",
                    {{"embree", agreement(s.embree)},
                     {"embree_shadow_epsilon", s.embreeShadowEpsilon},
                     {"llvmpipe_mask", agreement(s.llvmpipe)},
                     {"reference", referenceAgreement(s.reference)}}}};
        json cells = json::array();
        for (const CellResult& c : s.cells) {
            json jc = {{"threads", c.threads}};
            for (int sd = 0; sd < kSideCount; ++sd) {
                json modes;
                for (int m = 0; m < kModeCount; ++m)
                    modes[modeName(Mode(m))] = side(c.sides[std::size_t(sd)][std::size_t(m)]);
                jc[sideName(Side(sd))] = modes;
            }
            json ratios;
            for (int other = 0; other < kOtherSides; ++other) {
                json modes;
                for (int m = 0; m < kModeCount; ++m) {
                    json phases;
                    for (int p = 0; p < kPhaseCount; ++p)
                        phases[phaseName(Phase(p))] = jsonNumber(
                            c.ratios[std::size_t(other)][std::size_t(m)][std::size_t(p)]);
                    modes[modeName(Mode(m))] = phases;
                }
                ratios[std::string("gnomon_over_") + sideName(otherSide(other))] = modes;
            }
            jc["ratios"] = ratios;
            json scaling;
            for (int sd = 0; sd < kSideCount; ++sd) {
                json modes;
                for (int m = 0; m < kModeCount; ++m) {
                    json phases;
                    for (int p = 0; p < kPhaseCount; ++p)
                        phases[phaseName(Phase(p))] =
                            jsonNumber(c.scaling[std::size_t(sd)][std::size_t(m)][std::size_t(p)]);
                    modes[modeName(Mode(m))] = phases;
                }
                scaling[sideName(Side(sd))] = modes;
            }
            jc["speedup_over_first_thread_count"] = scaling;
            cells.push_back(jc);
        }
        js["results"] = cells;
        scenes.push_back(js);
    }
    report["scenes"] = scenes;

    json jt = json::array();
    for (const TargetResult& t : targets)
        jt.push_back({{"id", t.id},
                      {"target", t.target},
                      {"goal", t.goal},
                      {"measured", jsonNumber(t.measured)},
                      {"unit", t.unit},
                      {"status", t.status},
                      {"note", t.note}});
    report["targets"] = jt;
    report["skipped"] = r.skipped;
    return report;
}

std::string writeJsonFile(const std::filesystem::path& path, const nlohmann::json& report) {
    std::ofstream file(path, std::ios::binary | std::ios::trunc);
    if (!file) return path.string() + ": cannot open for writing";
    file << report.dump(2) << '\n';
    file.close();
    if (!file) return path.string() + ": write failed";
    return {};
}

}  // namespace gnomon::bench
