#include "sweep_report.h"

#include <cmath>
#include <cstdio>
#include <ostream>
#include <string>

#include "report_format.h"
#include "report_json.h"
#include "report_markdown.h"

namespace gnomon::bench {
namespace {

constexpr const char* kDash = "\xE2\x80\x94";

std::string direction(const gnomon::Light& light) {
    char text[96];  // snprintf, not string concatenation: GCC 12's -Wrestrict misfires on that
    std::snprintf(text, sizeof text, "(%.1f, %.1f, %.1f)", light.direction.x, light.direction.y,
                  light.direction.z);
    return text;
}

std::string lightsOf(SweepParameter p, const SweepResults& r) {
    if (p == SweepParameter::kDirectionalResolution)
        return "the scene's point light and a sun travelling along " + direction(r.sun);
    if (p == SweepParameter::kSpotResolution)
        return "the scene's point light and a 60-degree spot at its place aimed at the camera's "
               "target";
    return "the scene's point light";
}

const SweepSetting* fastestOf(const SweepGroup& g) {
    for (const SweepSetting& s : g.settings)
        if (s.fastest) return &s;
    return nullptr;
}

// "**32** (fastest)", "64 (default)", plus what the module used when it differs.
std::string settingLabel(const SweepSetting& s) {
    std::string text = s.fastest ? "**" + std::to_string(s.value) + "**" : std::to_string(s.value);
    if (s.isDefault && s.fastest)
        text += " (default, fastest)";
    else if (s.isDefault)
        text += " (default)";
    else if (s.fastest)
        text += " (fastest)";
    if (s.ran && s.applied == 0)
        text += ", light culled";
    else if (s.ran && s.applied != s.value)
        text += ", used " + std::to_string(s.applied);
    return text;
}

void writeHeader(std::ostream& out, const SweepResults& r) {
    const BenchOptions& o = r.options;
    out << "# gnomon-bench: defaults sweep\n\n";
    writeMachineLine(out, r.machine);
    out << "- Software: " << r.machine.compiler << "\n";
    out << "- Run: " << o.width << "x" << o.height << ", threads";
    for (std::size_t i = 0; i < o.threads.size(); ++i)
        out << (i ? "," : " ") << o.threads[i];
    out << "; " << o.rounds << " interleaved rounds x " << o.frames << " frames per setting (after "
        << o.warmupFrames << " warm-up frames per setting in each round); took "
        << fixed(r.elapsedSeconds, 0) << " s; load average (1, 5, 15 min) " << r.loadBefore
        << " before, " << r.loadAfter << " after; other processes took "
        << fixed(100.0 * r.foreignCpuShare, 0) << "% of the machine's CPU time meanwhile\n";
    out << "- Command: `" << o.commandLine << "`\n\n";
    out << "Gnomon alone, eye rays and hard shadows, one field of gnomon::Options varied at a "
           "time with every other at its default. The settings of one field run back to back "
           "in every round (A B C A B C ...), each on a fresh ShadowSystem after its warm-up. "
           "Times are medians: per round the median of its frames, then the median over rounds. "
           "\"vs default\" is the default's frame time over the setting's, per round, then the "
           "median over rounds (above 1: faster than the default); the fastest setting of each "
           "scene and thread count by that ratio is in bold. Traced shadow rays: the shadow "
           "queries of a frame that needed an any-hit ray (FrameStats::shadowRaysTraced; the "
           "cell minimum or facing decided the rest). \"used N\": the module ran another value "
           "(clamped, or halved to fit Options::maxGridReferences); \"light culled\": the "
           "swept light reached no visible surface, so its grid was never built.\n\n";
}

void writeParameter(std::ostream& out, const SweepResults& r, SweepParameter p) {
    const char* name = sweepParameterName(p);
    out << "## Defaults sweep: " << name << " (default " << sweepDefault(p) << "; "
        << lightsOf(p, r) << ")\n\n";
    out << "| Scene | Triangles | Threads | " << name
        << " | Frame ms | Build ms | Traced shadow rays | vs default |\n"
           "|---|---:|---:|---:|---:|---:|---:|---:|\n";
    for (const SweepSceneResult& s : r.scenes) {
        bool firstOfScene = true;
        for (const SweepGroup& g : s.groups) {
            if (g.parameter != p) continue;
            bool firstOfGroup = true;
            for (const SweepSetting& x : g.settings) {
                out << "| " << (firstOfScene ? s.scene->label : "") << " | "
                    << (firstOfScene ? thousands(s.scene->triangleCount()) : "") << " | "
                    << (firstOfGroup ? std::to_string(g.threads) : "") << " | " << settingLabel(x);
                if (x.ran)
                    out << " | " << sig3(x.median.frameMs) << " | " << sig3(x.median.buildMs)
                        << " | " << thousands(x.tracedShadowRays) << " | "
                        << (std::isfinite(x.speedup) ? fixed(x.speedup, 2) + "x" : kDash) << " |\n";
                else
                    out << " | " << kDash << " | " << kDash << " | " << kDash
                        << " | failed: " << x.error << " |\n";
                firstOfScene = firstOfGroup = false;
            }
        }
    }
    out << "\n";
}

void writeSummary(std::ostream& out, const SweepResults& r) {
    out << "## Defaults sweep: fastest setting per scene and thread count (vs default)\n\n";
    out << "| Scene | Triangles | Threads";
    for (int p = 0; p < kSweepParameterCount; ++p)
        out << " | " << sweepParameterName(SweepParameter(p)) << " (default "
            << sweepDefault(SweepParameter(p)) << ")";
    out << " |\n|---|---:|---:";
    for (int p = 0; p < kSweepParameterCount; ++p)
        out << "|---:";
    out << "|\n";
    for (const SweepSceneResult& s : r.scenes) {
        for (std::size_t ti = 0; ti < r.options.threads.size(); ++ti) {
            out << "| " << (ti == 0 ? s.scene->label : "") << " | "
                << (ti == 0 ? thousands(s.scene->triangleCount()) : "") << " | "
                << r.options.threads[ti];
            for (const SweepGroup& g : s.groups) {
                if (g.threads != r.options.threads[ti]) continue;
                const SweepSetting* best = fastestOf(g);
                out << " | "
                    << (best ? std::to_string(best->value) + " (" + fixed(best->speedup, 2) + "x)"
                             : kDash);
            }
            out << " |\n";
        }
    }
    out << "\n";
}

void writeScenes(std::ostream& out, const SweepResults& r) {
    out << "## Defaults sweep: scenes\n\n";
    for (const SweepSceneResult& s : r.scenes) {
        const BenchScene& b = *s.scene;
        out << "- " << b.label << ": " << thousands(b.triangleCount()) << " triangles, " << b.source
            << "; " << b.cameraSource << "; other processes took "
            << fixed(100.0 * s.foreignCpuShare, 0) << "% of the CPU while it was measured\n";
    }
    if (!r.skipped.empty()) {
        out << "\nSkipped:\n\n";
        for (const std::string& s : r.skipped)
            out << "- " << s << "\n";
    }
    out << "\n";
}

nlohmann::json settingJson(const SweepSetting& s) {
    nlohmann::json j = {
        {"value", s.value}, {"default", s.isDefault}, {"ran", s.ran}, {"fastest", s.fastest}};
    if (!s.ran) {
        j["error"] = s.error;
        return j;
    }
    j["applied"] = s.applied;
    j["traced_shadow_rays"] = s.tracedShadowRays;
    j["speedup_over_default"] = jsonNumber(s.speedup);
    j["median"] = jsonTimes(s.median);
    nlohmann::json rounds = nlohmann::json::array();
    for (const PhaseTimes& t : s.roundMedians)
        rounds.push_back(jsonTimes(t));
    j["rounds"] = rounds;
    return j;
}

}  // namespace

void writeSweepMarkdown(std::ostream& out, const SweepResults& r) {
    writeHeader(out, r);
    writeSummary(out, r);
    for (int p = 0; p < kSweepParameterCount; ++p)
        writeParameter(out, r, SweepParameter(p));
    writeScenes(out, r);
}

nlohmann::json sweepJson(const SweepResults& r) {
    using nlohmann::json;
    json sweep;
    sweep["definitions"] = {
        {"speedup_over_default",
         "the default setting's frame ms / this setting's, per round, median over rounds "
         "(above 1: faster than the default)"},
        {"fastest", "the highest speedup_over_default of its scene, thread count and parameter"},
        {"traced_shadow_rays", "FrameStats::shadowRaysTraced: queries that needed an any-hit ray"},
        {"applied", "the value the module used (clamped, or halved to fit maxGridReferences)"},
        {"mode", "hard shadows, every other gnomon::Options field at its default"}};
    sweep["sun"] = {{"direction", {r.sun.direction.x, r.sun.direction.y, r.sun.direction.z}},
                    {"color", {r.sun.color.x, r.sun.color.y, r.sun.color.z}}};
    json parameters = json::array();
    for (int p = 0; p < kSweepParameterCount; ++p) {
        const SweepParameter sp = SweepParameter(p);
        parameters.push_back({{"name", sweepParameterName(sp)},
                              {"default", sweepDefault(sp)},
                              {"values", sweepValues(sp, r.options.quick)},
                              {"lights", lightsOf(sp, r)}});
    }
    sweep["parameters"] = parameters;
    sweep["elapsed_s"] = r.elapsedSeconds;
    sweep["load_average_before"] = r.loadBefore;
    sweep["load_average_after"] = r.loadAfter;
    sweep["foreign_cpu_share"] = jsonNumber(r.foreignCpuShare);
    json scenes = json::array();
    for (const SweepSceneResult& s : r.scenes) {
        json results = json::array();
        for (const SweepGroup& g : s.groups) {
            json settings = json::array();
            for (const SweepSetting& x : g.settings)
                settings.push_back(settingJson(x));
            const SweepSetting* best = fastestOf(g);
            results.push_back({{"parameter", sweepParameterName(g.parameter)},
                               {"threads", g.threads},
                               {"default", sweepDefault(g.parameter)},
                               {"fastest", best ? json(best->value) : json(nullptr)},
                               {"settings", settings}});
        }
        scenes.push_back({{"key", s.scene->key},
                          {"label", s.scene->label},
                          {"triangles", s.scene->triangleCount()},
                          {"foreign_cpu_share", jsonNumber(s.foreignCpuShare)},
                          {"results", results}});
    }
    sweep["scenes"] = scenes;
    sweep["skipped"] = r.skipped;
    return sweep;
}

}  // namespace gnomon::bench
