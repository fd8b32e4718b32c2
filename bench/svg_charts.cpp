#include "svg_charts.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <sstream>

#include "report_format.h"
#include "targets.h"

namespace gnomon::bench {
namespace {

constexpr const char* kSideColor[kSideCount] = {"#d95f02", "#1b9e77", "#7570b3"};
constexpr const char* kSideLabel[kSideCount] = {"Gnomon", "Embree", "llvmpipe"};
constexpr const char* kPhaseColor[4] = {"#e6ab02", "#1f78b4", "#33a02c", "#b2b2b2"};
constexpr const char* kPhaseLabel[4] = {"build", "eye", "shadow", "shade"};
constexpr const char* kFont = "font-family=\"DejaVu Sans, Arial, sans-serif\"";

constexpr double kPanelW = 300, kPanelH = 230, kColumns = 3;
constexpr double kLeft = 48, kRight = 12, kTop = 28, kBottom = 36;  // plot margins in a panel

std::string esc(const std::string& s) {
    std::string out;
    for (char c : s) {
        if (c == '&')
            out += "&amp;";
        else if (c == '<')
            out += "&lt;";
        else if (c == '>')
            out += "&gt;";
        else
            out += c;
    }
    return out;
}

std::string num(double v) {
    char t[32];
    std::snprintf(t, sizeof t, "%.1f", v);
    return t;
}

// A "nice" axis maximum (1, 2 or 5 times a power of ten) at or above v, and its tick step.
std::pair<double, double> niceAxis(double v) {
    if (!(v > 0.0) || !std::isfinite(v)) return {1.0, 0.25};
    const double p = std::pow(10.0, std::floor(std::log10(v)));
    for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
        if (m * p >= v) return {m * p, m * p / (m == 2.5 || m == 5.0 ? 5.0 : 4.0)};
    return {10.0 * p, 2.5 * p};
}

class Svg {
public:
    Svg(double width, double height, const std::string& title) : w_(width), h_(height) {
        s_ << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << num(w_) << "\" height=\""
           << num(h_) << "\" viewBox=\"0 0 " << num(w_) << " " << num(h_) << "\" " << kFont
           << ">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
        text(12, 22, title, 15, "start", "bold");
    }
    void text(double x, double y, const std::string& t, double size = 11,
              const char* anchor = "middle", const char* weight = "normal",
              const char* color = "#222") {
        s_ << "<text x=\"" << num(x) << "\" y=\"" << num(y) << "\" font-size=\"" << num(size)
           << "\" text-anchor=\"" << anchor << "\" font-weight=\"" << weight << "\" fill=\""
           << color << "\">" << esc(t) << "</text>\n";
    }
    void line(double x0, double y0, double x1, double y1, const char* color, double width = 1,
              const char* dash = nullptr) {
        s_ << "<line x1=\"" << num(x0) << "\" y1=\"" << num(y0) << "\" x2=\"" << num(x1)
           << "\" y2=\"" << num(y1) << "\" stroke=\"" << color << "\" stroke-width=\"" << num(width)
           << "\"" << (dash ? std::string(" stroke-dasharray=\"") + dash + "\"" : "") << "/>\n";
    }
    void rect(double x, double y, double w, double h, const char* fill) {
        s_ << "<rect x=\"" << num(x) << "\" y=\"" << num(y) << "\" width=\"" << num(w)
           << "\" height=\"" << num(std::max(h, 0.0)) << "\" fill=\"" << fill << "\"/>\n";
    }
    void polyline(const std::vector<std::pair<double, double>>& pts, const char* color,
                  const char* dash) {
        if (pts.empty()) return;
        s_ << "<polyline fill=\"none\" stroke=\"" << color << "\" stroke-width=\"2\""
           << (dash ? std::string(" stroke-dasharray=\"") + dash + "\"" : "") << " points=\"";
        for (const auto& [x, y] : pts)
            s_ << num(x) << "," << num(y) << " ";
        s_ << "\"/>\n";
        for (const auto& [x, y] : pts)
            s_ << "<circle cx=\"" << num(x) << "\" cy=\"" << num(y) << "\" r=\"3\" fill=\"" << color
               << "\"/>\n";
    }
    std::string finish() {
        s_ << "</svg>\n";
        return s_.str();
    }

private:
    double w_, h_;
    std::ostringstream s_;
};

// Panel origin of scene i below a header of `header` pixels.
std::pair<double, double> panelOrigin(std::size_t i, double header) {
    return {double(i % std::size_t(kColumns)) * kPanelW,
            header + double(i / std::size_t(kColumns)) * kPanelH};
}

double chartHeight(std::size_t panels, double header) {
    return header + std::ceil(double(panels) / kColumns) * kPanelH + 8;
}

void legendSides(Svg& svg, double x, double y, bool dashedToo) {
    for (int s = 0; s < kSideCount; ++s) {
        const double lx = x + 110.0 * s;
        svg.line(lx, y - 4, lx + 22, y - 4, kSideColor[s], 2.5);
        svg.text(lx + 27, y, kSideLabel[s], 11, "start");
    }
    if (dashedToo) {
        const double lx = x + 340;
        svg.line(lx, y - 4, lx + 22, y - 4, "#555", 2);
        svg.text(lx + 27, y, "eye + hard shadows", 11, "start");
        svg.line(lx + 150, y - 4, lx + 172, y - 4, "#555", 2, "5,4");
        svg.text(lx + 177, y, "eye only", 11, "start");
    }
}

// Axes of a panel: y from 0 to yMax with ticks, frame and the scene's name.
struct Plot {
    double x0, y0, w, h, yMax;
    double py(double v) const { return y0 + h - h * std::clamp(v / yMax, 0.0, 1.05); }
};

Plot drawLinearAxes(Svg& svg, double ox, double oy, const std::string& title, double dataMax,
                    const std::string& yLabel) {
    const auto [yMax, step] = niceAxis(dataMax * 1.05);
    Plot p{ox + kLeft, oy + kTop, kPanelW - kLeft - kRight, kPanelH - kTop - kBottom, yMax};
    svg.text(ox + kPanelW / 2, oy + 16, title, 12, "middle", "bold");
    const int digits = step >= 1.0 ? 0 : std::min(3, int(std::ceil(-std::log10(step) - 1e-9)));
    for (int i = 0; step * i <= yMax * 1.0001; ++i) {
        const double v = step * i, y = p.py(v);
        svg.line(p.x0, y, p.x0 + p.w, y, "#e5e5e5");
        svg.text(p.x0 - 4, y + 4, fixed(v, digits), 10, "end");
    }
    svg.line(p.x0, p.y0 + p.h, p.x0 + p.w, p.y0 + p.h, "#888");
    svg.line(p.x0, p.y0, p.x0, p.y0 + p.h, "#888");
    svg.text(ox + 10, p.y0 - 8, yLabel, 10, "start", "normal", "#555");
    return p;
}

}  // namespace

std::string threadScalingSvg(const BenchResults& r) {
    const std::vector<std::uint32_t>& threads = r.options.threads;
    const double header = 58;
    Svg svg(kPanelW * kColumns, chartHeight(r.scenes.size(), header),
            "Thread scaling: frames per second at " + std::to_string(r.options.width) + "x" +
                std::to_string(r.options.height) + " (" + r.machine.cpuModel + ", " +
                std::to_string(r.machine.cores) + " cores)");
    legendSides(svg, 14, 46, true);
    // x positions: evenly spaced in log2(threads), the way the counts were chosen.
    std::vector<double> logs;
    for (std::uint32_t t : threads)
        logs.push_back(std::log2(double(t)));
    const double lo = *std::min_element(logs.begin(), logs.end());
    const double hi = *std::max_element(logs.begin(), logs.end());
    for (std::size_t i = 0; i < r.scenes.size(); ++i) {
        const SceneResult& s = r.scenes[i];
        double dataMax = 0.0;
        for (const CellResult& c : s.cells)
            for (int sd = 0; sd < kSideCount; ++sd)
                for (int m = 0; m < kModeCount; ++m)
                    if (c.sides[std::size_t(sd)][std::size_t(m)].ran)
                        dataMax =
                            std::max(dataMax, fps(c.sides[std::size_t(sd)][std::size_t(m)].median));
        const auto [ox, oy] = panelOrigin(i, header);
        const Plot p = drawLinearAxes(svg, ox, oy, s.scene->label, dataMax, "fps");
        auto px = [&](std::uint32_t t) {
            return hi > lo ? p.x0 + 10 + (p.w - 20) * (std::log2(double(t)) - lo) / (hi - lo)
                           : p.x0 + p.w / 2;
        };
        for (std::uint32_t t : threads)
            svg.text(px(t), p.y0 + p.h + 14, std::to_string(t), 10);
        svg.text(p.x0 + p.w / 2, p.y0 + p.h + 28, "threads", 10, "middle", "normal", "#555");
        for (int sd = 0; sd < kSideCount; ++sd) {
            for (Mode m : {Mode::kHard, Mode::kEye}) {
                std::vector<std::pair<double, double>> pts;
                for (std::uint32_t t : threads) {
                    const CellResult* c = s.cell(t);
                    if (c && c->at(Side(sd), m).ran)
                        pts.push_back({px(t), p.py(fps(c->at(Side(sd), m).median))});
                }
                svg.polyline(pts, kSideColor[sd], m == Mode::kEye ? "5,4" : nullptr);
            }
        }
    }
    return svg.finish();
}

std::string phaseBreakdownSvg(const BenchResults& r, std::uint32_t threads, Mode mode) {
    const double header = 74;
    Svg svg(kPanelW * kColumns, chartHeight(r.scenes.size(), header),
            std::string("Where the frame goes: ") +
                (mode == Mode::kHard ? "eye + hard shadows" : "eye only") + ", " +
                std::to_string(threads) + (threads == 1 ? " thread, " : " threads, ") +
                std::to_string(r.options.width) + "x" + std::to_string(r.options.height) +
                " (ms, medians)");
    for (int ph = 0; ph < 4; ++ph) {
        svg.rect(14 + 95.0 * ph, 36, 14, 12, kPhaseColor[ph]);
        svg.text(33 + 95.0 * ph, 46, kPhaseLabel[ph], 11, "start");
    }
    svg.line(392, 42, 412, 42, "#222", 1.2);
    svg.text(416, 46, "whole frame (phases need not add up to it)", 10, "start");
    svg.text(14, 64,
             "llvmpipe's phases: vertex upload / depth-only pass / six cube-face depth passes / "
             "shadow-map lookup pass. Embree's build: rtcCommitScene (BVH rebuilt every frame).",
             10, "start", "normal", "#555");
    for (std::size_t i = 0; i < r.scenes.size(); ++i) {
        const SceneResult& s = r.scenes[i];
        const CellResult* c = s.cell(threads);
        const auto [ox, oy] = panelOrigin(i, header);
        double dataMax = 0.0;
        if (c)
            for (int sd = 0; sd < kSideCount; ++sd)
                if (c->at(Side(sd), mode).ran)
                    dataMax = std::max(dataMax, c->at(Side(sd), mode).median.frameMs);
        const Plot p = drawLinearAxes(svg, ox, oy, s.scene->label, dataMax, "ms");
        const double slot = p.w / kSideCount, barW = slot * 0.5;
        for (int sd = 0; sd < kSideCount; ++sd) {
            const double bx = p.x0 + slot * sd + (slot - barW) / 2;
            svg.text(bx + barW / 2, p.y0 + p.h + 14, kSideLabel[sd], 10, "middle", "bold",
                     kSideColor[sd]);
            if (!c || !c->at(Side(sd), mode).ran) {
                svg.text(bx + barW / 2, p.y0 + p.h - 6, "not run", 9);
                continue;
            }
            const PhaseTimes& t = c->at(Side(sd), mode).median;
            const double parts[4] = {t.buildMs, t.eyeMs, t.shadowMs, t.shadeMs};
            double base = 0.0;
            for (int ph = 0; ph < 4; ++ph) {
                const double top = p.py(base + parts[ph]), bottom = p.py(base);
                svg.rect(bx, top, barW, bottom - top, kPhaseColor[ph]);
                base += parts[ph];
            }
            // The frame may hold a little more than its phases (synchronisation, bookkeeping).
            svg.line(bx - 3, p.py(t.frameMs), bx + barW + 3, p.py(t.frameMs), "#222", 1.2);
            svg.text(bx + barW / 2, p.py(t.frameMs) - 4, sig3(t.frameMs), 10);
        }
    }
    return svg.finish();
}

std::string triangleScalingSvg(const BenchResults& r, std::uint32_t threads) {
    std::vector<const SceneResult*> bunnies;
    for (const SceneResult& s : r.scenes)
        if (s.scene->key.rfind("bunny-", 0) == 0 && s.cell(threads)) bunnies.push_back(&s);
    if (bunnies.size() < 2) return {};
    std::sort(bunnies.begin(), bunnies.end(), [](const SceneResult* a, const SceneResult* b) {
        return a->scene->triangleCount() < b->scene->triangleCount();
    });
    const double width = 620, height = 380, x0 = 70, y0 = 70, w = 520, h = 250;
    Svg svg(width, height,
            "Triangle scaling on the bunny: eye + hard frame, " + std::to_string(threads) +
                (threads == 1 ? " thread" : " threads") + " (log-log)");
    legendSides(svg, 14, 46, false);
    double lo = 1e300, hi = 0.0;
    for (const SceneResult* s : bunnies)
        for (int sd = 0; sd < kSideCount; ++sd)
            if (s->cell(threads)->at(Side(sd), Mode::kHard).ran) {
                const double ms = s->cell(threads)->at(Side(sd), Mode::kHard).median.frameMs;
                lo = std::min(lo, ms);
                hi = std::max(hi, ms);
            }
    if (!(hi > 0.0)) return {};
    const double ly0 = std::floor(std::log10(lo)), ly1 = std::ceil(std::log10(hi) + 1e-9);
    const double tx0 = std::log10(double(bunnies.front()->scene->triangleCount()));
    const double tx1 = std::log10(double(bunnies.back()->scene->triangleCount()));
    auto px = [&](double tris) {
        return x0 + w * (std::log10(tris) - tx0) / std::max(tx1 - tx0, 1e-9);
    };
    auto py = [&](double ms) {
        return y0 + h - h * (std::log10(ms) - ly0) / std::max(ly1 - ly0, 1e-9);
    };
    for (double e = ly0; e <= ly1 + 1e-9; e += 1.0) {
        const double v = std::pow(10.0, e);
        svg.line(x0, py(v), x0 + w, py(v), "#e5e5e5");
        svg.text(x0 - 6, py(v) + 4, sig3(v) + " ms", 10, "end");
    }
    svg.line(x0, y0 + h, x0 + w, y0 + h, "#888");
    svg.line(x0, y0, x0, y0 + h, "#888");
    for (const SceneResult* s : bunnies) {
        const double tris = double(s->scene->triangleCount());
        svg.text(px(tris), y0 + h + 16, thousands(s->scene->triangleCount()), 10);
    }
    svg.text(x0 + w / 2, y0 + h + 34, "triangles (bunny + 2-triangle ground)", 10, "middle",
             "normal", "#555");
    for (int sd = 0; sd < kSideCount; ++sd) {
        std::vector<std::pair<double, double>> pts;
        for (const SceneResult* s : bunnies) {
            const SideResult& x = s->cell(threads)->at(Side(sd), Mode::kHard);
            if (x.ran) pts.push_back({px(double(s->scene->triangleCount())), py(x.median.frameMs)});
        }
        svg.polyline(pts, kSideColor[sd], nullptr);
    }
    return svg.finish();
}

std::string writeCharts(const BenchResults& r, const std::filesystem::path& dir,
                        std::vector<std::string>& written) {
    const std::vector<std::uint32_t>& t = r.options.threads;
    const std::uint32_t main = std::find(t.begin(), t.end(), 2u) != t.end() ? 2u : t.front();
    std::vector<std::pair<std::string, std::string>> charts = {
        {"thread_scaling.svg", threadScalingSvg(r)},
        {"phase_breakdown_hard.svg", phaseBreakdownSvg(r, main, Mode::kHard)},
        {"phase_breakdown_eye.svg", phaseBreakdownSvg(r, main, Mode::kEye)},
        {"triangle_scaling.svg", triangleScalingSvg(r, main)},
    };
    for (const auto& [name, content] : charts) {
        if (content.empty()) continue;
        const std::filesystem::path path = dir / name;
        std::ofstream file(path, std::ios::binary | std::ios::trunc);
        file << content;
        file.close();
        if (!file) return path.string() + ": cannot write";
        written.push_back(path.string());
    }
    return {};
}

}  // namespace gnomon::bench
