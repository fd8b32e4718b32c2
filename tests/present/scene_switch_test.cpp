// Loading a scene while the walkthrough runs (issue 9): a malformed .glb, a missing file and a
// scene with no triangles each leave what the walkthrough renders byte-identical to the frame
// before the attempt, with one error naming the file; a good load renders the new scene — its
// silhouette pixel for pixel against the brute-force reference (tests/reference), its triangle
// count and bounds as the file states them, the rig moved into it, its glTF animation playing.
// Headless, through OSMesa, panel drawn.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "brute_force_tracer.h"
#include "gltf_test_writer.h"
#include "gnomon/engine/scene_loader.h"
#include "headless_walkthrough.h"

namespace gnomon::walkthrough {
namespace {

namespace fs = std::filesystem;
using engine::testing::GltfBuilder;
using nlohmann::json;

/// A 20 m floor at y = 0 (node 0) and a 1 m box (node 1) that animation "slide" moves from
/// x = -3 to x = 3 over 2 s; with `lines`, node 2 is a mesh of one LINES primitive (skipped).
GltfBuilder floorAndSlidingBox(bool lines) {
    GltfBuilder b;
    const int floor = b.addVec3({{-10, 0, -10}, {-10, 0, 10}, {10, 0, 10}, {10, 0, -10}});
    const int quad = b.addIndices(std::vector<std::uint16_t>{0, 1, 2, 0, 2, 3});
    const int box = b.addVec3({{-0.5f, 0, -0.5f},
                               {0.5f, 0, -0.5f},
                               {0.5f, 0, 0.5f},
                               {-0.5f, 0, 0.5f},
                               {-0.5f, 1, -0.5f},
                               {0.5f, 1, -0.5f},
                               {0.5f, 1, 0.5f},
                               {-0.5f, 1, 0.5f}});
    const int boxIndices = b.addIndices(
        std::vector<std::uint16_t>{0, 2, 1, 0, 3, 2, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4,
                                   1, 2, 6, 1, 6, 5, 2, 3, 7, 2, 7, 6, 3, 0, 4, 3, 4, 7});
    b.addMesh("floor", json::array({{{"attributes", {{"POSITION", floor}}}, {"indices", quad}}}));
    b.addMesh("box", json::array({{{"attributes", {{"POSITION", box}}}, {"indices", boxIndices}}}));
    b.addNode({{"name", "floor"}, {"mesh", 0}});
    b.addNode({{"name", "box"}, {"mesh", 1}, {"translation", {-3, 0, 2}}});
    std::vector<int> roots{0, 1};
    if (lines) {
        const int wire = b.addVec3({{0, 3, 0}, {1, 3, 0}});
        b.addMesh("wire", json::array({{{"attributes", {{"POSITION", wire}}},
                                        {"mode", engine::testing::kModeLines}}}));
        b.addNode({{"name", "wire"}, {"mesh", 2}});
        roots.push_back(2);
    }
    b.setScene(roots);
    const std::vector<float> times{0.0f, 2.0f}, slide{-3, 0, 2, 3, 0, 2};
    const int input = b.addAccessor(b.addView(times.data(), times.size() * sizeof(float)),
                                    engine::testing::kFloat, 2, "SCALAR");
    const int output = b.addAccessor(b.addView(slide.data(), slide.size() * sizeof(float)),
                                     engine::testing::kFloat, 2, "VEC3");
    b.doc["animations"] = json::array(
        {{{"name", "slide"},
          {"samplers", json::array({{{"input", input}, {"output", output}}})},
          {"channels",
           json::array({{{"sampler", 0}, {"target", {{"node", 1}, {"path", "translation"}}}}})}}});
    return b;
}

/// Only a LINES primitive: loads (with a warning that it was skipped) and has no triangles.
GltfBuilder linesOnly() {
    GltfBuilder b;
    const int wire = b.addVec3({{0, 0, 0}, {1, 0, 0}});
    b.addMesh("wire", json::array({{{"attributes", {{"POSITION", wire}}},
                                    {"mode", engine::testing::kModeLines}}}));
    b.addNode({{"name", "wire"}, {"mesh", 0}});
    b.setScene({0});
    return b;
}

/// `copies` copies of one 200 m triangle in z = 0 (three shared vertices), seen from a glTF
/// camera 1 m in front of it: every pixel, so every eye tile, sees every copy.
GltfBuilder wallOfCopies(std::size_t copies) {
    GltfBuilder b;
    const int corners = b.addVec3({{-100, -100, 0}, {100, -100, 0}, {0, 100, 0}});
    std::vector<std::uint16_t> indices;
    for (std::size_t i = 0; i < copies; ++i)
        indices.insert(indices.end(), {0, 1, 2});
    const int tris = b.addIndices(indices);
    b.addMesh("wall", json::array({{{"attributes", {{"POSITION", corners}}}, {"indices", tris}}}));
    b.addNode({{"name", "wall"}, {"mesh", 0}});
    b.doc["cameras"] =
        json::array({{{"type", "perspective"}, {"perspective", {{"yfov", 1.0}, {"znear", 0.01}}}}});
    b.addNode({{"name", "eye"}, {"camera", 0}, {"translation", {0, 0, 1}}});
    b.setScene({0, 1});
    return b;
}

class SceneSwitch : public HeadlessWalkthrough {
protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir_ = engine::testing::makeTestDir("scene_switch", info->name());
        HeadlessWalkthrough::SetUp();
    }
    void TearDown() override { fs::remove_all(dir_); }

    void start(DebugView view, bool paused, int tileSize = 64) {
        Settings settings;
        settings.threads = 2;
        settings.paused = paused;  // paused: every frame at the same time, the same image
        settings.view = view;
        settings.tileSize = tileSize;
        HeadlessWalkthrough::start(settings);
    }

    fs::path dir_;
};

TEST_F(SceneSwitch, AFailedLoadChangesNothingThatIsRendered) {
    start(DebugView::kColor, true);
    frame();  // the first frame's tone-mapping range is the analytic one; compare later frames
    const std::vector<std::uint8_t> good = frame();
    const std::size_t triangles = walk_->triangleCount();
    const gnomon::Camera camera = walk_->lastCamera();
    const std::vector<gnomon::Light> lights = walk_->frameLights();

    // A .glb cut off in its JSON chunk, a file that is not there, and a scene that loads but
    // has no triangles (its one primitive is LINES, skipped with a warning).
    const std::vector<std::uint8_t> whole = floorAndSlidingBox(false).glb();
    const fs::path truncated = dir_ / "truncated.glb";
    engine::testing::writeBytes(truncated, whole.data(), whole.size() / 3);
    const fs::path missing = dir_ / "no_such_scene.glb";
    const fs::path empty = dir_ / "lines_only.glb";
    linesOnly().writeGlb(empty);

    for (const fs::path& path : {truncated, missing, empty}) {
        SCOPED_TRACE(path.filename().string());
        EXPECT_FALSE(walk_->loadScene(path));
        const SceneLoadStatus& status = walk_->sceneStatus();
        EXPECT_TRUE(status.attempted);
        EXPECT_FALSE(status.ok);
        EXPECT_NE(status.error.find(path.filename().string()), std::string::npos) << status.error;
        EXPECT_EQ(status.error.find('\n'), std::string::npos) << status.error;
        EXPECT_EQ(frame(), good);
        EXPECT_EQ(walk_->sceneName(), "courtyard.glb");
        EXPECT_EQ(walk_->triangleCount(), triangles);
        EXPECT_EQ(walk_->mode(), CameraMode::kPath);
        EXPECT_EQ(walk_->lastCamera().eye, camera.eye);
        ASSERT_EQ(walk_->frameLights().size(), lights.size());
        for (std::size_t i = 0; i < lights.size(); ++i)
            EXPECT_EQ(walk_->frameLights()[i].position, lights[i].position) << "light " << i;
    }
    EXPECT_NE(walk_->sceneStatus().error.find("no triangles"), std::string::npos)
        << walk_->sceneStatus().error;
    EXPECT_EQ(walk_->sceneStatus().warnings, 1u);  // the skipped LINES primitive, counted

    // The panel's way in: a request, taken at the start of the next frame.
    walk_->requestScene(missing.string());
    EXPECT_EQ(frame(), good);
    EXPECT_NE(walk_->sceneStatus().error.find("no_such_scene.glb"), std::string::npos);
}

TEST_F(SceneSwitch, ASceneTheModuleCannotTraceGivesWayToTheLastGoodOne) {
    start(DebugView::kColor, true, 4);  // 4-pixel eye tiles: 24 x 14 of them
    frame();
    const std::vector<std::uint8_t> good = frame();
    const std::size_t triangles = walk_->triangleCount();
    const std::vector<gnomon::Light> lights = walk_->frameLights();

    // 200,000 copies over all 96 x 54 pixels: 200,000 x 336 tiles = 67.2M references, over the
    // eye grid's budget (Options::maxGridReferences, 2^25 = 33.6M). The file itself is fine.
    const fs::path path = dir_ / "wall.glb";
    wallOfCopies(200000).writeGlb(path);
    ASSERT_TRUE(walk_->loadScene(path)) << walk_->sceneStatus().error;
    EXPECT_EQ(walk_->sceneName(), "wall.glb");

    // Its first frame fails in the module: the walkthrough goes back to the courtyard and traces
    // it in the same frame, so the frame succeeds.
    frame();
    const SceneLoadStatus& status = walk_->sceneStatus();
    EXPECT_FALSE(status.ok);
    EXPECT_NE(status.error.find("wall.glb"), std::string::npos) << status.error;
    EXPECT_NE(status.error.find("eye grid"), std::string::npos) << status.error;
    EXPECT_EQ(walk_->sceneName(), "courtyard.glb");
    EXPECT_EQ(walk_->mode(), CameraMode::kPath);
    EXPECT_EQ(walk_->triangleCount(), triangles);
    ASSERT_EQ(walk_->frameLights().size(), lights.size());
    for (std::size_t i = 0; i < lights.size(); ++i)
        EXPECT_EQ(walk_->frameLights()[i].position, lights[i].position) << "light " << i;
    // The frame loop was rebuilt over the courtyard, so its tone-mapping range restarted with
    // that frame; from the next frame on, the image is the one before the attempt.
    EXPECT_EQ(frame(), good);
}

TEST_F(SceneSwitch, AGoodLoadRendersTheNewSceneAsTheReferenceSeesIt) {
    start(DebugView::kTriangleId, true);
    frame();
    const std::vector<std::uint8_t> courtyard = frame();

    // tests/demo/data/box_on_ground.obj: a 4 x 4 ground quad at y = 0 and a unit cube over
    // y 1..2, 2 + 12 triangles, bounds [-2, 2] x [0, 2] x [-2, 2]; no camera.
    const fs::path box = fs::path(GNOMON_TEST_DATA_DIR) / "box_on_ground.obj";
    ASSERT_TRUE(walk_->loadScene(box)) << walk_->sceneStatus().error;
    EXPECT_TRUE(walk_->sceneStatus().ok);
    EXPECT_EQ(walk_->sceneStatus().warnings, 0u);
    EXPECT_EQ(walk_->sceneStatus().viewSource, "a view of its bounds");
    EXPECT_EQ(walk_->sceneName(), "box_on_ground.obj");
    EXPECT_EQ(walk_->mode(), CameraMode::kView);
    const std::vector<std::uint8_t> shown = frame();
    EXPECT_EQ(walk_->triangleCount(), 14u);
    EXPECT_NE(shown, courtyard);
    const gnomon::Camera camera = walk_->lastCamera();
    EXPECT_EQ(camera.target, glm::vec3(0.0f, 1.0f, 0.0f));  // the bounds' centre
    EXPECT_EQ(camera.width, kWidth);

    // The rig came along: every torch and the lamp now inside the box's bounding sphere
    // (centre (0, 1, 0), radius |(4, 2, 4)| / 2 = 3), as they were inside the courtyard's.
    for (const gnomon::Light& l : walk_->frameLights()) {
        if (l.type == gnomon::LightType::kDirectional) continue;
        EXPECT_LT(glm::length(l.position - glm::vec3(0, 1, 0)), 3.0f)
            << l.position.x << ", " << l.position.y << ", " << l.position.z;
    }

    // The silhouette against the reference, from the file's own triangles (no engine code):
    // background exactly where the reference's eye ray hits nothing, ties excepted.
    const std::vector<glm::vec3> v{{-2, 0, -2},      {2, 0, -2},        {2, 0, 2},
                                   {-2, 0, 2},       {-0.5f, 1, -0.5f}, {0.5f, 1, -0.5f},
                                   {0.5f, 1, 0.5f},  {-0.5f, 1, 0.5f},  {-0.5f, 2, -0.5f},
                                   {0.5f, 2, -0.5f}, {0.5f, 2, 0.5f},   {-0.5f, 2, 0.5f}};
    const int faces[14][3] = {{1, 4, 3},   {1, 3, 2},   {5, 6, 7},   {5, 7, 8}, {9, 12, 11},
                              {9, 11, 10}, {8, 7, 11},  {8, 11, 12}, {6, 5, 9}, {6, 9, 10},
                              {7, 6, 10},  {7, 10, 11}, {5, 8, 12},  {5, 12, 9}};
    std::vector<glm::vec3> corners;
    for (const auto& f : faces)
        for (int k = 0; k < 3; ++k)
            corners.push_back(v[static_cast<std::size_t>(f[k] - 1)]);
    gnomon::TriangleInput input;
    input.positions = corners.data();
    input.count = 14;
    const reference::Triangles triangles = reference::toDouble(input);
    const std::optional<reference::PixelCamera> pixels = reference::makePixelCamera(camera);
    ASSERT_TRUE(pixels);
    const reference::OriginView fromEye(triangles, pixels->eye);
    std::uint8_t background[3];
    triangleIdColor(gnomon::kNoTriangle, background);
    std::size_t hits = 0, checked = 0;
    for (std::uint32_t y = 0; y < kHeight; ++y) {
        for (std::uint32_t x = 0; x < kWidth; ++x) {
            const reference::EyeHit h =
                reference::traceEye(fromEye, triangles, pixels->direction(x, y));
            if (h.edgeMargin < 1e-5) continue;  // a tie: either answer is right
            const std::uint8_t* p = &shown[(std::size_t(y) * kWidth + x) * 4];
            const bool isBackground =
                p[0] == background[0] && p[1] == background[1] && p[2] == background[2];
            EXPECT_EQ(isBackground, !h.hit()) << "pixel " << x << ", " << y;
            hits += h.hit();
            ++checked;
        }
    }
    EXPECT_GT(checked, std::size_t(kWidth) * kHeight * 9 / 10);
    // The view frames the bounding sphere from outside: the scene (11% of this image: the
    // ground is seen at a slant) with background around it.
    EXPECT_GT(hits, checked / 20);
    EXPECT_LT(hits, checked / 2);
}

TEST_F(SceneSwitch, ALoadedScenesAnimationsPlayAndSkippedItemsAreCounted) {
    start(DebugView::kColor, false);
    frame();
    const fs::path path = dir_ / "sliding_box.glb";
    floorAndSlidingBox(true).writeGlb(path);
    ASSERT_TRUE(walk_->loadScene(path)) << walk_->sceneStatus().error;
    EXPECT_EQ(walk_->sceneStatus().warnings, 1u);  // the LINES primitive
    EXPECT_FALSE(walk_->sceneStatus().firstWarning.empty());
    EXPECT_EQ(walk_->session().animationCount(), 1u);
    frame();
    EXPECT_EQ(walk_->triangleCount(), 14u);  // 2 floor + 12 box; the wire is not a triangle
    // The walkthrough's clock is at 3 s: "slide" (2 s, looped) is 1 s in, box at x = 0.
    const engine::Node& boxNode = walk_->scene().nodes[1];
    EXPECT_NEAR(boxNode.translation.x, 0.0f, 1e-5f);
    walk_->advance(0.5);
    frame();
    EXPECT_NEAR(walk_->scene().nodes[1].translation.x, 1.5f, 1e-5f);  // 1.5 s in: x = 1.5
}

}  // namespace
}  // namespace gnomon::walkthrough
