#include "osmesa_context.h"

#include <GL/osmesa.h>

namespace gnomon::engine {
namespace {

gl::Proc getProc(const char* name) {
    return reinterpret_cast<gl::Proc>(OSMesaGetProcAddress(name));
}

}  // namespace

std::unique_ptr<OsmesaContext> OsmesaContext::create(std::uint32_t width, std::uint32_t height,
                                                     std::string& error) {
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
    std::unique_ptr<OsmesaContext> context(new OsmesaContext());
    context->context_ = OSMesaCreateContextAttribs(attributes, nullptr);
    if (context->context_ == nullptr) {
        error = "OSMesa could not create an OpenGL 3.3 core context";
        return nullptr;
    }
    context->width_ = width;
    context->height_ = height;
    context->pixels_.assign(std::size_t{width} * height * 4, 0);
    if (!context->makeCurrent()) {
        error = "OSMesa could not make its context current on a " + std::to_string(width) + " x " +
                std::to_string(height) + " buffer";
        return nullptr;
    }
    // GL's convention, row 0 at the bottom (the default; GlImageRenderer's flip relies on it).
    OSMesaPixelStore(OSMESA_Y_UP, 1);
    return context;
}

OsmesaContext::~OsmesaContext() {
    if (context_ != nullptr) OSMesaDestroyContext(static_cast<OSMesaContext>(context_));
}

bool OsmesaContext::makeCurrent() {
    return OSMesaMakeCurrent(static_cast<OSMesaContext>(context_), pixels_.data(), GL_UNSIGNED_BYTE,
                             static_cast<GLsizei>(width_),
                             static_cast<GLsizei>(height_)) == GL_TRUE;
}

gl::GetProcAddress OsmesaContext::procAddress() {
    return getProc;
}

}  // namespace gnomon::engine
