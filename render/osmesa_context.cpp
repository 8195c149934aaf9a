#include "render/osmesa_context.h"

#include <GL/osmesa.h>

#include <cstring>
#include <stdexcept>

// mesa keeps each osmesa framebuffer (under 0.5 kB) in a global list it never frees, which
// leak sanitizer reports at exit; the suppression names only libOSMesa
#if defined(__SANITIZE_ADDRESS__)
extern "C" const char* __lsan_default_suppressions() { return "leak:libOSMesa.so\n"; }
#endif

namespace swarm3d::render {

namespace {

OSMesaContext CreateCoreContext(int major, int minor) {
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         24,
                         OSMESA_STENCIL_BITS,
                         0,
                         OSMESA_ACCUM_BITS,
                         0,
                         OSMESA_PROFILE,
                         OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         major,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         minor,
                         0};
  return OSMesaCreateContextAttribs(attribs, nullptr);
}

}  // namespace

OsmesaContext::OsmesaContext(int width, int height) : width_(width), height_(height) {
  if (width <= 0 || height <= 0 || width > 8192 || height > 8192) {
    throw std::runtime_error("render: frame size " + std::to_string(width) + "x" +
                             std::to_string(height) + " is outside 1..8192");
  }
  // a 4.5 core profile where Mesa offers it, else 3.3 (all the shaders need)
  OSMesaContext context = CreateCoreContext(4, 5);
  if (context == nullptr) context = CreateCoreContext(3, 3);
  if (context == nullptr) {
    throw std::runtime_error(
        "render: OSMesa could not create an OpenGL 4.5 or 3.3 core-profile context "
        "(needs Mesa's OSMesa with llvmpipe, package libosmesa6)");
  }
  context_ = context;
  buffer_.assign(static_cast<size_t>(width) * static_cast<size_t>(height) * 4, 0);
  MakeCurrent();

  // load every entry point through OSMesa; a missing one is named
#define SWARM3D_GL_LOAD(type, name, symbol)                                            \
  gl_.name = reinterpret_cast<type>(OSMesaGetProcAddress(#symbol));                  \
  if (gl_.name == nullptr) {                                                           \
    OSMesaDestroyContext(context);                                                     \
    context_ = nullptr;                                                                \
    throw std::runtime_error("render: OSMesa does not provide the GL function " #symbol); \
  }
  SWARM3D_GL_FUNCTIONS(SWARM3D_GL_LOAD)
#undef SWARM3D_GL_LOAD
}

OsmesaContext::~OsmesaContext() {
  if (context_ == nullptr) return;
  // unbind first: osmesa frees the framebuffer of a current context only on unbinding
  if (OSMesaGetCurrentContext() == static_cast<OSMesaContext>(context_)) {
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  }
  OSMesaDestroyContext(static_cast<OSMesaContext>(context_));
}

void OsmesaContext::MakeCurrent() {
  if (!OSMesaMakeCurrent(static_cast<OSMesaContext>(context_), buffer_.data(), GL_UNSIGNED_BYTE,
                         width_, height_)) {
    throw std::runtime_error("render: OSMesaMakeCurrent failed for a " + std::to_string(width_) +
                             "x" + std::to_string(height_) + " buffer");
  }
}

std::string OsmesaContext::Version() const {
  const GLubyte* version = gl_.GetString(GL_VERSION);
  return version == nullptr ? std::string() : std::string(reinterpret_cast<const char*>(version));
}

void OsmesaContext::ReadRgb(std::vector<uint8_t>& rgb) {
  gl_.Finish();
  // osmesa rows run bottom-up; images run top-down
  const size_t w = static_cast<size_t>(width_);
  rgb.resize(w * static_cast<size_t>(height_) * 3);
  for (int y = 0; y < height_; ++y) {
    const uint8_t* src = buffer_.data() + static_cast<size_t>(height_ - 1 - y) * w * 4;
    uint8_t* dst = rgb.data() + static_cast<size_t>(y) * w * 3;
    // four bytes a pixel, the next pixel overwriting the alpha: one load and one store instead
    // of three of each (the last pixel of a row, whose alpha would spill over, goes bytewise)
    size_t x = 0;
    for (; x + 1 < w; ++x) std::memcpy(dst + 3 * x, src + 4 * x, 4);
    for (size_t k = 0; k < 3; ++k) dst[3 * x + k] = src[4 * x + k];
  }
}

}  // namespace swarm3d::render
