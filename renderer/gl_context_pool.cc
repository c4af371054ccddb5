#include "renderer/gl_context_pool.h"

#include <mutex>
#include <vector>

#include "renderer/gl_library.h"

namespace blocksim::renderer {
namespace {

struct KeptContexts {
  std::mutex mutex;
  std::vector<osmesa_context*> contexts;
  int made = 0;
};

// Never destroyed: a context destroyed after Mesa's own exit handlers ran could crash, and the
// process's end frees them anyway.
KeptContexts& Kept() {
  static auto* kept = new KeptContexts;
  return *kept;
}

}  // namespace

osmesa_context* TakeGlContext(const GlLibrary& gl) {
  KeptContexts& kept = Kept();
  {
    const std::lock_guard lock(kept.mutex);
    if (!kept.contexts.empty()) {
      osmesa_context* context = kept.contexts.back();
      kept.contexts.pop_back();
      return context;
    }
  }
  osmesa_context* context = gl.OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, nullptr);
  const std::lock_guard lock(kept.mutex);
  if (context) ++kept.made;
  return context;
}

void KeepGlContext(osmesa_context* context) {
  KeptContexts& kept = Kept();
  const std::lock_guard lock(kept.mutex);
  kept.contexts.push_back(context);
}

int GlContextsMade() {
  KeptContexts& kept = Kept();
  const std::lock_guard lock(kept.mutex);
  return kept.made;
}

}  // namespace blocksim::renderer
