#include "demo_panel.h"

#include <imgui.h>
#include <algorithm>
#include <cstdio>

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
    ImGui::Text("build: %.0f %% of the frame (mean of last %zu)", 100.0 * s.buildShare(),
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

void settingsSection(PanelModel& model) {
    Settings& s = model.settings;
    ImGui::PushItemWidth(kWidgetWidth);
    ImGui::SliderInt("worker threads", &s.threads, 1, kMaxThreads);
    ImGui::SameLine();
    ImGui::TextDisabled("(%u)", model.threadsInUse);
    ImGui::TextUnformatted("shadows");
    ImGui::SameLine();
    if (ImGui::RadioButton("off", !s.shadows)) s.shadows = false;
    ImGui::SameLine();
    if (ImGui::RadioButton("hard", s.shadows)) s.shadows = true;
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
    if (s.view == DebugView::kMask) {
        const int enabled =
            static_cast<int>(std::count_if(model.rig.lights().begin(), model.rig.lights().end(),
                                           [](const RigLight& l) { return l.enabled; }));
        if (enabled > 0) {
            s.maskLight = std::clamp(s.maskLight, 0, enabled - 1);
            ImGui::SliderInt("mask of enabled light", &s.maskLight, 0, enabled - 1);
        } else {
            ImGui::TextDisabled("no light enabled");
        }
    }
    ImGui::PopItemWidth();
}

void lightsSection(PanelModel& model) {
    const ImGuiTableFlags flags = ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit;
    if (!ImGui::BeginTable("lights", 4, flags)) return;
    ImGui::TableSetupColumn("on");
    ImGui::TableSetupColumn("light", ImGuiTableColumnFlags_WidthStretch);
    ImGui::TableSetupColumn("position");
    ImGui::TableSetupColumn("grid");
    ImGui::TableHeadersRow();
    int index = 0;
    for (RigLight& light : model.rig.lights()) {
        ImGui::PushID(index++);
        ImGui::TableNextRow();
        ImGui::TableSetColumnIndex(0);
        ImGui::Checkbox("##on", &light.enabled);
        ImGui::TableSetColumnIndex(1);
        const glm::vec3& c = light.current.color;
        ImGui::ColorButton(
            "##colour", ImVec4(std::min(c.r, 1.0f), std::min(c.g, 1.0f), std::min(c.b, 1.0f), 1.0f),
            ImGuiColorEditFlags_NoTooltip, ImVec2(12, 12));
        if (ImGui::IsItemHovered()) {
            ImGui::SetTooltip("linear RGB %.2f, %.2f, %.2f", c.r, c.g, c.b);
        }
        ImGui::SameLine();
        ImGui::Text("%s (%s)", kindName(light.kind),
                    light.current.type == gnomon::LightType::kSpot ? "spot" : "point");
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", light.name.c_str());
        ImGui::TableSetColumnIndex(2);
        const glm::vec3& p = light.current.position;
        ImGui::Text("%5.1f %4.1f %5.1f", p.x, p.y, p.z);
        ImGui::TableSetColumnIndex(3);
        if (light.current.type == gnomon::LightType::kSpot) {
            ImGui::Text("%u^2", model.options.spotResolution);
        } else {
            ImGui::Text("6 x %u^2", model.options.cubeFaceResolution);
        }
        ImGui::PopID();
    }
    ImGui::EndTable();
}

void cameraSection(PanelModel& model) {
    const glm::vec3& eye = model.camera.eye;
    if (model.mode == CameraMode::kPath) {
        ImGui::Text("walkthrough %.1f / %.0f s", model.walkSeconds, model.walkPeriod);
    } else {
        ImGui::TextUnformatted("free flight");
        ImGui::SameLine();
        if (ImGui::SmallButton("back to the walkthrough (P)")) model.mode = CameraMode::kPath;
    }
    ImGui::Text("eye %.2f, %.2f, %.2f", eye.x, eye.y, eye.z);
    if (model.window) {
        ImGui::TextDisabled("WASD move, Q/E down/up, right mouse: look,");
        ImGui::TextDisabled("Shift faster, P walkthrough, F1 panel, Esc quit");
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
