#include "renderer/gl_library.h"

#include <dlfcn.h>

#include <atomic>
#include <string>

#include "core/base/errors.h"

namespace blocksim::renderer {
namespace {

std::atomic<bool> loaded{false};

GlLibrary Load() {
  // BLOCKSIM_OSMESA_LIBRARY is the runtime name (soname) of the libOSMesa found at configure
  // time; RTLD_LOCAL keeps its symbols out of the way of anything else in the process.
  void* library = dlopen(BLOCKSIM_OSMESA_LIBRARY, RTLD_NOW | RTLD_LOCAL);
  if (library == nullptr) {
    const char* reason = dlerror();
    throw Error({}, std::string("renderer: cannot load ") + BLOCKSIM_OSMESA_LIBRARY +
                        " to draw figures: " + (reason ? reason : "unknown error"));
  }
  GlLibrary gl{};
  auto find = [library](const char* name) {
    void* function = dlsym(library, name);
    if (function == nullptr) {
      throw Error({}, std::string("renderer: ") + BLOCKSIM_OSMESA_LIBRARY + " has no " + name);
    }
    return function;
  };
#define BLOCKSIM_GL_FIND(name) gl.name = reinterpret_cast<decltype(gl.name)>(find(#name));
  BLOCKSIM_GL_FUNCTIONS(BLOCKSIM_GL_FIND)
#undef BLOCKSIM_GL_FIND
  loaded = true;
  return gl;
}

}  // namespace

const GlLibrary& Gl() {
  // The library stays open for the process's life: its functions are in use until exit.
  static const GlLibrary gl = Load();
  return gl;
}

bool GlLibraryLoaded() { return loaded; }

}  // namespace blocksim::renderer
