#pragma once
// The graphics made ready ahead of the first figure, on a thread of its own.

#include <thread>

namespace blocksim::renderer {

// Opens the OSMesa library (gl_library.h) and makes each kind of draw a figure makes once, on a
// canvas of the size the first figure will have, on a thread of its own, while its owner does
// other work first, such as a run simulating before it draws its figures. Opening the library
// takes some 50 ms; the canvas leaves a context kept (gl_context_pool.h) whose shaders llvmpipe
// has compiled, and Mesa a framebuffer of that size, which the first figure takes
// (docs/performance.md, "Start-up"). Wait() (or destroying the preload) waits for the thread:
// the owner waits before its first figure, so that the figure finds the context kept. It reports
// nothing: if the library cannot be opened or the canvas cannot draw, the first figure tries
// again and throws, where the error belongs.
class GlPreload {
 public:
  GlPreload(int width, int height);
  ~GlPreload();
  GlPreload(const GlPreload&) = delete;
  GlPreload& operator=(const GlPreload&) = delete;

  void Wait();

 private:
  std::thread thread_;
};

}  // namespace blocksim::renderer
