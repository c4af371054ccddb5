#pragma once
// OpenGL and OSMesa as a table of function pointers, from libOSMesa opened when the first figure
// is drawn rather than linked into the program. Mesa brings LLVM with it: tens of megabytes and
// most of a start-up that every command would otherwise pay, drawing or not (docs/performance.md
// measures it). GlCanvas and its context pool (gl_context_pool.h) are the only users.

#include <GL/osmesa.h>
// GL/osmesa.h includes GL/gl.h, which declares the functions whose types the table takes.

namespace blocksim::renderer {

// Every function GlCanvas calls.
#define BLOCKSIM_GL_FUNCTIONS(X) \
  X(OSMesaCreateContextExt)      \
  X(OSMesaMakeCurrent)           \
  X(glBindTexture)               \
  X(glBlendEquation)             \
  X(glBlendFunc)                 \
  X(glClear)                     \
  X(glClearColor)                \
  X(glColor4ub)                  \
  X(glColorMask)                 \
  X(glColorPointer)              \
  X(glDeleteTextures)            \
  X(glDisable)                   \
  X(glDisableClientState)        \
  X(glDrawArrays)                \
  X(glEnable)                    \
  X(glEnableClientState)         \
  X(glFinish)                    \
  X(glGenTextures)               \
  X(glLoadIdentity)              \
  X(glMatrixMode)                \
  X(glOrtho)                     \
  X(glPixelStorei)               \
  X(glScissor)                   \
  X(glTexCoordPointer)           \
  X(glTexEnvi)                   \
  X(glTexImage2D)                \
  X(glTexParameteri)             \
  X(glVertexPointer)             \
  X(glViewport)

struct GlLibrary {
#define BLOCKSIM_GL_POINTER(name) decltype(&::name) name;
  BLOCKSIM_GL_FUNCTIONS(BLOCKSIM_GL_POINTER)
#undef BLOCKSIM_GL_POINTER
};

// The functions, the library opened on the first call (once per process, thread-safe). Throws
// Error naming the library, or the function it lacks, if it cannot be used.
const GlLibrary& Gl();

// Whether Gl() has opened the library in this process.
bool GlLibraryLoaded();

}  // namespace blocksim::renderer
