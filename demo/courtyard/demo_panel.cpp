#include "demo_panel.h"

#include <imgui.h>
#include <algorithm>
#include <cstdio>

#include <glm/geometric.hpp>

#include "gnomon/frame_output.h"

namespace gnomon::walkthrough {
namespace {

constexpr int kMaxThreads = 8;
constexpr std::size_t kAveragedFrames = 30;
constexpr float kWidgetWidth = 200.0f;

void phaseRow(const char* name, double ms, double frameMs) {
    ImGui::TableNextRow();
    ImGui::TableSetColumnIndex(0);
    ImGui::TextUnformatted(name);
    ImGui::TableSetColumnIndex(1);
    ImGui::Text("%8.2f", ms);
    ImGui::TableSetColumnIndex(2);
    ImGui::Text("%5.1f %%", frameMs > 0.0 ? 100.0 * ms / frameMs : 0.0);
}

void timingSection(const PanelModel& model) {
    if (model.history.empty()) {
        ImGui::TextUnformatted("timings from the next frame on");
        return;
    }
    const PhaseSummary s = model.history.recentMean(kAveragedFrames);
    const FrameRecord& last = model.history.last();
    ImGui::Text("%.1f fps   %.1f ms / frame   %ux%u, %zu light%s", s.fps(), s.frameMs, last.width,
                last.height, last.lights, last.lights == 1 ? "" : "s");
    const std::vector<float>& times = model.history.frameTimes();
    const float top = times.empty() ? 1.0f : *std::max_element(times.begin(), times.end());
    char overlay[64];
    std::snprintf(overlay, sizeof overlay, "frame ms (last %zu), max %.0f", times.size(), top);
    ImGui::PlotLines("##frametimes", times.data(), static_cast<int>(times.size()), 0, overlay, 0.0f,
                     top * 1.15f,
                     // An explicit width: this Dear ImGui (1.86) takes no negative sizes here.
                     ImVec2(ImGui::GetContentRegionAvail().x, 48.0f));

    if (ImGui::BeginTable("phases", 3, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit)) {
        ImGui::TableSetupColumn("phase", ImGuiTableColumnFlags_WidthStretch);
        ImGui::TableSetupColumn("ms");
        ImGui::TableSetupColumn("of frame");
        ImGui::TableHeadersRow();
        // Both pose nodes: the scene's glTF animations and the demo's prop motions.
        phaseRow("animate", s.animateMs + s.updateMs, s.frameMs);
        if (ImGui::IsItemHovered()) {
            ImGui::SetTooltip("glTF animations %.2f ms, props %.2f ms", s.animateMs, s.updateMs);
        }
        phaseRow("skin", s.skinMs, s.frameMs);
        phaseRow("flatten", s.flattenMs, s.frameMs);
        phaseRow("build grids", s.buildMs, s.frameMs);
        phaseRow("eye rays", s.eyeMs, s.frameMs);
        phaseRow("shadow rays", s.shadowMs, s.frameMs);
        phaseRow("shade", s.shadeMs, s.frameMs);
        phaseRow("upload", s.uploadMs, s.frameMs);
        phaseRow("panel + draw", s.uiMs, s.frameMs);
        phaseRow("present", s.presentMs, s.frameMs);
        ImGui::EndTable();
    }
    ImGui::Text("build: %.1f %% of the frame (mean of last %zu)", 100.0 * s.buildShare(),
                std::min(kAveragedFrames, times.size()));
    ImGui::Text("eye %.1f Mrays/s   shadow %.1f Mrays/s", s.eyeMraysPerS, s.shadowMraysPerS);
    const gnomon::FrameStats& m = last.trace.module;
    if (ImGui::TreeNode("counters")) {
        ImGui::TextWrapped(
            "shadow queries %llu: %llu traced, %llu lit early (cell distance), "
            "%llu facing away",
            static_cast<unsigned long long>(m.shadowQueries),
            static_cast<unsigned long long>(m.shadowRaysTraced),
            static_cast<unsigned long long>(m.shadowEarlyLit),
            static_cast<unsigned long long>(m.shadowBackFacing));
        ImGui::TextWrapped("grids %.1f MiB; triangle references: %llu eye, %llu light",
                           static_cast<double>(m.gridBytes) / (1024.0 * 1024.0),
                           static_cast<unsigned long long>(m.eyeTriangleRefs),
                           static_cast<unsigned long long>(m.lightTriangleRefs));
        ImGui::TreePop();
    }
}

const char* lightTypeName(const gnomon::Light& light) {
    switch (light.type) {
        case gnomon::LightType::kSpot:
            return "spot";
        case gnomon::LightType::kDirectional:
            return "directional";
        case gnomon::LightType::kPoint:
            break;
    }
    switch (light.shape) {
        case gnomon::AreaShape::kRect:
            return "rect";
        case gnomon::AreaShape::kDisk:
            return "disk";
        case gnomon::AreaShape::kSphere:
            return "sphere";
        case gnomon::AreaShape::kNone:
            break;
    }
    return "point";
}

bool isArea(const gnomon::Light& light) {
    return light.type == gnomon::LightType::kPoint && light.shape != gnomon::AreaShape::kNone;
}

// The light's size as the module reads it: cone angle, radius or edge lengths.
void sizeText(const gnomon::Light& light, char* out, std::size_t n) {
    if (light.type == gnomon::LightType::kSpot) {
        std::snprintf(out, n, "cone %.0f deg", light.coneAngleDegrees);
    } else if (light.type == gnomon::LightType::kDirectional) {
        std::snprintf(out, n, "parallel");
    } else if (light.shape == gnomon::AreaShape::kRect) {
        std::snprintf(out, n, "%.2f x %.2f m", glm::length(light.edgeU), glm::length(light.edgeV));
    } else if (light.shape != gnomon::AreaShape::kNone) {
        std::snprintf(out, n, "r %.2f m", light.radius);
    } else {
        std::snprintf(out, n, "size 0");
    }
}

// Grid resolution of the light under the options in effect: the one its grid was built at
// this frame when known (a point or spot grid may be built coarser or finer than asked,
// Options::adaptLightResolution).
void gridText(const gnomon::Light& light, const gnomon::Options& o, const gnomon::LightStats* ls,
              char* out, std::size_t n) {
    const bool built = ls && ls->resolution > 0;
    if (o.shadows == gnomon::ShadowMode::kOff) {
        std::snprintf(out, n, "-");
    } else if (o.shadows == gnomon::ShadowMode::kSoft && isArea(light)) {
        // The slices built: more than asked where the light's casters reach deep.
        const std::uint64_t perSlice = 6ull * o.softGridResolution * o.softGridResolution;
        const std::uint32_t slices = ls && ls->cells > 0 && perSlice > 0
                                         ? std::uint32_t(ls->cells / perSlice)
                                         : o.softGridSlices;
        std::snprintf(out, n, "%u^2 x %u", o.softGridResolution, slices);
    } else if (light.type == gnomon::LightType::kSpot) {
        std::snprintf(out, n, "%u^2", built ? ls->resolution : o.spotResolution);
    } else if (light.type == gnomon::LightType::kDirectional) {
        std::snprintf(out, n, "%u^2", o.directionalResolution);
    } else {
        std::snprintf(out, n, "6 x %u^2", built ? ls->resolution : o.cubeFaceResolution);
    }
}

const char* costName(gnomon::LightStats::Cost cost) {
    switch (cost) {
        case gnomon::LightStats::Cost::kTraced:
            return "traced";
        case gnomon::LightStats::Cost::kUnshadowed:
            return "unshadowed";
        case gnomon::LightStats::Cost::kCulled:
            return "culled";
    }
    return "?";
}

// 1234 -> "1234", 123456 -> "123k", 12345678 -> "12.3M".
void countText(double v, char* out, std::size_t n) {
    if (v >= 1e7) {
        std::snprintf(out, n, "%.1fM", v / 1e6);
    } else if (v >= 1e5) {
        std::snprintf(out, n, "%.0fk", v / 1e3);
    } else {
        std::snprintf(out, n, "%.0f", v);
    }
}

void legendSwatch(std::uint8_t kind, const char* label) {
    std::uint8_t rgb[3];
    queryKindColor(kind, rgb);
    ImGui::ColorButton(label, ImVec4(rgb[0] / 255.0f, rgb[1] / 255.0f, rgb[2] / 255.0f, 1.0f),
                       ImGuiColorEditFlags_NoTooltip, ImVec2(10, 10));
    ImGui::SameLine();
    ImGui::TextUnformatted(label);
}

void viewLegend(const PanelModel& model) {
    using K = gnomon::ShadowQueryKind;
    const auto k = [](K kind) { return static_cast<std::uint8_t>(kind); };
    switch (model.settings.view) {
        case DebugView::kQueryKinds:
            legendSwatch(k(K::kFacesAway), "faces away");
            ImGui::SameLine();
            legendSwatch(k(K::kOutside), "outside range/cone");
            legendSwatch(k(K::kEarlyLit), "early lit");
            ImGui::SameLine();
            legendSwatch(k(K::kTracedLit), "traced lit");
            ImGui::SameLine();
            legendSwatch(k(K::kTracedShadowed), "traced shadowed");
            legendSwatch(k(K::kUnshadowed), "unshadowed");
            ImGui::SameLine();
            legendSwatch(k(K::kCulled), "culled");
            ImGui::SameLine();
            legendSwatch(k(K::kSoftTraced), "soft traced");
            break;
        case DebugView::kEarlyOut:
            legendSwatch(k(K::kEarlyLit), "lit by the cell's minimum distance, no ray");
            break;
        case DebugView::kBackFacing:
            legendSwatch(k(K::kFacesAway), "faces away from the light: no ray");
            break;
        case DebugView::kCellOccupancy:
        case DebugView::kEyeTiles: {
            std::uint8_t lo[3], mid[3], hi[3];
            heatColor(0.0f, lo);
            heatColor(0.5f, mid);
            heatColor(1.0f, hi);
            const auto swatch = [](const std::uint8_t* c, const char* id) {
                ImGui::ColorButton(id, ImVec4(c[0] / 255.0f, c[1] / 255.0f, c[2] / 255.0f, 1.0f),
                                   ImGuiColorEditFlags_NoTooltip, ImVec2(10, 10));
                ImGui::SameLine(0.0f, 0.0f);
            };
            swatch(lo, "##lo");
            swatch(mid, "##mid");
            swatch(hi, "##hi");
            ImGui::SameLine();
            ImGui::Text("%s: 0 .. %u (log scale)",
                        model.settings.view == DebugView::kEyeTiles ? "triangles per tile"
                                                                    : "triangles in the cell",
                        model.heatTop);
            break;
        }
        default:
            break;
    }
}

void settingsSection(PanelModel& model) {
    Settings& s = model.settings;
    ImGui::PushItemWidth(kWidgetWidth);
    ImGui::SliderInt("worker threads", &s.threads, 1, kMaxThreads);
    ImGui::SameLine();
    ImGui::TextDisabled("(%u)", model.threadsInUse);
    ImGui::TextUnformatted("shadows");
    const struct {
        const char* name;
        gnomon::ShadowMode mode;
    } modes[] = {{"off", gnomon::ShadowMode::kOff},
                 {"hard", gnomon::ShadowMode::kHard},
                 {"soft", gnomon::ShadowMode::kSoft}};
    for (const auto& m : modes) {
        ImGui::SameLine();
        if (ImGui::RadioButton(m.name, s.shadows == m.mode)) s.shadows = m.mode;
    }
    if (s.shadows == gnomon::ShadowMode::kSoft) {
        ImGui::SliderInt("soft samples", &s.softSamples, 1, 64, "%d rays / pixel");
        ImGui::Checkbox("denoise", &s.softDenoise);
        ImGui::SameLine();
        ImGui::Checkbox("temporal", &s.softTemporal);
        if (!model.history.empty() && s.softTemporal) {
            ImGui::SameLine();
            ImGui::TextDisabled("(%u frames)", model.history.last().trace.module.softAccumulated);
        }
    }
    ImGui::SliderInt("point grid", &s.cubeResolution, 8, 512, "%d cells / face edge");
    ImGui::SliderInt("spot grid", &s.spotResolution, 8, 512, "%d cells / edge");
    ImGui::SliderInt("eye tile", &s.tileSize, 8, 256, "%d px");
    if (model.window) ImGui::SliderFloat("render scale", &s.renderScale, 0.25f, 1.0f, "%.2f");
    ImGui::Checkbox("pause time", &s.paused);

    int view = static_cast<int>(s.view);
    const char* names[kDebugViewCount];
    for (int i = 0; i < kDebugViewCount; ++i)
        names[i] = debugViewName(static_cast<DebugView>(i));
    ImGui::Combo("view", &view, names, kDebugViewCount);
    s.view = static_cast<DebugView>(view);
    if (perLightView(s.view)) {
        const int enabled =
            static_cast<int>(std::count_if(model.rig.lights().begin(), model.rig.lights().end(),
                                           [](const RigLight& l) { return l.enabled; }));
        if (enabled > 0) {
            s.maskLight = std::clamp(s.maskLight, 0, enabled - 1);
            ImGui::SliderInt("of enabled light", &s.maskLight, 0, enabled - 1);
        } else {
            ImGui::TextDisabled("no light enabled");
        }
    }
    viewLegend(model);
    ImGui::PopItemWidth();
}

// A light's base values (the rig animates around them). Values the module rejects are kept
// here, so they can be mended; the frame traces the light's last accepted value meanwhile.
void lightEditor(RigLight& light) {
    gnomon::Light& b = light.base;
    if (light.kind != RigLightKind::kSun) ImGui::DragFloat3("position", &b.position.x, 0.05f);
    if (b.type == gnomon::LightType::kSpot) {
        ImGui::DragFloat3("direction", &b.direction.x, 0.01f);
        ImGui::DragFloat("cone", &b.coneAngleDegrees, 0.5f, 0.0f, 0.0f, "%.1f deg");
    }
    if (isArea(b)) ImGui::DragFloat("radius", &b.radius, 0.01f, 0.0f, 0.0f, "%.2f m");
    ImGui::ColorEdit3("colour", &b.color.x, ImGuiColorEditFlags_Float);
}

void lightsSection(PanelModel& model) {
    const gnomon::FrameStats* stats = model.frameStats;
    std::size_t index = 0;
    // Two lines per light: what it is, then what its grid cost this frame (FrameStats::lights).
    for (RigLight& light : model.rig.lights()) {
        const std::size_t r = index++;
        ImGui::PushID(static_cast<int>(r));
        // FrameStats::lights is in the order of the frame's lights.
        const gnomon::LightStats* ls = nullptr;
        for (std::size_t k = 0; stats && light.enabled && k < model.frameRigIndex.size(); ++k) {
            if (model.frameRigIndex[k] == r && k < stats->lights.size()) ls = &stats->lights[k];
        }
        const gnomon::Light& l = light.current;
        char size[32], grid[32], cells[16], refs[16];
        sizeText(l, size, sizeof size);
        gridText(l, model.options, ls, grid, sizeof grid);

        ImGui::Checkbox("##on", &light.enabled);
        ImGui::SameLine();
        const glm::vec3& c = l.color;
        ImGui::ColorButton(
            "##colour", ImVec4(std::min(c.r, 1.0f), std::min(c.g, 1.0f), std::min(c.b, 1.0f), 1.0f),
            ImGuiColorEditFlags_NoTooltip, ImVec2(12, 12));
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("linear RGB %.2f, %.2f, %.2f", c.r, c.g, c.b);
        ImGui::SameLine();
        ImGui::Text("%s: %s, %s", kindName(light.kind), lightTypeName(l), size);
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", light.name.c_str());
        ImGui::SameLine(kPanelWidth - 96.0f);
        ImGui::TextUnformatted(ls ? costName(ls->cost) : light.enabled ? "-" : "off");

        ImGui::Indent(30.0f);
        if (l.type == gnomon::LightType::kDirectional) {
            const glm::vec3 d = glm::normalize(l.direction);
            ImGui::TextDisabled("along %.2f %.2f %.2f, grid %s", d.x, d.y, d.z, grid);
        } else {
            ImGui::TextDisabled("at %.1f %.1f %.1f, grid %s", l.position.x, l.position.y,
                                l.position.z, grid);
        }
        if (ls && ls->cost == gnomon::LightStats::Cost::kTraced) {
            countText(ls->cells, cells, sizeof cells);
            countText(static_cast<double>(ls->triangleRefs), refs, sizeof refs);
            ImGui::TextDisabled("%s cells, %s refs, %.1f MiB, %.1f ms", cells, refs,
                                static_cast<double>(ls->gridBytes) / (1 << 20), ls->buildMs);
        }
        if (r < model.lightErrors.size() && !model.lightErrors[r].empty()) {
            ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.45f, 0.35f, 1.0f));
            ImGui::TextWrapped("%s (tracing its last good value)", model.lightErrors[r].c_str());
            ImGui::PopStyleColor();
        }
        ImGui::Unindent(30.0f);
        ImGui::PopID();
    }
    if (ImGui::TreeNode("edit lights")) {
        ImGui::PushItemWidth(kWidgetWidth);
        int id = 0;
        for (RigLight& light : model.rig.lights()) {
            ImGui::PushID(id++);
            if (ImGui::TreeNode("##light", "%s", light.name.c_str())) {
                lightEditor(light);
                ImGui::TreePop();
            }
            ImGui::PopID();
        }
        ImGui::PopItemWidth();
        ImGui::TreePop();
    }
}

void sceneSection(PanelModel& model) {
    ImGui::PushItemWidth(kPanelWidth - 80.0f);
    const bool enter =
        ImGui::InputTextWithHint("##scene path", ".glb, .gltf or .obj file", model.scenePath.data(),
                                 model.scenePath.size(), ImGuiInputTextFlags_EnterReturnsTrue);
    ImGui::PopItemWidth();
    ImGui::SameLine();
    if ((ImGui::Button("Load") || enter) && !model.scenePath.empty() &&
        model.scenePath[0] != '\0') {
        model.sceneRequest = std::string(model.scenePath.data());
    }
    const SceneLoadStatus& status = model.sceneStatus;
    if (!status.attempted) return;
    // A failure is shown at the top of the panel, open or closed; here only what loaded.
    if (status.ok) {
        ImGui::TextDisabled("loaded %s, seen from %s", status.path.c_str(),
                            status.viewSource.c_str());
    }
    if (status.warnings > 0) {
        ImGui::TextWrapped("%zu loader warning%s, first: %s", status.warnings,
                           status.warnings == 1 ? "" : "s", status.firstWarning.c_str());
    }
}

void cameraSection(PanelModel& model) {
    const glm::vec3& eye = model.camera.eye;
    const char* back = model.home == CameraMode::kPath ? "back to the walkthrough (P)"
                                                       : "back to the scene's view (P)";
    if (model.mode == CameraMode::kPath) {
        ImGui::Text("walkthrough %.1f / %.0f s", model.walkSeconds, model.walkPeriod);
    } else if (model.mode == CameraMode::kView) {
        ImGui::TextUnformatted("the loaded scene's view");
    } else {
        ImGui::TextUnformatted("free flight");
        ImGui::SameLine();
        if (ImGui::SmallButton(back)) model.mode = model.home;
    }
    ImGui::Text("eye %.2f, %.2f, %.2f", eye.x, eye.y, eye.z);
    if (model.window) {
        ImGui::TextDisabled("WASD move, Q/E down/up, right mouse: look,");
        ImGui::TextDisabled("Shift faster, P back, F1 panel, Esc quit");
    }
}

}  // namespace

void drawPanel(PanelModel& model) {
    const ImGuiViewport* viewport = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos(ImVec2(kPanelMargin, kPanelMargin), ImGuiCond_Always);
    ImGui::SetNextWindowSize(
        ImVec2(kPanelWidth, std::max(100.0f, viewport->Size.y - 2.0f * kPanelMargin)),
        ImGuiCond_Always);
    ImGui::SetNextWindowBgAlpha(0.82f);
    const ImGuiWindowFlags flags =
        ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse;
    // Tighter than Dear ImGui's default spacing, so the whole panel fits a 720-pixel window.
    ImGui::PushStyleVar(ImGuiStyleVar_ItemSpacing, ImVec2(8.0f, 2.0f));
    ImGui::PushStyleVar(ImGuiStyleVar_FramePadding, ImVec2(4.0f, 1.0f));
    if (ImGui::Begin("Gnomon - courtyard walkthrough", nullptr, flags)) {
        ImGui::TextDisabled("%s, %zu triangles, %zu moving props", model.scene.c_str(),
                            model.triangles, model.animatedProps);
        if (model.animations > 0 || model.skinnedMeshes > 0) {
            ImGui::TextDisabled("%zu glTF animation%s, %zu skinned mesh%s", model.animations,
                                model.animations == 1 ? "" : "s", model.skinnedMeshes,
                                model.skinnedMeshes == 1 ? "" : "es");
        }
        ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyle().Colors[ImGuiCol_TextDisabled]);
        ImGui::TextWrapped("%s", model.presenter.c_str());
        ImGui::PopStyleColor();
        if (!model.moduleMessage.empty()) ImGui::TextWrapped("%s", model.moduleMessage.c_str());
        if (model.sceneStatus.attempted && !model.sceneStatus.ok) {
            ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.45f, 0.35f, 1.0f));
            ImGui::TextWrapped("%s (kept the last scene)", model.sceneStatus.error.c_str());
            ImGui::PopStyleColor();
        }
        // Closed at first (one line), near the top so it is found without scrolling.
        if (ImGui::CollapsingHeader("load another scene")) sceneSection(model);
        if (ImGui::CollapsingHeader("timing", ImGuiTreeNodeFlags_DefaultOpen)) timingSection(model);
        if (ImGui::CollapsingHeader("settings", ImGuiTreeNodeFlags_DefaultOpen)) {
            settingsSection(model);
        }
        if (ImGui::CollapsingHeader("lights", ImGuiTreeNodeFlags_DefaultOpen)) lightsSection(model);
        if (ImGui::CollapsingHeader("camera", ImGuiTreeNodeFlags_DefaultOpen)) cameraSection(model);
    }
    ImGui::End();
    ImGui::PopStyleVar(2);
}

}  // namespace gnomon::walkthrough
