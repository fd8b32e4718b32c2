#include "report_markdown.h"

#include <algorithm>
#include <ostream>
#include <string>

#include "gnomon/options.h"
#include "report_format.h"

namespace gnomon::bench {
namespace {

std::string threadsLabel(std::uint32_t t) {
    return std::to_string(t) + (t == 1 ? " thread" : " threads");
}

// The thread counts of the run in the order given.
const std::vector<std::uint32_t>& threadList(const BenchResults& r) {
    return r.options.threads;
}

void writeHeader(std::ostream& out, const BenchResults& r) {
    const MachineInfo& m = r.machine;
    const BenchOptions& o = r.options;
    out << "# gnomon-bench\n\n";
    writeMachineLine(out, m);
    out << "- Software: " << m.compiler << "; Embree " << m.embreeVersion << "; "
        << (r.llvmpipeRenderer.empty() ? "llvmpipe unavailable" : r.llvmpipeRenderer) << "\n";
    out << "- Run: " << o.width << "x" << o.height << ", threads";
    for (std::size_t i = 0; i < o.threads.size(); ++i)
        out << (i ? "," : " ") << o.threads[i];
    out << "; " << o.rounds << " interleaved rounds x " << o.frames
        << " frames per side and mode (after " << o.warmupFrames
        << " warm-up frames at each thread count of each round); llvmpipe cube shadow map 6 x "
        << o.shadowMapSize << "^2; took " << fixed(r.elapsedSeconds, 0)
        << " s; load average (1, 5, 15 min) " << r.loadBefore << " before, " << r.loadAfter
        << " after; other processes took " << fixed(100.0 * r.foreignCpuShare, 0)
        << "% of the machine's CPU time meanwhile\n";
    out << "- Command: `" << o.commandLine << "`\n";
    if (!r.llvmpipe.empty()) {
        out << "- llvmpipe: one process per thread count (Mesa reads LP_NUM_THREADS once per "
               "process); threads each context started:";
        for (const LlvmpipeInfo& l : r.llvmpipe)
            out << " LP_NUM_THREADS=" << l.threads << " -> " << l.contextThreads;
        out << "\n";
    }
    out << "\nAll times are medians: per round the median of its frames, then the median over "
           "rounds. A ratio \"Gnomon/X\" is Gnomon's speed over X's (X's time divided by "
           "Gnomon's), taken per round and then the median over rounds.\n\n";
}

void writeTargets(std::ostream& out, const std::vector<TargetResult>& targets) {
    out << "## Targets\n\n";
    out << "| Target | Goal | Measured | Result | How |\n|---|---|---:|---|---|\n";
    for (const TargetResult& t : targets) {
        const std::string unit = t.unit == "x" ? "x" : t.unit == "%" ? "%" : " " + t.unit;
        out << "| " << t.target << " | " << t.goal << " | "
            << (std::isfinite(t.measured) ? sig3(t.measured) + unit : "\xE2\x80\x94") << " | "
            << (t.status == "pass" ? "**pass**" : t.status) << " | " << t.note << " |\n";
    }
    out << "\n";
}

void writeTable1(std::ostream& out, const BenchResults& r, std::uint32_t threads) {
    out << "## Table 1 layout, Gnomon, " << threadsLabel(threads) << ", " << r.options.width << "x"
        << r.options.height << "\n\n";
    out << "| Scene | Triangles | Primary FPS | build | Mray/s | Hard shadows FPS | build | "
           "Mray/s | Soft shadows |\n|---|---:|---:|---:|---:|---:|---:|---:|---|\n";
    for (const SceneResult& s : r.scenes) {
        const CellResult* c = s.cell(threads);
        if (!c) continue;
        out << "| " << s.scene->label << " | " << thousands(s.scene->triangleCount());
        for (Mode m : {Mode::kEye, Mode::kHard}) {
            const SideResult& g = c->at(Side::kGnomon, m);
            if (!g.ran) {
                out << " | \xE2\x80\x94 | \xE2\x80\x94 | \xE2\x80\x94";
                continue;
            }
            out << " | " << sig3(fps(g.median)) << " | " << fixed(buildPercent(g.median), 0)
                << "% | " << sig3(frameMraysPerSecond(g.median));
        }
        out << " | Mray/s in \"Soft shadows\" below |\n";
    }
    out << "\nMray/s as in the paper: every ray of the frame (one eye ray per pixel, plus one "
           "shadow ray per pixel on a visible surface) over the whole frame time, build "
           "included.\n\n";
}

void writeSideBySide(std::ostream& out, const BenchResults& r, std::uint32_t threads) {
    out << "## Side by side, " << threadsLabel(threads) << " (ms)\n\n";
    out << "| Scene | Mode | Phase | Gnomon | Embree | llvmpipe | Gnomon/Embree | "
           "Gnomon/llvmpipe |\n|---|---|---|---:|---:|---:|---:|---:|\n";
    for (const SceneResult& s : r.scenes) {
        const CellResult* c = s.cell(threads);
        if (!c) continue;
        for (Mode m : {Mode::kEye, Mode::kHard}) {
            for (int p = 0; p < kPhaseCount; ++p) {
                const Phase phase = Phase(p);
                if (m == Mode::kEye && phase == Phase::kShadow) continue;
                out << "| " << (p == 0 ? s.scene->label : "") << " | "
                    << (p == 0 ? (m == Mode::kEye ? "eye only" : "eye + hard") : "") << " | "
                    << (phase == Phase::kFrame ? "**frame**" : phaseName(phase));
                for (Side side : {Side::kGnomon, Side::kEmbree, Side::kLlvmpipe}) {
                    const SideResult& x = c->at(side, m);
                    const double ms = x.ran ? phaseMs(x.median, phase) : NAN;
                    out << " | " << (x.ran && ms == 0.0 ? "\xE2\x80\x94" : sig3(ms));
                }
                for (int o = 0; o < kOtherSides; ++o)
                    out << " | " << sig3(c->ratios[std::size_t(o)][std::size_t(m)][std::size_t(p)]);
                out << " |\n";
            }
        }
    }
    out << "\nPhases: Gnomon builds its eye grid and light cube, Embree rebuilds its BVH "
           "(rtcCommitScene), llvmpipe uploads the vertices (build); eye rays vs the depth-only "
           "pass (eye); shadow rays vs the six cube-face depth passes (shadow); shading vs the "
           "shadow-map lookup pass (shade). An eye-only frame is eye visibility: llvmpipe's is "
           "upload plus depth pass, Gnomon's and Embree's write depth and triangle ids, with no "
           "shading.\n\n";
}

void writeThreadScaling(std::ostream& out, const BenchResults& r) {
    const std::vector<std::uint32_t>& threads = threadList(r);
    if (threads.size() < 2) return;
    out << "## Thread scaling (frames per second, and in brackets the speed-up over "
        << threadsLabel(threads.front()) << ")\n\n";
    out << "The thread counts run back to back inside every round; a speed-up is the median "
           "over rounds of that round's ratio. The machine has "
        << r.machine.hardwareThreads
        << " hardware threads: counts above it only oversubscribe.\n\n";
    out << "| Scene | Mode | Side";
    for (std::uint32_t t : threads)
        out << " | " << threadsLabel(t);
    out << " |\n|---|---|---";
    for (std::size_t i = 0; i < threads.size(); ++i)
        out << "|---:";
    out << "|\n";
    for (const SceneResult& s : r.scenes) {
        bool first = true;
        for (Mode m : {Mode::kHard, Mode::kEye}) {
            for (Side side : {Side::kGnomon, Side::kEmbree, Side::kLlvmpipe}) {
                out << "| " << (first ? s.scene->label : "") << " | "
                    << (side == Side::kGnomon ? (m == Mode::kEye ? "eye only" : "eye + hard") : "")
                    << " | " << sideName(side);
                first = false;
                for (std::uint32_t t : threads) {
                    const CellResult* c = s.cell(t);
                    if (!c || !c->at(side, m).ran) {
                        out << " | \xE2\x80\x94";
                        continue;
                    }
                    out << " | " << sig3(fps(c->at(side, m).median));
                    if (t != threads.front())
                        out << " (" << sig3(c->speedup(side, m)[std::size_t(Phase::kFrame)])
                            << "x)";
                }
                out << " |\n";
            }
        }
    }
    out << "\n";
}

void writeTriangleScaling(std::ostream& out, const BenchResults& r, std::uint32_t threads) {
    std::vector<const SceneResult*> bunnies;
    for (const SceneResult& s : r.scenes)
        if (s.scene->key.rfind("bunny-", 0) == 0) bunnies.push_back(&s);
    if (bunnies.size() < 2) return;
    std::sort(bunnies.begin(), bunnies.end(), [](const SceneResult* a, const SceneResult* b) {
        return a->scene->triangleCount() < b->scene->triangleCount();
    });
    out << "## Triangle scaling, the bunny, " << threadsLabel(threads)
        << " (eye + hard shadows; frame ms)\n\n";
    out << "| Scene | Triangles | Gnomon | build | Embree | llvmpipe | Gnomon/Embree | "
           "Gnomon/llvmpipe |\n|---|---:|---:|---:|---:|---:|---:|---:|\n";
    for (const SceneResult* s : bunnies) {
        const CellResult* c = s->cell(threads);
        if (!c) continue;
        auto frame = [&](Side side) {
            const SideResult& x = c->at(side, Mode::kHard);
            return x.ran ? x.median.frameMs : NAN;
        };
        const SideResult& g = c->at(Side::kGnomon, Mode::kHard);
        out << "| " << s->scene->label << " | " << thousands(s->scene->triangleCount()) << " | "
            << sig3(frame(Side::kGnomon)) << " | "
            << (g.ran ? fixed(buildPercent(g.median), 0) + "%" : "\xE2\x80\x94") << " | "
            << sig3(frame(Side::kEmbree)) << " | " << sig3(frame(Side::kLlvmpipe)) << " | "
            << sig3(c->ratios[0][std::size_t(Mode::kHard)][std::size_t(Phase::kFrame)]) << " | "
            << sig3(c->ratios[1][std::size_t(Mode::kHard)][std::size_t(Phase::kFrame)]) << " |\n";
    }
    out << "\n";
}

void writeAgreement(std::ostream& out, const BenchResults& r) {
    out << "## Same answer? (one eye + hard frame per scene, compared pixel by pixel with "
           "Gnomon)\n\n";
    out << "| Scene | Pixels | Embree: triangle id differs (of which ties) | Embree: mask differs "
           "| "
           "Embree: either | llvmpipe shadow map: mask differs |\n|---|---:|---:|---:|---:|---:|\n";
    for (const SceneResult& s : r.scenes) {
        const Agreement& e = s.embree;
        out << "| " << s.scene->label << " | "
            << thousands(e.measured ? e.pixels : s.llvmpipe.pixels) << " | "
            << (e.measured ? thousands(e.triangleDiffers) + " (" + thousands(e.triangleTies) + ")"
                           : "\xE2\x80\x94")
            << " | " << (e.measured ? thousands(e.maskDiffers) : "\xE2\x80\x94") << " | "
            << (e.measured ? fixed(e.percent(), 4) + "%" : "\xE2\x80\x94") << " | "
            << (s.llvmpipe.measured ? fixed(s.llvmpipe.percent(), 3) + "%" : "\xE2\x80\x94")
            << " |\n";
    }
    out << "\nA tie is a pixel where both hits lie at the same distance (relative 1e-4): a shared "
           "edge or coplanar triangles, where either id is right. ";
    out << "Embree's shadow rays start and stop a scene-relative offset (2e-5 of the bounds' "
           "diagonal) from the surface and the light, since it cannot exclude the ray's own "
           "triangle as Gnomon does; the shadow map's differences are its resolution and depth "
           "bias.\n\n";
}

void writeReferenceAgreement(std::ostream& out, const BenchResults& r) {
    out << "## Distance from the exact answer (Embree reference, same view)\n\n";
    out << "| Scene | Gnomon: pixels compared | Gnomon: mask differs | away from shadow edges | "
           "llvmpipe 2048\xC2\xB2 shadow map: pixels compared | mask differs | away from shadow "
           "edges |\n|---|---:|---:|---:|---:|---:|---:|\n";
    const char* dash = "\xE2\x80\x94";
    for (const SceneResult& s : r.scenes) {
        const ReferenceAgreement& a = s.reference;
        out << "| " << s.scene->label;
        if (!a.measured) {
            out << " | " << dash << " | " << dash << " | " << dash << " | " << dash << " | " << dash
                << " | " << dash << " |\n";
            continue;
        }
        out << " | " << thousands(a.gnomon.compared) << " | " << fixed(a.gnomon.differPercent(), 4)
            << "% | " << fixed(a.gnomon.awayPercent(), 4) << "%";
        if (a.llvmpipeMeasured)
            out << " | " << thousands(a.llvmpipe.compared) << " | "
                << fixed(a.llvmpipe.differPercent(), 3) << "% | "
                << fixed(a.llvmpipe.awayPercent(), 3) << "% |\n";
        else
            out << " | " << dash << " | " << dash << " | " << dash << " |\n";
    }
    out << "\nThe reference is Embree 3 with Gnomon's semantics (closed meshes front-face culled "
           "for shadow rays, the ray's own triangle excluded, a start offset of 8 ulps of the "
           "point over the facing cosine; tests/embree), casting one shadow ray from each of "
           "Gnomon's visible points. Pixels compared: surface in both masks. Away from shadow "
           "edges: outside the one-pixel band around the reference's shadow edges (any of the "
           "8 neighbours with another reference value), where neither resolution nor rounding "
           "explains a difference.\n\n";
}

void writeNotes(std::ostream& out, const BenchResults& r) {
    out << "## Scenes\n\n";
    for (const SceneResult& s : r.scenes) {
        const BenchScene& b = *s.scene;
        out << "- " << b.label << ": " << thousands(b.triangleCount()) << " triangles ("
            << thousands(b.closedTriangleCount()) << " in closed meshes, "
            << thousands(b.alphaTestedTriangleCount()) << " alpha-tested on every side), "
            << b.source << "; " << b.cameraSource << "; other processes took "
            << fixed(100.0 * s.foreignCpuShare, 0) << "% of the CPU while it was measured";
        if (s.gnomonLightResolution > 0)
            out << "; Gnomon's cube for its light: " << s.gnomonLightResolution
                << " cells per face edge in the last timed frame (default "
                << gnomon::Options{}.cubeFaceResolution << ", adapted to the scene)";
        for (const std::string& n : b.notes)
            out << "; " << n;
        out << "\n";
    }
    if (!r.skipped.empty()) {
        out << "\nSkipped:\n\n";
        for (const std::string& s : r.skipped)
            out << "- " << s << "\n";
    }
    out << "\n";
}

}  // namespace

void writeMachineLine(std::ostream& out, const MachineInfo& m) {
    out << "- Machine: " << m.cpuModel << ", " << m.cores << " cores (" << m.hardwareThreads
        << " hardware threads), " << m.kernel << "\n";
}

void writeMarkdownReport(std::ostream& out, const BenchResults& r,
                         const std::vector<TargetResult>& targets) {
    writeHeader(out, r);
    writeTargets(out, targets);
    for (std::uint32_t t : threadList(r))
        writeTable1(out, r, t);
    for (std::uint32_t t : threadList(r))
        writeSideBySide(out, r, t);
    writeThreadScaling(out, r);
    const auto& tl = threadList(r);
    const std::uint32_t mainThreads =
        std::find(tl.begin(), tl.end(), 2u) != tl.end() ? 2u : tl.front();
    writeTriangleScaling(out, r, mainThreads);
    writeAgreement(out, r);
    writeReferenceAgreement(out, r);
    writeNotes(out, r);
}

}  // namespace gnomon::bench
