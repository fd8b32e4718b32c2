#include "gl_raster.h"

#include <algorithm>

#include <glm/geometric.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "gl_api.h"
#include "gl_extra.h"
#include "osmesa_context.h"

namespace gnomon::example {
namespace {

using engine::OsmesaContext;

// Vertex layout: position, flat geometric normal, uv, shading normal, albedo (14 floats).
constexpr GLsizei kVertexFloats = 14;

// Both passes compute gl_Position alike and declare it invariant, so the shading pass's depths
// equal the surface pass's and GL_LEQUAL keeps exactly the surface pass's fragments.
constexpr const char* kSurfaceVertex = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 geometricNormal;
layout(location = 2) in vec2 uv;
uniform mat4 viewProjection;
invariant gl_Position;
flat out vec3 normal;
out vec2 texcoord;
void main() {
    normal = geometricNormal;
    texcoord = uv;
    gl_Position = viewProjection * vec4(position, 1.0);
}
)";

// The alpha test of gnomon/triangle_input.h: texel (floor(u w) mod w, floor(v h) mod h), solid
// where alpha >= cutoff * 255.
constexpr const char* kAlphaTest = R"(
uniform int alphaTested;
uniform sampler2D alphaMask;
uniform float cutoff;
bool cutOut(vec2 uv) {
    if (alphaTested == 0) return false;
    ivec2 size = textureSize(alphaMask, 0);
    ivec2 t = ivec2(floor(uv * vec2(size)));
    t = ((t % size) + size) % size;
    return round(texelFetch(alphaMask, t, 0).r * 255.0) < cutoff * 255.0;
}
)";

constexpr const char* kSurfaceFragment = R"(
flat in vec3 normal;
in vec2 texcoord;
uniform uint firstTriangle;
layout(location = 0) out vec4 outNormal;
layout(location = 1) out uint outTriangle;
void main() {
    if (cutOut(texcoord)) discard;
    outNormal = vec4(normal, 0.0);
    outTriangle = firstTriangle + uint(gl_PrimitiveID);
}
)";

constexpr const char* kShadeVertex = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 geometricNormal;
layout(location = 2) in vec2 uv;
layout(location = 3) in vec3 shadingNormal;
layout(location = 4) in vec3 albedo;
uniform mat4 viewProjection;
invariant gl_Position;
flat out vec3 normal;
out vec2 texcoord;
out vec3 worldPosition;
out vec3 smoothNormal;
out vec3 color;
void main() {
    normal = geometricNormal;
    texcoord = uv;
    worldPosition = position;
    smoothNormal = shadingNormal;
    color = albedo;
    gl_Position = viewProjection * vec4(position, 1.0);
}
)";

// The module's shading (shadows/src/shade/shade_tile.cpp) with the masks in place of its own
// shadow rays: the shading normal turned to the side the eye sees, diffuse N.L per lit light.
constexpr const char* kShadeFragment = R"(
flat in vec3 normal;
in vec2 texcoord;
in vec3 worldPosition;
in vec3 smoothNormal;
in vec3 color;
uniform vec3 eye;
uniform int lightCount;
uniform vec3 lightPosition[8];
uniform vec3 lightDirection[8];
uniform vec3 lightColor[8];
uniform int lightDirectional[8];
uniform sampler2DArray masks;
uniform float ambient;
uniform float toneScale;
out vec4 outColor;
float srgb(float c) {
    c = clamp(c, 0.0, 1.0);
    return c <= 0.0031308 ? 12.92 * c : 1.055 * pow(c, 1.0 / 2.4) - 0.055;
}
void main() {
    if (cutOut(texcoord)) discard;
    vec3 g = normalize(normal);
    if (dot(g, eye - worldPosition) < 0.0) g = -g;
    vec3 n = g;
    if (length(smoothNormal) > 0.0) {
        n = normalize(smoothNormal);
        if (dot(n, g) < 0.0) n = -n;
    }
    vec3 irradiance = vec3(ambient);
    for (int l = 0; l < lightCount; ++l) {
        if (texelFetch(masks, ivec3(ivec2(gl_FragCoord.xy), l), 0).r < 0.5) continue;
        vec3 toLight = lightDirectional[l] != 0 ? -normalize(lightDirection[l])
                                                : normalize(lightPosition[l] - worldPosition);
        irradiance += lightColor[l] * max(0.0, dot(n, toLight));
    }
    vec3 c = color * irradiance * toneScale;
    outColor = vec4(srgb(c.r), srgb(c.g), srgb(c.b), 1.0);
}
)";

std::string firstLine(std::string text) {
    const std::size_t end = text.find('\n');
    if (end != std::string::npos) text.resize(end);
    return text;
}

GLuint compile(GLenum stage, const std::string& source, const char* name, std::string& error) {
    const GLuint shader = glCreateShader(stage);
    const char* text = source.c_str();
    glShaderSource(shader, 1, &text, nullptr);
    glCompileShader(shader);
    GLint ok = GL_FALSE;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (ok != GL_TRUE) {
        std::string log(1024, '\0');
        GLsizei length = 0;
        glGetShaderInfoLog(shader, GLsizei(log.size()), &length, log.data());
        log.resize(std::size_t(length));
        error = std::string(name) + " does not compile: " + firstLine(log);
    }
    return shader;
}

GLuint link(const std::string& vertex, const std::string& fragment, const char* name,
            std::string& error) {
    const GLuint vs = compile(GL_VERTEX_SHADER, vertex, name, error);
    const GLuint fs = compile(GL_FRAGMENT_SHADER, fragment, name, error);
    const GLuint program = glCreateProgram();
    glAttachShader(program, vs);
    glAttachShader(program, fs);
    glLinkProgram(program);
    glDetachShader(program, vs);
    glDetachShader(program, fs);
    glDeleteShader(vs);
    glDeleteShader(fs);
    GLint ok = GL_FALSE;
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    if (ok != GL_TRUE && error.empty()) {
        std::string log(1024, '\0');
        GLsizei length = 0;
        glGetProgramInfoLog(program, GLsizei(log.size()), &length, log.data());
        log.resize(std::size_t(length));
        error = std::string(name) + " does not link: " + firstLine(log);
    }
    return program;
}

GLuint texture2D(GLint internalFormat, GLsizei w, GLsizei h, GLenum format, GLenum type,
                 const void* pixels) {
    GLuint t = 0;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, internalFormat, w, h, 0, format, type, pixels);
    return t;
}

// Rows of an RGBA8 image, bottom first, into top first.
void flipRows(std::vector<std::uint8_t>& rgba, std::uint32_t width, std::uint32_t height) {
    const std::size_t row = std::size_t(width) * 4;
    for (std::uint32_t y = 0; y < height / 2; ++y)
        std::swap_ranges(rgba.begin() + std::ptrdiff_t(y * row),
                         rgba.begin() + std::ptrdiff_t((y + 1) * row),
                         rgba.begin() + std::ptrdiff_t((height - 1 - y) * row));
}

}  // namespace

struct GlRaster::State {
    std::unique_ptr<OsmesaContext> context;
    std::uint32_t width = 0, height = 0;
    GLuint surfaceProgram = 0, shadeProgram = 0;
    GLuint vao = 0, vbo = 0;
    GLuint depth = 0, normals = 0, ids = 0, color = 0, maskArray = 0;
    GLuint surfaceFbo = 0, shadeFbo = 0;
    std::vector<GLuint> alphaTextures;
    std::vector<float> alphaCutoffs;
    // Draw groups: consecutive GL triangles sharing culling and alpha mask.
    struct Group {
        GLint firstTriangle;
        GLsizei triangles;
        int mask;  // -1: opaque
        bool cull;
    };
    std::vector<Group> groups;
    std::vector<std::uint32_t> order;  // GL triangle -> input triangle id

    void draw(GLuint program) const {
        const GLint alphaTested = glGetUniformLocation(program, "alphaTested");
        const GLint cutoff = glGetUniformLocation(program, "cutoff");
        const GLint first = glGetUniformLocation(program, "firstTriangle");
        glUniform1i(glGetUniformLocation(program, "alphaMask"), 1);
        glActiveTexture(GL_TEXTURE1);
        for (const Group& g : groups) {
            if (g.cull)
                glEnable(GL_CULL_FACE);
            else
                glDisable(GL_CULL_FACE);
            glUniform1i(alphaTested, g.mask >= 0);
            if (g.mask >= 0) {
                glBindTexture(GL_TEXTURE_2D, alphaTextures[std::size_t(g.mask)]);
                extra().Uniform1f(cutoff, alphaCutoffs[std::size_t(g.mask)]);
            }
            if (first >= 0) extra().Uniform1ui(first, GLuint(g.firstTriangle));
            glDrawArrays(GL_TRIANGLES, 3 * g.firstTriangle, 3 * g.triangles);
        }
        glDisable(GL_CULL_FACE);
        glActiveTexture(GL_TEXTURE0);
    }
};

std::unique_ptr<GlRaster> GlRaster::create(std::uint32_t width, std::uint32_t height,
                                           std::string& error) {
    std::unique_ptr<GlRaster> raster(new GlRaster());
    raster->state_ = std::make_unique<State>();
    State& s = *raster->state_;
    s.width = width;
    s.height = height;
    s.context = OsmesaContext::create(width, height, error);
    if (!s.context) return nullptr;
    error = engine::gl::loadFunctions(OsmesaContext::procAddress());
    if (error.empty()) error = loadExtraFunctions(OsmesaContext::procAddress());
    if (!error.empty()) return nullptr;
    const std::string header = "#version 330 core\n";
    s.surfaceProgram =
        link(kSurfaceVertex, header + kAlphaTest + kSurfaceFragment, "surface pass shaders", error);
    s.shadeProgram =
        link(kShadeVertex, header + kAlphaTest + kShadeFragment, "shading pass shaders", error);
    if (!error.empty()) return nullptr;

    const auto w = GLsizei(width), h = GLsizei(height);
    s.depth = texture2D(GL_DEPTH_COMPONENT32F, w, h, GL_DEPTH_COMPONENT, GL_FLOAT, nullptr);
    s.normals = texture2D(GL_RGBA32F, w, h, GL_RGBA, GL_FLOAT, nullptr);
    s.ids = texture2D(GL_R32UI, w, h, GL_RED_INTEGER, GL_UNSIGNED_INT, nullptr);
    s.color = texture2D(GL_RGBA8, w, h, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    const ExtraFunctions& x = extra();
    x.GenFramebuffers(1, &s.surfaceFbo);
    glBindFramebuffer(GL_FRAMEBUFFER, s.surfaceFbo);
    x.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, s.normals, 0);
    x.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_TEXTURE_2D, s.ids, 0);
    x.FramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, s.depth, 0);
    const GLenum surfaceBuffers[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
    x.DrawBuffers(2, surfaceBuffers);
    if (x.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
        error = "the surface pass framebuffer (RGBA32F, R32UI, DEPTH32F) is not complete";
        return nullptr;
    }
    x.GenFramebuffers(1, &s.shadeFbo);
    glBindFramebuffer(GL_FRAMEBUFFER, s.shadeFbo);
    x.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, s.color, 0);
    x.FramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, s.depth, 0);
    const GLenum shadeBuffers[] = {GL_COLOR_ATTACHMENT0};
    x.DrawBuffers(1, shadeBuffers);
    if (x.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
        error = "the shading pass framebuffer (RGBA8, DEPTH32F) is not complete";
        return nullptr;
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);

    glGenTextures(1, &s.maskArray);
    glGenVertexArrays(1, &s.vao);
    glBindVertexArray(s.vao);
    glGenBuffers(1, &s.vbo);
    glBindBuffer(GL_ARRAY_BUFFER, s.vbo);
    const GLsizei stride = kVertexFloats * sizeof(float);
    const GLint sizes[] = {3, 3, 2, 3, 3};
    std::size_t offset = 0;
    for (GLuint a = 0; a < 5; ++a) {
        glEnableVertexAttribArray(a);
        glVertexAttribPointer(a, sizes[a], GL_FLOAT, GL_FALSE, stride,
                              reinterpret_cast<const void*>(offset * sizeof(float)));
        offset += std::size_t(sizes[a]);
    }
    if (glGetError() != GL_NO_ERROR) {
        error = "OpenGL setup failed (glGetError after creating the framebuffers)";
        return nullptr;
    }
    return raster;
}

GlRaster::~GlRaster() {
    if (!state_ || !state_->context) return;
    State& s = *state_;
    const ExtraFunctions& x = extra();
    if (x.DeleteFramebuffers) {
        x.DeleteFramebuffers(1, &s.surfaceFbo);
        x.DeleteFramebuffers(1, &s.shadeFbo);
    }
    if (glDeleteTextures) {
        const GLuint textures[] = {s.depth, s.normals, s.ids, s.color, s.maskArray};
        glDeleteTextures(5, textures);
        glDeleteTextures(GLsizei(s.alphaTextures.size()), s.alphaTextures.data());
        glDeleteBuffers(1, &s.vbo);
        glDeleteVertexArrays(1, &s.vao);
        glDeleteProgram(s.surfaceProgram);
        glDeleteProgram(s.shadeProgram);
    }
}

std::string GlRaster::rendererName() const {
    return engine::gl::versionString();
}

std::string GlRaster::upload(const TriangleInput& in) {
    State& s = *state_;
    const std::size_t n = in.count;
    if (n > 0 && !in.positions) return "triangles.positions is null";
    const auto maskOf = [&](std::size_t i) -> int {
        if (!in.alphaMask || in.alphaMask[i] == kOpaque) return -1;
        return in.alphaMask[i] < in.alphaMasks.size() ? int(in.alphaMask[i]) : -1;
    };
    const auto closed = [&](std::size_t i) {
        return maskOf(i) < 0 && in.flags && (in.flags[i] & kTriangleClosed);
    };
    // Group order: closed opaque (culled), open opaque, then each alpha mask.
    const auto groupKey = [&](std::size_t i) { return closed(i) ? -2 : maskOf(i); };
    s.order.resize(n);
    for (std::size_t i = 0; i < n; ++i)
        s.order[i] = std::uint32_t(i);
    std::stable_sort(s.order.begin(), s.order.end(),
                     [&](std::uint32_t a, std::uint32_t b) { return groupKey(a) < groupKey(b); });
    s.groups.clear();
    std::vector<float> vertices(n * 3 * kVertexFloats);
    for (std::size_t k = 0; k < n; ++k) {
        const std::size_t i = s.order[k];
        const int key = groupKey(i);
        if (s.groups.empty() ||
            groupKey(s.order[std::size_t(s.groups.back().firstTriangle)]) != key)
            s.groups.push_back({GLint(k), 0, key == -2 ? -1 : key, key == -2});
        ++s.groups.back().triangles;
        const glm::vec3* v = in.positions + 3 * i;
        const glm::vec3 g = glm::cross(v[1] - v[0], v[2] - v[0]);
        for (int c = 0; c < 3; ++c) {
            float* o = vertices.data() + (3 * k + std::size_t(c)) * kVertexFloats;
            const glm::vec3 sn = in.normals ? in.normals[3 * i + std::size_t(c)] : glm::vec3(0.0f);
            const glm::vec3 albedo =
                in.colors ? in.colors[3 * i + std::size_t(c)] : glm::vec3(1.0f);
            const glm::vec2 uv = in.uvs ? in.uvs[3 * i + std::size_t(c)] : glm::vec2(0.0f);
            const float values[kVertexFloats] = {v[c].x, v[c].y,   v[c].z,   g.x,     g.y,
                                                 g.z,    uv.x,     uv.y,     sn.x,    sn.y,
                                                 sn.z,   albedo.r, albedo.g, albedo.b};
            std::copy(values, values + kVertexFloats, o);
        }
    }
    glBindBuffer(GL_ARRAY_BUFFER, s.vbo);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(vertices.size() * sizeof(float)), vertices.data(),
                 GL_STATIC_DRAW);

    glDeleteTextures(GLsizei(s.alphaTextures.size()), s.alphaTextures.data());
    s.alphaTextures.clear();
    s.alphaCutoffs.clear();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (const AlphaMask& m : in.alphaMasks) {
        s.alphaTextures.push_back(texture2D(GL_R8, GLsizei(m.width), GLsizei(m.height), GL_RED,
                                            GL_UNSIGNED_BYTE, m.alpha));
        s.alphaCutoffs.push_back(m.cutoff);
    }
    return glGetError() == GL_NO_ERROR ? "" : "uploading the triangles failed (glGetError)";
}

void GlRaster::drawSurfaces(const glm::mat4& viewProjection, SurfaceBuffers& out) {
    State& s = *state_;
    const ExtraFunctions& x = extra();
    glBindFramebuffer(GL_FRAMEBUFFER, s.surfaceFbo);
    glViewport(0, 0, GLsizei(s.width), GLsizei(s.height));
    glEnable(GL_DEPTH_TEST);
    x.DepthFunc(GL_LESS);
    x.DepthMask(GL_TRUE);
    x.CullFace(GL_BACK);
    const float zero[4] = {0.0f, 0.0f, 0.0f, 0.0f}, one = 1.0f;
    const GLuint none[4] = {kNoTriangle, 0, 0, 0};
    x.ClearBufferfv(GL_COLOR, 0, zero);
    x.ClearBufferuiv(GL_COLOR, 1, none);
    x.ClearBufferfv(GL_DEPTH, 0, &one);
    glUseProgram(s.surfaceProgram);
    glUniformMatrix4fv(glGetUniformLocation(s.surfaceProgram, "viewProjection"), 1, GL_FALSE,
                       glm::value_ptr(viewProjection));
    glBindVertexArray(s.vao);
    s.draw(s.surfaceProgram);

    const std::size_t pixels = std::size_t(s.width) * s.height;
    out.depth.resize(pixels);
    out.normals.resize(4 * pixels);
    out.ids.resize(pixels);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, GLsizei(s.width), GLsizei(s.height), GL_DEPTH_COMPONENT, GL_FLOAT,
                 out.depth.data());
    x.ReadBuffer(GL_COLOR_ATTACHMENT0);
    glReadPixels(0, 0, GLsizei(s.width), GLsizei(s.height), GL_RGBA, GL_FLOAT, out.normals.data());
    x.ReadBuffer(GL_COLOR_ATTACHMENT1);
    glReadPixels(0, 0, GLsizei(s.width), GLsizei(s.height), GL_RED_INTEGER, GL_UNSIGNED_INT,
                 out.ids.data());
    for (std::uint32_t& id : out.ids)
        if (id != kNoTriangle) id = id < s.order.size() ? s.order[id] : kNoTriangle;
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

std::string GlRaster::shade(const glm::mat4& viewProjection, const glm::vec3& eye,
                            std::span<const Light> lights, const std::uint8_t* masks, float ambient,
                            float toneScale, std::vector<std::uint8_t>& rgba) {
    State& s = *state_;
    if (lights.size() > kMaxLights)
        return "the shading pass takes at most " + std::to_string(kMaxLights) + " lights";
    const ExtraFunctions& x = extra();
    // One array layer per light; an empty light list still binds a one-layer array.
    const std::size_t pixels = std::size_t(s.width) * s.height;
    std::vector<std::uint8_t> layers(std::max<std::size_t>(1, lights.size()) * pixels, 0);
    if (masks) std::copy(masks, masks + lights.size() * pixels, layers.begin());
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D_ARRAY, s.maskArray);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    x.TexImage3D(GL_TEXTURE_2D_ARRAY, 0, GL_R8, GLsizei(s.width), GLsizei(s.height),
                 GLsizei(std::max<std::size_t>(1, lights.size())), 0, GL_RED, GL_UNSIGNED_BYTE,
                 layers.data());

    glBindFramebuffer(GL_FRAMEBUFFER, s.shadeFbo);
    glViewport(0, 0, GLsizei(s.width), GLsizei(s.height));
    // The background of the module's colour output (shade_tile.cpp), in sRGB bytes.
    const float background[4] = {26.0f / 255.0f, 30.0f / 255.0f, 40.0f / 255.0f, 1.0f};
    x.ClearBufferfv(GL_COLOR, 0, background);
    glEnable(GL_DEPTH_TEST);
    x.DepthFunc(GL_LEQUAL);
    x.DepthMask(GL_FALSE);
    const GLuint p = s.shadeProgram;
    glUseProgram(p);
    glUniformMatrix4fv(glGetUniformLocation(p, "viewProjection"), 1, GL_FALSE,
                       glm::value_ptr(viewProjection));
    x.Uniform3fv(glGetUniformLocation(p, "eye"), 1, glm::value_ptr(eye));
    glUniform1i(glGetUniformLocation(p, "lightCount"), GLint(lights.size()));
    glUniform1i(glGetUniformLocation(p, "masks"), 0);
    x.Uniform1f(glGetUniformLocation(p, "ambient"), ambient);
    x.Uniform1f(glGetUniformLocation(p, "toneScale"), toneScale);
    std::vector<float> position, direction, color;
    std::vector<GLint> directional;
    for (const Light& l : lights) {
        position.insert(position.end(), {l.position.x, l.position.y, l.position.z});
        direction.insert(direction.end(), {l.direction.x, l.direction.y, l.direction.z});
        color.insert(color.end(), {l.color.r, l.color.g, l.color.b});
        directional.push_back(l.type == LightType::kDirectional);
    }
    if (!lights.empty()) {
        const auto count = GLsizei(lights.size());
        x.Uniform3fv(glGetUniformLocation(p, "lightPosition"), count, position.data());
        x.Uniform3fv(glGetUniformLocation(p, "lightDirection"), count, direction.data());
        x.Uniform3fv(glGetUniformLocation(p, "lightColor"), count, color.data());
        x.Uniform1iv(glGetUniformLocation(p, "lightDirectional"), count, directional.data());
    }
    glBindVertexArray(s.vao);
    s.draw(p);
    x.DepthMask(GL_TRUE);

    rgba.resize(4 * pixels);
    x.ReadBuffer(GL_COLOR_ATTACHMENT0);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, GLsizei(s.width), GLsizei(s.height), GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    flipRows(rgba, s.width, s.height);
    return glGetError() == GL_NO_ERROR ? "" : "the shading pass failed (glGetError)";
}

}  // namespace gnomon::example
