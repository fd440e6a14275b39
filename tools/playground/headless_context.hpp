#pragma once
/// \file
/// An OpenGL 3.3 core context without any display: Mesa's surfaceless EGL platform
/// (EGL_PLATFORM_SURFACELESS_MESA through eglGetPlatformDisplayEXT), software-rendered by
/// llvmpipe unless LIBGL_ALWAYS_SOFTWARE is set otherwise, drawing into a framebuffer object.

#include <stdexcept>
#include <string>

#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include "png_file.hpp"

namespace ressort::playground {

/// No context could be made (no EGL, no surfaceless platform, no GL 3.3): the caller exits 77.
class NoContextError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class HeadlessContext {
 public:
  /// Makes the context current with a width × height colour + depth FBO bound.
  /// Throws NoContextError naming the step that failed.
  HeadlessContext(int width, int height);
  ~HeadlessContext();
  HeadlessContext(const HeadlessContext&) = delete;
  HeadlessContext& operator=(const HeadlessContext&) = delete;

  /// The FBO's pixels (glReadPixels), rows turned top to bottom.
  Image read_pixels() const;
  /// GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
  std::string renderer() const;

 private:
  int width_, height_;
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
  GLuint fbo_ = 0, colour_ = 0, depth_ = 0;
};

}  // namespace ressort::playground
