#include "osmesa_context.h"

#include <GL/osmesa.h>

#include <stdexcept>
#include <string>

namespace formation {

OsMesaContext::OsMesaContext(int width, int height) : width_(width), height_(height) {
  if (width <= 0 || height <= 0) {
    throw std::runtime_error("OSMesa: invalid buffer size " + std::to_string(width) + "x" +
                             std::to_string(height));
  }
  context_ = OSMesaCreateContextExt(OSMESA_RGBA, /*depthBits=*/24, /*stencilBits=*/0,
                                    /*accumBits=*/0, /*sharelist=*/nullptr);
  if (context_ == nullptr) throw std::runtime_error("OSMesa: OSMesaCreateContextExt failed");
  buffer_.resize(static_cast<size_t>(width) * static_cast<size_t>(height) * 4);
  try {
    MakeCurrent();
  } catch (...) {
    OSMesaDestroyContext(context_);
    throw;
  }
}

OsMesaContext::~OsMesaContext() {
  if (context_ == nullptr) return;
  if (OSMesaGetCurrentContext() == context_) {
    OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);  // unbind before destroying
  }
  OSMesaDestroyContext(context_);
}

void OsMesaContext::MakeCurrent() {
  if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_)) {
    throw std::runtime_error("OSMesa: OSMesaMakeCurrent failed for a " + std::to_string(width_) +
                             "x" + std::to_string(height_) + " buffer");
  }
}

}  // namespace formation
