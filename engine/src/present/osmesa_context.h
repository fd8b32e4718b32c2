#pragma once
// A thin wrapper over OSMesa's context calls, in a file of its own because <GL/osmesa.h> pulls
// in <GL/gl.h>, whose prototypes clash with gl_api.h's function table.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "gl_proc.h"

namespace gnomon::engine {

class OsmesaContext {
public:
    /// An OpenGL 3.3 core context drawing into a width x height RGBA8 buffer, made current.
    /// Returns null with `error` set if OSMesa cannot make one.
    static std::unique_ptr<OsmesaContext> create(std::uint32_t width, std::uint32_t height,
                                                 std::string& error);
    ~OsmesaContext();
    OsmesaContext(const OsmesaContext&) = delete;
    OsmesaContext& operator=(const OsmesaContext&) = delete;

    bool makeCurrent();
    static gl::GetProcAddress procAddress();

private:
    OsmesaContext() = default;
    void* context_ = nullptr;  // OSMesaContext
    std::uint32_t width_ = 0, height_ = 0;
    std::vector<std::uint8_t> pixels_;  // the colour buffer; GL's row 0 at the bottom
};

}  // namespace gnomon::engine
