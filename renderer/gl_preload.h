#pragma once
// The graphics library opened ahead of the first figure, on a thread of its own.

#include <thread>

namespace blocksim::renderer {

// Opens the OSMesa library (gl_library.h) on a thread of its own while its owner does other
// work first, such as a run simulating before it draws its figures: opening it takes some 50 ms,
// the part of a process's first figure that can overlap anything (docs/performance.md). The
// first figure then finds the library open, or waits for the opening to finish. Destroying the
// preload waits for its thread. It reports nothing: if the library cannot be opened, the first
// figure tries again and throws, where the error belongs.
class GlPreload {
 public:
  GlPreload();
  ~GlPreload();
  GlPreload(const GlPreload&) = delete;
  GlPreload& operator=(const GlPreload&) = delete;

 private:
  std::thread thread_;
};

}  // namespace blocksim::renderer
