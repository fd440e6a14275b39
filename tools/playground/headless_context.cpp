#include "headless_context.hpp"

#include <cstdio>
#include <cstdlib>

namespace ressort::playground {

HeadlessContext::HeadlessContext(int width, int height) : width_(width), height_(height) {
  // Software rendering by default: the same pixels on every machine, GPU or not (and no render
  // node needed). An explicit LIBGL_ALWAYS_SOFTWARE=0 in the environment picks the GPU.
  ::setenv("LIBGL_ALWAYS_SOFTWARE", "1", 0);
  // The client extensions say whether the surfaceless platform exists before anything would
  // make libepoxy abort on a missing entry point.
  if (!epoxy_has_egl_extension(EGL_NO_DISPLAY, "EGL_EXT_platform_base") ||
      !epoxy_has_egl_extension(EGL_NO_DISPLAY, "EGL_MESA_platform_surfaceless")) {
    throw NoContextError(
        "EGL has no surfaceless platform (EGL_MESA_platform_surfaceless; install libegl-mesa0)");
  }
  display_ = eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  EGLint major = 0, minor = 0;
  if (display_ == EGL_NO_DISPLAY || !eglInitialize(display_, &major, &minor)) {
    char error[16];
    std::snprintf(error, sizeof error, "0x%x", static_cast<unsigned>(eglGetError()));
    throw NoContextError(std::string("eglInitialize failed on the surfaceless platform (error ") +
                         error + ")");
  }
  if (!epoxy_has_egl_extension(display_, "EGL_KHR_surfaceless_context") ||
      !eglBindAPI(EGL_OPENGL_API)) {
    throw NoContextError("EGL cannot make a desktop OpenGL context without a surface");
  }
  // EGL_SURFACE_TYPE defaults to EGL_WINDOW_BIT, which no surfaceless config has; drawing goes to
  // an FBO, so any config (Mesa gives pbuffer ones) will do.
  const EGLint config_attributes[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE,
                                      EGL_OPENGL_BIT, EGL_NONE};
  EGLConfig config = nullptr;
  EGLint configs = 0;
  if (!eglChooseConfig(display_, config_attributes, &config, 1, &configs) || configs < 1) {
    throw NoContextError("EGL offers no OpenGL config on the surfaceless platform");
  }
  const EGLint context_attributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                                       3,
                                       EGL_CONTEXT_MINOR_VERSION,
                                       3,
                                       EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                       EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                       EGL_NONE};
  context_ = eglCreateContext(display_, config, EGL_NO_CONTEXT, context_attributes);
  if (context_ == EGL_NO_CONTEXT ||
      !eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) {
    throw NoContextError("EGL cannot make an OpenGL 3.3 core context current");
  }
  glGenFramebuffers(1, &fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glGenRenderbuffers(1, &colour_);
  glBindRenderbuffer(GL_RENDERBUFFER, colour_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_);
  glGenRenderbuffers(1, &depth_);
  glBindRenderbuffer(GL_RENDERBUFFER, depth_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    throw NoContextError("the framebuffer object is incomplete");
  }
}

HeadlessContext::~HeadlessContext() {
  if (context_ != EGL_NO_CONTEXT) {
    glDeleteFramebuffers(1, &fbo_);
    glDeleteRenderbuffers(1, &colour_);
    glDeleteRenderbuffers(1, &depth_);
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display_, context_);
  }
  // No eglTerminate: it makes Mesa dlclose its driver, and LeakSanitizer then reports the
  // driver's caches from an "unknown module" that no suppression can name; the process ends
  // right after.
}

Image HeadlessContext::read_pixels() const {
  Image image{width_, height_, {}};
  std::vector<std::uint8_t> rgba(static_cast<std::size_t>(4 * width_ * height_));
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  image.rgb.resize(static_cast<std::size_t>(3 * width_ * height_));
  // GL's rows start at the bottom; a PNG's at the top.
  for (int y = 0; y < height_; ++y) {
    const std::uint8_t* src =
        rgba.data() + static_cast<std::size_t>(4 * width_ * (height_ - 1 - y));
    std::uint8_t* dst = image.rgb.data() + static_cast<std::size_t>(3 * width_ * y);
    for (int x = 0; x < width_; ++x) {
      dst[3 * x] = src[4 * x];
      dst[3 * x + 1] = src[4 * x + 1];
      dst[3 * x + 2] = src[4 * x + 2];
    }
  }
  return image;
}

std::string HeadlessContext::renderer() const {
  const auto* name = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  return name ? name : "?";
}

}  // namespace ressort::playground
