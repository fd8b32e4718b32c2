#include "llvmpipe_renderer.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
// After osmesa.h (which brings GL/gl.h): the GL 3.3 entry points, exported by libOSMesa.
#include <GL/glext.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat4x4.hpp>

namespace gnomon::bench {
namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// Both vertex shaders compute gl_Position the same way and declare it invariant, so the lookup
// pass's depths equal the depth pass's and GL_LEQUAL keeps exactly the visible fragments.
constexpr const char* kDepthVertex = R"(#version 330 core
layout(location = 0) in vec3 position;
uniform mat4 viewProjection;
invariant gl_Position;
void main() { gl_Position = viewProjection * vec4(position, 1.0); }
)";

constexpr const char* kDepthFragment = R"(#version 330 core
void main() {}
)";

// The alpha-tested triangles' variants: the CONTRACT's nearest texel with wrap-around, a hole
// where its alpha is below the cutoff (discard, which also keeps them out of the depth buffer).
// One vertex shader serves the depth and the shading pass (kAlphaVertex, below).
constexpr const char* kAlphaTest = R"(
uniform usampler2D alphaMask;
uniform float cutoff255;
bool alphaHole(vec2 uv) {
    ivec2 size = textureSize(alphaMask, 0);
    ivec2 texel = ivec2(mod(floor(uv * vec2(size)), vec2(size)));
    return float(texelFetch(alphaMask, texel, 0).r) < cutoff255;
}
)";

constexpr const char* kAlphaDepthFragment = R"(
in vec2 texcoord;
void main() {
    if (alphaHole(texcoord)) discard;
}
)";

constexpr const char* kShadeVertex = R"(#version 330 core
layout(location = 0) in vec3 position;
uniform mat4 viewProjection;
out vec3 worldPosition;
invariant gl_Position;
void main() {
    worldPosition = position;
    gl_Position = viewProjection * vec4(position, 1.0);
}
)";

// Facing uses the geometric normal turned towards the eye, as Gnomon does; the shadow test
// compares the light-to-point vector's major-axis depth with the cube face's stored depth.
// Alpha carries the mask (1 lit, 0 shadowed; the clear value 128/255 marks background).
constexpr const char* kShadeFragment = R"(#version 330 core
in vec3 worldPosition;
uniform vec3 eyePosition;
uniform vec3 lightPosition;
uniform vec3 lightColor;
uniform float ambient;
uniform vec2 depthFromDistance;  // (f + n) / (f - n), 2 f n / (f - n) of the cube faces
uniform samplerCubeShadow shadowMap;
out vec4 color;
void main() {
    vec3 n = normalize(cross(dFdx(worldPosition), dFdy(worldPosition)));
    if (dot(n, eyePosition - worldPosition) < 0.0) n = -n;
    vec3 q = worldPosition - lightPosition;
    float lit = 0.0;
    if (dot(n, q) < 0.0) {
        vec3 a = abs(q);
        float major = max(a.x, max(a.y, a.z));
        float depth = 0.5 * (depthFromDistance.x - depthFromDistance.y / major) + 0.5;
        lit = texture(shadowMap, vec4(q, depth));
    }
    vec3 c = vec3(ambient) + lightColor * (lit * max(0.0, dot(n, normalize(-q))));
    color = vec4(c, lit);
}
)";

constexpr const char* kAlphaVertex = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec2 uv;
uniform mat4 viewProjection;
out vec3 worldPosition;
out vec2 texcoord;
invariant gl_Position;
void main() {
    worldPosition = position;
    texcoord = uv;
    gl_Position = viewProjection * vec4(position, 1.0);
}
)";

GLuint compile(GLenum type, const char* source, std::string& error) {
    const GLuint shader = glCreateShader(type);
    glShaderSource(shader, 1, &source, nullptr);
    glCompileShader(shader);
    GLint ok = 0;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[1024] = {};
        glGetShaderInfoLog(shader, sizeof log, nullptr, log);
        error = std::string("llvmpipe: shader compile failed: ") + log;
    }
    return shader;
}

GLuint link(const char* vertex, const char* fragment, std::string& error) {
    const GLuint program = glCreateProgram();
    const GLuint vs = compile(GL_VERTEX_SHADER, vertex, error);
    const GLuint fs = compile(GL_FRAGMENT_SHADER, fragment, error);
    glAttachShader(program, vs);
    glAttachShader(program, fs);
    glLinkProgram(program);
    glDeleteShader(vs);
    glDeleteShader(fs);
    GLint ok = 0;
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok && error.empty()) {
        char log[1024] = {};
        glGetProgramInfoLog(program, sizeof log, nullptr, log);
        error = std::string("llvmpipe: program link failed: ") + log;
    }
    return program;
}

// Near and far planes that hold the whole scene seen from `from`: far just past the farthest
// bounds corner, near a ten-thousandth of it (24-bit depth keeps that ratio well resolved).
glm::vec2 depthRange(const glm::vec3& from, const glm::vec3& lo, const glm::vec3& hi) {
    float far = 0.0f;
    for (int i = 0; i < 8; ++i) {
        const glm::vec3 corner((i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z);
        far = std::max(far, glm::length(corner - from));
    }
    far = std::max(far * 1.01f, 1e-3f);
    return {far * 1e-4f, far};
}

}  // namespace

struct LlvmpipeRenderer::Gl {
    OSMesaContext context = nullptr;
    std::array<std::uint8_t, 4> defaultBuffer{};  // OSMesa needs one; all work goes to FBOs
    RasterScene scene;
    GLuint vao = 0, vbo = 0, uvVbo = 0;
    GLuint depthProgram = 0, shadeProgram = 0, alphaDepthProgram = 0, alphaShadeProgram = 0;
    // Uniform locations read on the frame path, looked up once after linking.
    GLint depthViewProjection = -1, alphaDepthViewProjection = -1;
    GLint alphaDepthCutoff = -1, alphaShadeCutoff = -1;
    std::vector<GLuint> maskTextures;  // one GL_R8UI texture per alpha mask
    GLuint depthRenderbuffer = 0, colorRenderbuffer = 0, depthFbo = 0, shadeFbo = 0;
    GLuint cubeTexture = 0;
    std::array<GLuint, 6> faceFbos{};
    glm::mat4 viewProjection{1.0f};
    std::array<glm::mat4, 6> faceViewProjection{};
    glm::vec2 faceDepth{0.0f};
    bool haveScene = false;

    // The scene with `program` bound (closed triangles culled on `closedCull`), its
    // alpha-tested triangles with `alphaProgram` (its cutoff uniform at `cutoff`), one draw per
    // mask.
    void drawTriangles(GLenum closedCull, GLuint program, GLuint alphaProgram, GLint cutoff) const {
        std::uint64_t alphaTotal = 0;
        for (std::uint64_t n : scene.alphaTriangles)
            alphaTotal += n;
        const auto closedVertices = GLsizei(3 * scene.closedTriangles);
        const auto opaqueVertices = GLsizei(scene.positions.size() - 3 * alphaTotal);
        if (closedVertices > 0) {
            glEnable(GL_CULL_FACE);
            glCullFace(closedCull);
            glDrawArrays(GL_TRIANGLES, 0, closedVertices);
        }
        glDisable(GL_CULL_FACE);
        if (opaqueVertices > closedVertices)
            glDrawArrays(GL_TRIANGLES, closedVertices, opaqueVertices - closedVertices);
        if (alphaTotal == 0) return;
        glUseProgram(alphaProgram);
        glActiveTexture(GL_TEXTURE1);
        GLint first = opaqueVertices;
        for (std::size_t m = 0; m < scene.alphaTriangles.size(); ++m) {
            const auto count = GLsizei(3 * scene.alphaTriangles[m]);
            if (count == 0) continue;
            glBindTexture(GL_TEXTURE_2D, maskTextures[m]);
            glUniform1f(cutoff, scene.maskCutoff[m] * 255.0f);
            glDrawArrays(GL_TRIANGLES, first, count);
            first += count;
        }
        glActiveTexture(GL_TEXTURE0);
        glUseProgram(program);
    }
    // viewProjection of the depth program and its alpha-tested variant.
    void setDepthViewProjection(const glm::mat4& m) const {
        glUseProgram(alphaDepthProgram);
        glUniformMatrix4fv(alphaDepthViewProjection, 1, GL_FALSE, glm::value_ptr(m));
        glUseProgram(depthProgram);
        glUniformMatrix4fv(depthViewProjection, 1, GL_FALSE, glm::value_ptr(m));
    }
    void release() {
        if (!context) return;
        glDeleteFramebuffers(1, &depthFbo);
        glDeleteFramebuffers(1, &shadeFbo);
        glDeleteFramebuffers(6, faceFbos.data());
        glDeleteRenderbuffers(1, &depthRenderbuffer);
        glDeleteRenderbuffers(1, &colorRenderbuffer);
        glDeleteTextures(1, &cubeTexture);
        if (!maskTextures.empty())
            glDeleteTextures(GLsizei(maskTextures.size()), maskTextures.data());
        maskTextures.clear();
        depthFbo = shadeFbo = depthRenderbuffer = colorRenderbuffer = cubeTexture = 0;
        faceFbos.fill(0);
    }
};

LlvmpipeRenderer::LlvmpipeRenderer() : gl_(std::make_unique<Gl>()) {}

LlvmpipeRenderer::~LlvmpipeRenderer() {
    if (gl_->context) {
        gl_->release();
        OSMesaDestroyContext(gl_->context);
    }
}

bool LlvmpipeRenderer::createContext(std::string& error) {
    const int attributes[] = {OSMESA_FORMAT,
                              OSMESA_RGBA,
                              OSMESA_DEPTH_BITS,
                              0,
                              OSMESA_STENCIL_BITS,
                              0,
                              OSMESA_ACCUM_BITS,
                              0,
                              OSMESA_PROFILE,
                              OSMESA_CORE_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION,
                              3,
                              OSMESA_CONTEXT_MINOR_VERSION,
                              3,
                              0};
    gl_->context = OSMesaCreateContextAttribs(attributes, nullptr);
    if (!gl_->context) {
        error = "llvmpipe: OSMesaCreateContextAttribs failed (no OpenGL 3.3 core context)";
        return false;
    }
    if (!OSMesaMakeCurrent(gl_->context, gl_->defaultBuffer.data(), GL_UNSIGNED_BYTE, 1, 1)) {
        error = "llvmpipe: OSMesaMakeCurrent failed";
        return false;
    }
    gl_->depthProgram = link(kDepthVertex, kDepthFragment, error);
    gl_->shadeProgram = link(kShadeVertex, kShadeFragment, error);
    const std::string version = "#version 330 core\n";
    const std::string alphaDepth = version + kAlphaTest + kAlphaDepthFragment;
    std::string alphaShade = kShadeFragment;
    const std::string mainStart = "void main() {";
    alphaShade.replace(alphaShade.find(mainStart), mainStart.size(),
                       std::string(kAlphaTest) + "in vec2 texcoord;\n" + mainStart +
                           "\n    if (alphaHole(texcoord)) discard;");
    gl_->alphaDepthProgram = link(kAlphaVertex, alphaDepth.c_str(), error);
    gl_->alphaShadeProgram = link(kAlphaVertex, alphaShade.c_str(), error);
    if (!error.empty()) return false;
    for (GLuint p : {gl_->alphaDepthProgram, gl_->alphaShadeProgram}) {
        glUseProgram(p);
        glUniform1i(glGetUniformLocation(p, "alphaMask"), 1);  // texture unit 1
    }
    gl_->depthViewProjection = glGetUniformLocation(gl_->depthProgram, "viewProjection");
    gl_->alphaDepthViewProjection = glGetUniformLocation(gl_->alphaDepthProgram, "viewProjection");
    gl_->alphaDepthCutoff = glGetUniformLocation(gl_->alphaDepthProgram, "cutoff255");
    gl_->alphaShadeCutoff = glGetUniformLocation(gl_->alphaShadeProgram, "cutoff255");
    glUseProgram(0);
    glGenVertexArrays(1, &gl_->vao);
    glBindVertexArray(gl_->vao);
    glGenBuffers(1, &gl_->vbo);
    glBindBuffer(GL_ARRAY_BUFFER, gl_->vbo);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(glm::vec3), nullptr);
    glGenBuffers(1, &gl_->uvVbo);
    glBindBuffer(GL_ARRAY_BUFFER, gl_->uvVbo);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, sizeof(glm::vec2), nullptr);
    glBindBuffer(GL_ARRAY_BUFFER, gl_->vbo);
    // One flushed clear, so the rasteriser pool exists before anyone counts its threads.
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    return true;
}

std::string LlvmpipeRenderer::rendererName() const {
    const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    return std::string(renderer ? renderer : "?") + ", OpenGL " + (version ? version : "?");
}

bool LlvmpipeRenderer::setScene(RasterScene scene, std::string& error) {
    Gl& g = *gl_;
    g.release();
    g.scene = std::move(scene);
    const gnomon::Camera& cam = g.scene.camera;
    const auto w = GLsizei(cam.width), h = GLsizei(cam.height);
    const auto s = GLsizei(g.scene.shadowMapSize);

    // The view: the same pinhole camera (GL rasterises at pixel centres, rows bottom-up).
    const glm::vec2 eyeRange = depthRange(cam.eye, g.scene.boundsMin, g.scene.boundsMax);
    const glm::mat4 projection =
        glm::perspective(glm::radians(cam.fovYDegrees), float(cam.width) / float(cam.height),
                         eyeRange.x, eyeRange.y);
    g.viewProjection = projection * glm::lookAt(cam.eye, cam.target, cam.up);

    // The light's cube: the GL cube-map face order and orientations (+X, -X, +Y, -Y, +Z, -Z).
    const glm::vec2 lightRange =
        depthRange(g.scene.lightPosition, g.scene.boundsMin, g.scene.boundsMax);
    const float n = lightRange.x, f = lightRange.y;
    const glm::mat4 faceProjection = glm::perspective(glm::radians(90.0f), 1.0f, n, f);
    const glm::vec3 dirs[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    const glm::vec3 ups[6] = {{0, -1, 0}, {0, -1, 0}, {0, 0, 1},
                              {0, 0, -1}, {0, -1, 0}, {0, -1, 0}};
    for (int i = 0; i < 6; ++i) {
        const glm::vec3 p = g.scene.lightPosition;
        g.faceViewProjection[std::size_t(i)] = faceProjection * glm::lookAt(p, p + dirs[i], ups[i]);
    }
    g.faceDepth = glm::vec2((f + n) / (f - n), 2.0f * f * n / (f - n));

    glGenRenderbuffers(1, &g.depthRenderbuffer);
    glBindRenderbuffer(GL_RENDERBUFFER, g.depthRenderbuffer);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, w, h);
    glGenRenderbuffers(1, &g.colorRenderbuffer);
    glBindRenderbuffer(GL_RENDERBUFFER, g.colorRenderbuffer);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);

    glGenFramebuffers(1, &g.depthFbo);
    glBindFramebuffer(GL_FRAMEBUFFER, g.depthFbo);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER,
                              g.depthRenderbuffer);
    glDrawBuffer(GL_NONE);
    glReadBuffer(GL_NONE);
    bool complete = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;

    glGenFramebuffers(1, &g.shadeFbo);
    glBindFramebuffer(GL_FRAMEBUFFER, g.shadeFbo);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                              g.colorRenderbuffer);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER,
                              g.depthRenderbuffer);
    complete = complete && glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;

    glGenTextures(1, &g.cubeTexture);
    glBindTexture(GL_TEXTURE_CUBE_MAP, g.cubeTexture);
    for (int i = 0; i < 6; ++i)
        glTexImage2D(GLenum(GL_TEXTURE_CUBE_MAP_POSITIVE_X + i), 0, GL_DEPTH_COMPONENT24, s, s, 0,
                     GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, nullptr);
    // Nearest texel, one comparison: a hard shadow test, no filtering.
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    glGenFramebuffers(6, g.faceFbos.data());
    for (int i = 0; i < 6; ++i) {
        glBindFramebuffer(GL_FRAMEBUFFER, g.faceFbos[std::size_t(i)]);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT,
                               GLenum(GL_TEXTURE_CUBE_MAP_POSITIVE_X + i), g.cubeTexture, 0);
        glDrawBuffer(GL_NONE);
        glReadBuffer(GL_NONE);
        complete = complete && glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);

    // Texture coordinates for every vertex (zeros for the opaque ones, whose programs do not
    // read them), and the masks: static, uploaded once.
    std::vector<glm::vec2> uvs(g.scene.positions.size() - g.scene.alphaUvs.size());
    uvs.insert(uvs.end(), g.scene.alphaUvs.begin(), g.scene.alphaUvs.end());
    glBindBuffer(GL_ARRAY_BUFFER, g.uvVbo);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(uvs.size() * sizeof(glm::vec2)), uvs.data(),
                 GL_STATIC_DRAW);
    glBindBuffer(GL_ARRAY_BUFFER, g.vbo);
    g.maskTextures.resize(g.scene.maskWidth.size());
    if (!g.maskTextures.empty())
        glGenTextures(GLsizei(g.maskTextures.size()), g.maskTextures.data());
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    std::size_t texelStart = 0;
    for (std::size_t m = 0; m < g.maskTextures.size(); ++m) {
        glBindTexture(GL_TEXTURE_2D, g.maskTextures[m]);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_R8UI, GLsizei(g.scene.maskWidth[m]),
                     GLsizei(g.scene.maskHeight[m]), 0, GL_RED_INTEGER, GL_UNSIGNED_BYTE,
                     g.scene.maskTexels.data() + texelStart);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        texelStart += std::size_t(g.scene.maskWidth[m]) * g.scene.maskHeight[m];
    }
    glBindTexture(GL_TEXTURE_2D, 0);

    const glm::vec3 eye = cam.eye;
    for (GLuint p : {g.shadeProgram, g.alphaShadeProgram}) {
        glUseProgram(p);
        glUniform3fv(glGetUniformLocation(p, "eyePosition"), 1, glm::value_ptr(eye));
        glUniform3fv(glGetUniformLocation(p, "lightPosition"), 1,
                     glm::value_ptr(g.scene.lightPosition));
        glUniform3fv(glGetUniformLocation(p, "lightColor"), 1, glm::value_ptr(g.scene.lightColor));
        glUniform1f(glGetUniformLocation(p, "ambient"), 0.08f);
        glUniform2fv(glGetUniformLocation(p, "depthFromDistance"), 1, glm::value_ptr(g.faceDepth));
        glUniform1i(glGetUniformLocation(p, "shadowMap"), 0);
        glUniformMatrix4fv(glGetUniformLocation(p, "viewProjection"), 1, GL_FALSE,
                           glm::value_ptr(g.viewProjection));
    }
    glUseProgram(0);

    const GLenum glError = glGetError();
    if (!complete || glError != GL_NO_ERROR) {
        error = "llvmpipe: framebuffer setup failed (" +
                std::string(complete ? "GL error " + std::to_string(glError) : "incomplete FBO") +
                ")";
        return false;
    }
    g.haveScene = true;
    return true;
}

PhaseTimes LlvmpipeRenderer::frame(Mode mode) {
    Gl& g = *gl_;
    PhaseTimes t;
    if (!g.haveScene) return t;
    const gnomon::Camera& cam = g.scene.camera;
    const Clock::time_point frameStart = Clock::now();

    // "Rebuild": the world triangles go to the GPU-side buffer every frame, as they change.
    glBindBuffer(GL_ARRAY_BUFFER, g.vbo);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(g.scene.positions.size() * sizeof(glm::vec3)),
                 g.scene.positions.data(), GL_STREAM_DRAW);
    glFinish();
    t.buildMs = msSince(frameStart);

    // Eye visibility: a depth-only pass of the view.
    Clock::time_point phase = Clock::now();
    glBindFramebuffer(GL_FRAMEBUFFER, g.depthFbo);
    glViewport(0, 0, GLsizei(cam.width), GLsizei(cam.height));
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glDisable(GL_POLYGON_OFFSET_FILL);
    glClear(GL_DEPTH_BUFFER_BIT);
    g.setDepthViewProjection(g.viewProjection);
    g.drawTriangles(GL_BACK, g.depthProgram, g.alphaDepthProgram, g.alphaDepthCutoff);
    glFinish();
    t.eyeMs = msSince(phase);

    if (mode == Mode::kHard) {
        // The light's six cube faces, closed casters front-face culled, then the lookup pass.
        phase = Clock::now();
        const auto s = GLsizei(g.scene.shadowMapSize);
        glViewport(0, 0, s, s);
        glEnable(GL_POLYGON_OFFSET_FILL);
        glPolygonOffset(1.5f, 4.0f);
        for (std::size_t i = 0; i < 6; ++i) {
            glBindFramebuffer(GL_FRAMEBUFFER, g.faceFbos[i]);
            glClear(GL_DEPTH_BUFFER_BIT);
            g.setDepthViewProjection(g.faceViewProjection[i]);
            g.drawTriangles(GL_FRONT, g.depthProgram, g.alphaDepthProgram, g.alphaDepthCutoff);
        }
        glDisable(GL_POLYGON_OFFSET_FILL);
        glFinish();
        t.shadowMs = msSince(phase);

        phase = Clock::now();
        glBindFramebuffer(GL_FRAMEBUFFER, g.shadeFbo);
        glViewport(0, 0, GLsizei(cam.width), GLsizei(cam.height));
        glClearColor(0.0f, 0.0f, 0.0f, 128.0f / 255.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        glDepthFunc(GL_LEQUAL);
        glDepthMask(GL_FALSE);
        glUseProgram(g.shadeProgram);
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_CUBE_MAP, g.cubeTexture);
        g.drawTriangles(GL_BACK, g.shadeProgram, g.alphaShadeProgram, g.alphaShadeCutoff);
        glFinish();
        t.shadeMs = msSince(phase);
    }
    glUseProgram(0);
    t.frameMs = msSince(frameStart);
    t.eyeRays = std::uint64_t(cam.width) * cam.height;
    return t;
}

std::vector<std::uint8_t> LlvmpipeRenderer::readMask() {
    Gl& g = *gl_;
    const std::uint32_t w = g.scene.camera.width, h = g.scene.camera.height;
    std::vector<std::uint8_t> rgba(std::size_t(w) * h * 4), mask(std::size_t(w) * h);
    if (!g.haveScene) return mask;
    glBindFramebuffer(GL_READ_FRAMEBUFFER, g.shadeFbo);
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, GLsizei(w), GLsizei(h), GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    for (std::uint32_t y = 0; y < h; ++y)  // GL rows run bottom-up
        for (std::uint32_t x = 0; x < w; ++x)
            mask[std::size_t(y) * w + x] = rgba[4 * (std::size_t(h - 1 - y) * w + x) + 3];
    return mask;
}

}  // namespace gnomon::bench
