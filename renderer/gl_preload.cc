#include "renderer/gl_preload.h"

#include <exception>
#include <system_error>

#include "renderer/gl_library.h"

namespace blocksim::renderer {

GlPreload::GlPreload() {
  if (GlLibraryLoaded()) return;
  try {
    thread_ = std::thread([] {
      try {
        Gl();
      } catch (const std::exception&) {
        // Left for the first figure, whose Gl() tries again and reports it.
      }
    });
  } catch (const std::system_error&) {
    // No thread to be had: the first figure opens the library itself.
  }
}

GlPreload::~GlPreload() {
  if (thread_.joinable()) thread_.join();
}

}  // namespace blocksim::renderer
