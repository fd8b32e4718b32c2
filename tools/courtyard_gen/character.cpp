#include "character.h"

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "lathe_solid.h"
#include "lattice_solid.h"

namespace gnomon::courtyard {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kEdge = 0.1;  // segments are small: a coarse 0.4 m edge would leave boxes

enum Joint {
    kRoot,
    kHips,
    kSpine,
    kHead,
    kUpperArmL,
    kForearmL,
    kUpperArmR,
    kForearmR,
    kThighL,
    kShinL,
    kThighR,
    kShinR,
    kFootL,
    kFootR,
    kJointCount
};

struct JointDef {
    const char* name;
    int parent;              ///< index in kJoints, -1 for the root
    glm::dvec3 translation;  ///< rest pose, in the parent's space
};

// Facing +Z with +Y up, the figure's left is +X. Lengths in metres: hips 0.95 m above the
// feet, legs 0.91 m from hip joint to sole.
const JointDef kJoints[kJointCount] = {
    {"walker_root", -1, {0.0, 0.0, 0.0}},
    {"walker_hips", kRoot, {0.0, 0.95, 0.0}},
    {"walker_spine", kHips, {0.0, 0.08, 0.0}},
    {"walker_head", kSpine, {0.0, 0.5, 0.0}},
    {"walker_upper_arm_l", kSpine, {0.2, 0.47, 0.0}},
    {"walker_forearm_l", kUpperArmL, {0.0, -0.29, 0.0}},
    {"walker_upper_arm_r", kSpine, {-0.2, 0.47, 0.0}},
    {"walker_forearm_r", kUpperArmR, {0.0, -0.29, 0.0}},
    {"walker_thigh_l", kHips, {0.095, -0.04, 0.0}},
    {"walker_shin_l", kThighL, {0.0, -0.43, 0.0}},
    {"walker_thigh_r", kHips, {-0.095, -0.04, 0.0}},
    {"walker_shin_r", kThighR, {0.0, -0.43, 0.0}},
    {"walker_foot_l", kShinL, {0.0, -0.4, 0.0}},
    {"walker_foot_r", kShinR, {0.0, -0.4, 0.0}},
};

constexpr glm::vec3 kTunic{0.45f, 0.07f, 0.05f};
constexpr glm::vec3 kTrousers{0.20f, 0.14f, 0.08f};
constexpr glm::vec3 kSkin{0.62f, 0.40f, 0.28f};
constexpr glm::vec3 kHair{0.10f, 0.06f, 0.03f};
constexpr glm::vec3 kBoots{0.07f, 0.05f, 0.04f};

/// Arms hang 6 degrees away from the body (about the figure's forward axis).
constexpr double kArmSpreadDegrees = 6.0;

glm::dquat about(const glm::dvec3& axis, double degrees) {
    return glm::angleAxis(glm::radians(degrees), axis);
}

glm::dquat restRotation(int joint) {
    if (joint == kUpperArmL) return about({0, 0, 1}, kArmSpreadDegrees);
    if (joint == kUpperArmR) return about({0, 0, 1}, -kArmSpreadDegrees);
    return {1.0, 0.0, 0.0, 0.0};
}

Solid lathe(std::vector<glm::dvec2> points, int minSegments) {
    LatheProfile p;
    p.points = std::move(points);
    return latheSolid(p, kEdge, minSegments);
}

struct Segment {
    int joint;
    Solid solid;  ///< in the joint's space
    glm::vec3 color;
};

std::vector<Segment> segments() {
    std::vector<Segment> s;
    s.push_back({kHips, boxSolid({-0.15, -0.1, -0.1}, {0.15, 0.1, 0.1}, kEdge), kTrousers});
    // Torso: a lathe flattened front to back, shoulders at the top.
    const Solid torso = lathe(
        {{0.0, -0.02}, {0.15, -0.02}, {0.17, 0.18}, {0.19, 0.40}, {0.13, 0.51}, {0.0, 0.53}}, 16);
    s.push_back(
        {kSpine, transformed(torso, glm::scale(glm::dmat4(1.0), {1.0, 1.0, 0.62})), kTunic});
    s.push_back({kHead, cylinderSolid(0.05, -0.04, 0.1, kEdge, 8), kSkin});
    s.push_back({kHead,
                 transformed(sphereSolid(0.115, kEdge, 12),
                             glm::translate(glm::dmat4(1.0), {0.0, 0.2, 0.01})),
                 kSkin});
    s.push_back({kHead,
                 transformed(sphereSolid(0.118, kEdge, 12),
                             glm::translate(glm::dmat4(1.0), {0.0, 0.225, -0.022})),
                 kHair});
    for (const int arm : {kUpperArmL, kUpperArmR}) {
        s.push_back(
            {arm,
             lathe({{0.0, 0.05}, {0.055, 0.02}, {0.055, -0.06}, {0.045, -0.28}, {0.0, -0.31}}, 8),
             kTunic});
    }
    for (const int forearm : {kForearmL, kForearmR}) {
        s.push_back(
            {forearm, lathe({{0.0, 0.02}, {0.045, 0.0}, {0.038, -0.22}, {0.0, -0.24}}, 8), kSkin});
        s.push_back({forearm,
                     transformed(sphereSolid(0.045, kEdge, 8),
                                 glm::translate(glm::dmat4(1.0), {0.0, -0.26, 0.0})),
                     kSkin});
    }
    for (const int thigh : {kThighL, kThighR}) {
        s.push_back({thigh, lathe({{0.0, 0.04}, {0.075, 0.0}, {0.065, -0.38}, {0.0, -0.44}}, 12),
                     kTrousers});
    }
    for (const int shin : {kShinL, kShinR}) {
        s.push_back(
            {shin, lathe({{0.0, 0.02}, {0.06, 0.0}, {0.045, -0.36}, {0.0, -0.42}}, 12), kBoots});
    }
    for (const int foot : {kFootL, kFootR}) {
        // Sole on the ground in the rest pose: the ankle is 0.08 m up.
        s.push_back({foot, boxSolid({-0.045, -0.08, -0.06}, {0.045, 0.01, 0.17}, kEdge), kBoots});
    }
    return s;
}

glm::vec4 packQuat(const glm::dquat& q) {
    return glm::vec4(static_cast<float>(q.x), static_cast<float>(q.y), static_cast<float>(q.z),
                     static_cast<float>(q.w));
}

/// Keys of one rotation, sign-flipped as needed so consecutive keys lie in one hemisphere.
AnimationChannel rotationChannel(int node, const std::vector<float>& times,
                                 const std::vector<glm::dquat>& rotations) {
    AnimationChannel c;
    c.node = node;
    c.path = AnimationChannel::Path::kRotation;
    c.times = times;
    glm::dquat previous(1.0, 0.0, 0.0, 0.0);
    for (std::size_t k = 0; k < rotations.size(); ++k) {
        glm::dquat q = glm::normalize(rotations[k]);
        if (k > 0 && glm::dot(q, previous) < 0.0) q = -q;
        c.values.push_back(packQuat(q));
        previous = q;
    }
    return c;
}

AnimationChannel translationChannel(int node, const std::vector<float>& times,
                                    const std::vector<glm::dvec3>& values) {
    AnimationChannel c;
    c.node = node;
    c.path = AnimationChannel::Path::kTranslation;
    c.times = times;
    for (const glm::dvec3& v : values)
        c.values.push_back(glm::vec4(glm::vec3(v), 0.0f));
    return c;
}

std::vector<float> keyTimes(int keys, double duration) {
    std::vector<float> t;
    for (int k = 0; k <= keys; ++k)
        t.push_back(static_cast<float>(duration * k / keys));
    return t;
}

}  // namespace

int addWalker(SceneBuilder& b, int parent, const glm::dvec3& centre, double radius) {
    CourtyardScene& scene = b.scene();
    // Rest pose: standing at the start of the lap (angle 0: +Z of the centre), facing +X.
    int node[kJointCount];
    for (int j = 0; j < kJointCount; ++j) {
        SceneNode n;
        n.name = kJoints[j].name;
        n.translation = kJoints[j].translation;
        n.rotation = restRotation(j);
        if (j == kRoot) {
            n.translation = centre + glm::dvec3(0.0, 0.0, radius);
            n.rotation = yaw(90.0);
        }
        node[j] = addNode(scene, n, j == kRoot ? parent : node[kJoints[j].parent]);
    }
    const std::vector<glm::dmat4> world = worldMatrices(scene);

    RenderMesh mesh;
    mesh.name = "walker";
    std::size_t part = 0;
    for (const Segment& s : segments()) {
        const Solid placed = transformed(s.solid, world[node[s.joint]]);
        RenderMesh piece =
            makeRenderMesh("walker", placed, s.color, 0.04, b.seedFor(0x3A1C + part));
        piece.joints.assign(piece.positions.size(), glm::u8vec4(s.joint, 0, 0, 0));
        piece.weights.assign(piece.positions.size(), glm::vec4(1.0f, 0.0f, 0.0f, 0.0f));
        appendMesh(mesh, piece);
        ++part;
    }
    SceneSkin skin;
    skin.name = "walker_skin";
    skin.skeleton = node[kRoot];
    for (int j = 0; j < kJointCount; ++j) {
        skin.joints.push_back(node[j]);
        skin.inverseBindMatrices.push_back(glm::inverse(world[node[j]]));
    }
    scene.skins.push_back(skin);
    SceneNode meshNode;
    meshNode.name = "walker";
    meshNode.mesh = b.mesh(std::move(mesh));
    meshNode.skin = static_cast<int>(scene.skins.size()) - 1;
    const int meshNodeId = addNode(scene, meshNode, -1);

    // A lap of whole gait cycles (two steps each, about 0.7 m a step).
    const double lap = 2.0 * kPi * radius;
    const int cycles = static_cast<int>(std::lround(lap / 1.4));
    SceneAnimation walk;
    walk.name = "walk";
    const std::vector<float> lapTimes = keyTimes(96, kWalkLapSeconds);
    std::vector<glm::dvec3> where;
    std::vector<glm::dquat> heading;
    for (int k = 0; k <= 96; ++k) {
        const double theta = 2.0 * kPi * k / 96;
        where.push_back(centre + radius * glm::dvec3(std::sin(theta), 0.0, std::cos(theta)));
        heading.push_back(yaw(glm::degrees(theta) + 90.0));
    }
    walk.channels.push_back(translationChannel(node[kRoot], lapTimes, where));
    walk.channels.push_back(rotationChannel(node[kRoot], lapTimes, heading));

    const int gaitKeys = 8 * cycles;
    const std::vector<float> gaitTimes = keyTimes(gaitKeys, kWalkLapSeconds);
    std::vector<glm::dvec3> hips;
    std::vector<glm::dquat> thighL, thighR, shinL, shinR, footL, footR, armL, armR, foreL, foreR;
    const glm::dvec3 x(1.0, 0.0, 0.0), z(0.0, 0.0, 1.0);
    for (int k = 0; k <= gaitKeys; ++k) {
        // Exact phase per key (not from the float time), so the last key equals the first.
        const double phase = 2.0 * kPi * k / 8.0;
        const double s = std::sin(phase), c = std::cos(phase);
        // Hips dip 4 cm at the longest stride, where a straight 18-degree leg is shortest.
        hips.push_back({0.0, 0.95 - 0.04 * 0.5 * (1.0 - std::cos(2.0 * phase)), 0.0});
        // About +X, negative swings the foot forward (+Z).
        const double hipL = -18.0 * s, hipR = 18.0 * s;
        // The knee bends in the swing (the thigh moving forward), most at mid-swing.
        const double swingL = std::max(0.0, c), swingR = std::max(0.0, -c);
        const double kneeL = 4.0 + 40.0 * swingL * swingL, kneeR = 4.0 + 40.0 * swingR * swingR;
        thighL.push_back(about(x, hipL));
        thighR.push_back(about(x, hipR));
        shinL.push_back(about(x, kneeL));
        shinR.push_back(about(x, kneeR));
        // The ankle undoes hip and knee: soles stay level, flat on the paving in the stance.
        footL.push_back(about(x, -(hipL + kneeL)));
        footR.push_back(about(x, -(hipR + kneeR)));
        // Arms swing against the legs; elbows bend more as the arm comes forward.
        armL.push_back(about(z, kArmSpreadDegrees) * about(x, 15.0 * s));
        armR.push_back(about(z, -kArmSpreadDegrees) * about(x, -15.0 * s));
        foreL.push_back(about(x, -(12.0 + 12.0 * std::max(0.0, -s))));
        foreR.push_back(about(x, -(12.0 + 12.0 * std::max(0.0, s))));
    }
    walk.channels.push_back(translationChannel(node[kHips], gaitTimes, hips));
    walk.channels.push_back(rotationChannel(node[kThighL], gaitTimes, thighL));
    walk.channels.push_back(rotationChannel(node[kThighR], gaitTimes, thighR));
    walk.channels.push_back(rotationChannel(node[kShinL], gaitTimes, shinL));
    walk.channels.push_back(rotationChannel(node[kShinR], gaitTimes, shinR));
    walk.channels.push_back(rotationChannel(node[kFootL], gaitTimes, footL));
    walk.channels.push_back(rotationChannel(node[kFootR], gaitTimes, footR));
    walk.channels.push_back(rotationChannel(node[kUpperArmL], gaitTimes, armL));
    walk.channels.push_back(rotationChannel(node[kUpperArmR], gaitTimes, armR));
    walk.channels.push_back(rotationChannel(node[kForearmL], gaitTimes, foreL));
    walk.channels.push_back(rotationChannel(node[kForearmR], gaitTimes, foreR));
    scene.animations.push_back(std::move(walk));
    return meshNodeId;
}

}  // namespace gnomon::courtyard
