// The osmesa platform: libOSMesa opened with dlopen at run time (Mesa 25.1 removed it, so it
// stays optional), entry points from OSMesaGetProcAddress. $PIPEDIFF_OSMESA_LIBRARY names
// another library file to open instead.
#include <GL/osmesa.h>
#include <dlfcn.h>

#include <cstdlib>
#include <vector>

#include "base/error.h"
#include "platform/gl_context.h"

namespace pipediff {
namespace {

using CreateContextAttribs = OSMesaContext (*)(const int*, OSMesaContext);
using MakeCurrent = GLboolean (*)(OSMesaContext, void*, GLenum, GLsizei, GLsizei);
using DestroyContext = void (*)(OSMesaContext);
using GetProcAddress = OSMESAproc (*)(const char*);

[[noreturn]] void fail(const std::string& library, const std::string& what) {
  throw InputError(library, 0, what + "; try --context egl");
}

void* osmesa_proc(const char* name, void* get_proc) {
  return reinterpret_cast<void*>(reinterpret_cast<GetProcAddress>(get_proc)(name));
}

class OsmesaContext final : public GlContext {
 public:
  explicit OsmesaContext(GlProfile profile) {
    const char* chosen = std::getenv("PIPEDIFF_OSMESA_LIBRARY");
    for (const char* name : {"libOSMesa.so.8", "libOSMesa.so.6", "libOSMesa.so"}) {
      library_name_ = chosen && *chosen ? chosen : name;
      if ((library_ = dlopen(library_name_.c_str(), RTLD_NOW | RTLD_LOCAL))) break;
      if (chosen && *chosen) break;
    }
    if (!library_) {
      const char* why = dlerror();
      fail(library_name_, std::string("cannot load libOSMesa (") + (why ? why : "not found") +
                              "); install libosmesa6 (Mesa before 25.1 has it)");
    }
    auto create =
        reinterpret_cast<CreateContextAttribs>(dlsym(library_, "OSMesaCreateContextAttribs"));
    make_current_ = reinterpret_cast<MakeCurrent>(dlsym(library_, "OSMesaMakeCurrent"));
    destroy_ = reinterpret_cast<DestroyContext>(dlsym(library_, "OSMesaDestroyContext"));
    auto get_proc = reinterpret_cast<GetProcAddress>(dlsym(library_, "OSMesaGetProcAddress"));
    if (!create || !make_current_ || !destroy_ || !get_proc) {
      fail(library_name_, "is not a usable libOSMesa (OSMesaCreateContextAttribs missing)");
    }

    const bool core = profile == GlProfile::core_33;
    const int attributes[] = {OSMESA_FORMAT,
                              OSMESA_RGBA,
                              OSMESA_DEPTH_BITS,
                              24,
                              OSMESA_PROFILE,
                              core ? OSMESA_CORE_PROFILE : OSMESA_COMPAT_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION,
                              core ? 3 : 2,
                              OSMESA_CONTEXT_MINOR_VERSION,
                              core ? 3 : 1,
                              0};
    context_ = create(attributes, nullptr);
    if (!context_) {
      fail(library_name_, std::string("cannot create an OpenGL ") +
                              (core ? "3.3 core" : "2.1 compatibility") + " context");
    }
    // The default framebuffer is unused (renderers draw into framebuffer objects) but OSMesa
    // needs one to make the context current.
    buffer_.resize(16 * 16 * 4);
    make_current();
    finish_setup(osmesa_proc, reinterpret_cast<void*>(get_proc), "osmesa");
  }

  ~OsmesaContext() override {
    if (context_) destroy_(context_);
    // libOSMesa stays loaded: unloading Mesa mid-process is not safe with llvmpipe's threads.
  }

  void activate() const override {
    if (!make_current_(context_, buffer_.data(), GL_UNSIGNED_BYTE, 16, 16)) {
      fail(library_name_, "OSMesaMakeCurrent failed");
    }
  }

 private:
  std::string library_name_;
  void* library_ = nullptr;
  MakeCurrent make_current_ = nullptr;
  DestroyContext destroy_ = nullptr;
  OSMesaContext context_ = nullptr;
  mutable std::vector<unsigned char> buffer_;
};

}  // namespace

std::unique_ptr<GlContext> create_osmesa_context(GlProfile profile) {
  return std::make_unique<OsmesaContext>(profile);
}

}  // namespace pipediff
