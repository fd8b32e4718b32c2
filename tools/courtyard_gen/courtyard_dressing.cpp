#include "courtyard_dressing.h"

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "lathe_solid.h"
#include "lattice_solid.h"
#include "materials.h"
#include "open_mesh.h"

namespace gnomon::courtyard {
namespace {

constexpr double kEdge = 0.4;
constexpr double kPi = std::numbers::pi;

constexpr glm::vec3 kIron{0.07f, 0.07f, 0.08f};
constexpr glm::vec3 kGold{0.60f, 0.44f, 0.10f};
constexpr glm::vec3 kSignWood{0.23f, 0.13f, 0.06f};
constexpr glm::vec3 kSignPaint{0.08f, 0.20f, 0.12f};
constexpr glm::vec3 kCopper{0.20f, 0.33f, 0.27f};  // verdigris

/// A closed triangular prism: the triangle (a, b, c) in a plane x = const, extruded over
/// x in [-halfThickness, halfThickness].
Solid prismSolid(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c,
                 double halfThickness) {
    Solid s;
    const glm::dvec2 corner[3] = {a, b, c};
    for (const double x : {-halfThickness, halfThickness}) {
        for (const glm::dvec2& p : corner)
            s.addPoint({x, p.x, p.y});  // (y, z) in the plane
    }
    s.addTriangle(0, 2, 1);
    s.addTriangle(3, 4, 5);
    for (std::uint32_t i = 0; i < 3; ++i) {
        const std::uint32_t j = (i + 1) % 3;
        s.addQuad(i, j, j + 3, i + 3);
    }
    orientOutward(s);
    return s;
}

glm::vec4 quatValue(double degrees, const glm::dvec3& axis) {
    const glm::dquat q = glm::angleAxis(glm::radians(degrees), axis);
    return glm::vec4(glm::dvec4(q.x, q.y, q.z, q.w));
}

/// A looping rotation channel: `keys` + 1 keys over `seconds`, angle(phase) with phase in
/// [0, 2 pi] (the last key is the first again).
AnimationChannel swingChannel(int node, const glm::dvec3& axis, double seconds, int keys,
                              double (*angle)(double)) {
    AnimationChannel c;
    c.node = node;
    c.path = AnimationChannel::Path::kRotation;
    for (int k = 0; k <= keys; ++k) {
        const double phase = 2.0 * kPi * k / keys;
        c.times.push_back(static_cast<float>(seconds * k / keys));
        c.values.push_back(quatValue(angle(phase), axis));
    }
    return c;
}

struct BannerSite {
    glm::dvec3 wallFace;  ///< where the banner's centre line meets the wall, y = 0
    double yawDegrees;    ///< turns local +Z (out of the wall) into the courtyard
    glm::vec3 cloth;
};

}  // namespace

void addBanners(SceneBuilder& b, int root) {
    const int group = b.node("banners", root, {0.0, 0.0, 0.0});
    // Pole on two brackets 0.22 m out from the wall; cloth 1.1 m wide hangs from 5.27 m down
    // to a swallowtail at 2.6-2.95 m, rippling a few centimetres off the wall.
    Solid hardware = boxSolid({-0.52, 5.25, -0.1}, {-0.47, 5.35, 0.26}, kEdge);
    hardware.append(boxSolid({0.47, 5.25, -0.1}, {0.52, 5.35, 0.26}, kEdge));
    const glm::dmat4 lying = glm::translate(glm::dmat4(1.0), {0.0, 5.3, 0.22}) *
                             glm::rotate(glm::dmat4(1.0), glm::radians(90.0), {0.0, 0.0, 1.0});
    hardware.append(transformed(cylinderSolid(0.03, -0.68, 0.68, kEdge, 8), lying));
    const Solid finials = [&] {
        Solid f = transformed(sphereSolid(0.05, kEdge, 8),
                              glm::translate(glm::dmat4(1.0), {-0.7, 5.3, 0.22}));
        f.append(transformed(sphereSolid(0.05, kEdge, 8),
                             glm::translate(glm::dmat4(1.0), {0.7, 5.3, 0.22})));
        return f;
    }();
    const int hardwareMesh = b.mesh("banner_pole", hardware, kIron);
    const int finialMesh = b.mesh("banner_finials", finials, kGold);

    const BannerSite sites[] = {
        {{-5.5, 0.0, 19.0}, 180.0, {0.45f, 0.04f, 0.04f}},
        {{5.5, 0.0, 19.0}, 180.0, {0.05f, 0.09f, 0.35f}},
        {{19.0, 0.0, -5.5}, -90.0, {0.45f, 0.04f, 0.04f}},
        {{19.0, 0.0, 5.5}, -90.0, {0.05f, 0.09f, 0.35f}},
        {{-19.0, 0.0, 7.5}, 90.0, {0.05f, 0.09f, 0.35f}},
        {{-19.0, 0.0, 11.0}, 90.0, {0.45f, 0.04f, 0.04f}},
    };
    int index = 0;
    for (const BannerSite& site : sites) {
        const std::string name = "banner_" + std::to_string(index);
        const double ripple = 0.9 * index;
        RenderMesh cloth = openMesh(name + "_cloth", kMaterialCloth);
        const glm::vec3 main = site.cloth;
        appendGrid(
            cloth, 10, 20,
            [&](double u, double v) {
                const double s = 2.0 * u - 1.0;
                const double bottom = 2.6 + 0.35 * (1.0 - std::abs(s));  // swallowtail
                const double y = bottom + v * (5.27 - bottom);
                const double hang = 1.0 - v;  // free at the bottom, held at the pole
                const double z = 0.22 + 0.045 * hang * std::sin(3.0 * kPi * v + ripple) +
                                 0.02 * hang * std::sin(2.0 * kPi * u + ripple);
                return glm::dvec3(0.55 * s, y, z);
            },
            [&](double u, double v) {
                // Gold trim along the top and a gold stripe down the middle; the rest the
                // banner's colour.
                const bool trim = v > 0.92;
                const bool stripe = std::abs(u - 0.5) < 0.11 && v > 0.3 && v < 0.8;
                return trim || stripe ? kGold : main;
            });
        const int at = b.node(name, group, site.wallFace, site.yawDegrees);
        b.node(name + "_pole", at, {0.0, 0.0, 0.0}, 0.0, hardwareMesh);
        b.node(name + "_finials", at, {0.0, 0.0, 0.0}, 0.0, finialMesh);
        b.node(name + "_cloth", at, {0.0, 0.0, 0.0}, 0.0, b.mesh(std::move(cloth)));
        ++index;
    }
}

void addHangingSign(SceneBuilder& b, int root) {
    // On the south wall's inner face, turned so local +Z points into the courtyard.
    const int sign = b.node("sign", root, {12.5, 0.0, 19.0}, 180.0);
    Solid bracket = boxSolid({-0.08, 3.35, -0.05}, {0.08, 3.85, 0.04}, kEdge);
    bracket.append(boxSolid({-0.03, 3.62, -0.02}, {0.03, 3.68, 1.08}, kEdge));
    b.node("sign_bracket", sign, {0.0, 0.0, 0.0}, 0.0, b.mesh("sign_bracket", bracket, kIron));
    // The board hangs in the plane of the arm (seen by people walking along the wall) from
    // two links, and swings about the arm.
    const int hinge = b.node("sign_hinge", sign, {0.0, 3.62, 0.62});
    Solid links = boxSolid({-0.012, -0.16, -0.32}, {0.012, 0.03, -0.29}, kEdge);
    links.append(boxSolid({-0.012, -0.16, 0.29}, {0.012, 0.03, 0.32}, kEdge));
    b.node("sign_links", hinge, {0.0, 0.0, 0.0}, 0.0, b.mesh("sign_links", links, kIron));
    b.node("sign_board", hinge, {0.0, 0.0, 0.0}, 0.0,
           b.mesh("sign_board", boxSolid({-0.025, -0.64, -0.42}, {0.025, -0.14, 0.42}, kEdge),
                  kSignWood));
    // A painted panel standing 1 cm proud of both faces.
    b.node("sign_panel", hinge, {0.0, 0.0, 0.0}, 0.0,
           b.mesh("sign_panel", boxSolid({-0.035, -0.57, -0.33}, {0.035, -0.21, 0.33}, kEdge),
                  kSignPaint));
    SceneAnimation swing;
    swing.name = "sign_swing";
    swing.channels.push_back(swingChannel(hinge, {0.0, 0.0, 1.0}, 3.2, 32, [](double p) {
        return 9.0 * std::sin(p) + 2.5 * std::sin(2.0 * p + 0.7);
    }));
    b.scene().animations.push_back(std::move(swing));
}

void addWeatherVane(SceneBuilder& b, int root) {
    // On the arcade roof (its top is at y = 5.75 between z = -19.3 and -14.55).
    const int vane = b.node("weather_vane", root, {0.0, 5.75, -17.0});
    Solid fixed = cylinderSolid(0.04, -0.05, 1.75, kEdge, 8);
    fixed.append(boxSolid({-0.45, 1.17, -0.015}, {0.45, 1.2, 0.015}, kEdge));
    fixed.append(boxSolid({-0.015, 1.21, -0.45}, {0.015, 1.24, 0.45}, kEdge));
    for (const glm::dvec3& end : {glm::dvec3(0.48, 1.185, 0.0), glm::dvec3(-0.48, 1.185, 0.0),
                                  glm::dvec3(0.0, 1.225, 0.48), glm::dvec3(0.0, 1.225, -0.48)}) {
        fixed.append(
            transformed(sphereSolid(0.04, kEdge, 8), glm::translate(glm::dmat4(1.0), end)));
    }
    fixed.append(transformed(sphereSolid(0.06, kEdge, 8),
                             glm::translate(glm::dmat4(1.0), {0.0, 1.78, 0.0})));
    b.node("weather_vane_post", vane, {0.0, 0.0, 0.0}, 0.0,
           b.mesh("weather_vane_post", fixed, kCopper));
    const int rotor = b.node("weather_vane_arrow", vane, {0.0, 1.45, 0.0});
    Solid arrow = cylinderSolid(0.06, -0.06, 0.06, kEdge, 8);  // hub round the post
    arrow.append(boxSolid({-0.015, -0.015, -0.6}, {0.015, 0.015, 0.62}, kEdge));
    arrow.append(prismSolid({0.0, 0.86}, {-0.13, 0.58}, {0.13, 0.58}, 0.012));
    arrow.append(boxSolid({-0.01, -0.17, -0.66}, {0.01, 0.17, -0.36}, kEdge));  // tail fin
    b.node("weather_vane_arrow_mesh", rotor, {0.0, 0.0, 0.0}, 0.0,
           b.mesh("weather_vane_arrow", arrow, kCopper));
    SceneAnimation turn;
    turn.name = "weather_vane";
    turn.channels.push_back(swingChannel(rotor, {0.0, 1.0, 0.0}, 20.0, 80, [](double p) {
        return 70.0 * std::sin(p) + 25.0 * std::sin(3.0 * p + 1.1) + 10.0 * std::sin(7.0 * p + 0.4);
    }));
    b.scene().animations.push_back(std::move(turn));
}

void addTorchHolders(SceneBuilder& b, int root) {
    // Local +Z out of the wall; the cup's centre `reach` out, its rim 0.25 m below the light.
    LatheProfile cup;
    cup.points = {{0.0, -0.05}, {0.05, -0.05}, {0.12, 0.17}, {0.1, 0.17}, {0.0, 0.1}};
    const int cupMesh = b.mesh("torch_cup", latheSolid(cup, kEdge, 12), kIron);
    const int stickMesh =
        b.mesh("torch_stick", cylinderSolid(0.03, 0.0, 0.3, kEdge, 8), {0.18f, 0.10f, 0.05f});
    struct Site {
        const char* name;
        glm::dvec3 wallFace;
        double yawDegrees;
        double reach;
    };
    const Site sites[] = {{"torch_gate", {3.2, 0.0, 19.0}, 180.0, 0.6},
                          {"torch_arcade", {-7.5, 0.0, -19.0}, 0.0, 0.7}};
    for (const Site& s : sites) {
        const std::string name = s.name;
        Solid holder = boxSolid({-0.07, 2.55, -0.05}, {0.07, 2.95, 0.03}, kEdge);
        holder.append(boxSolid({-0.02, 2.7, -0.02}, {0.02, 2.76, s.reach}, kEdge));
        const int at = b.node(name, root, s.wallFace, s.yawDegrees);
        b.node(name + "_bracket", at, {0.0, 0.0, 0.0}, 0.0,
               b.mesh(name + "_bracket", holder, kIron));
        b.node(name + "_cup", at, {0.0, 2.78, s.reach}, 0.0, cupMesh);
        b.node(name + "_stick", at, {0.0, 2.78, s.reach}, 0.0, stickMesh);
    }
}

}  // namespace gnomon::courtyard
