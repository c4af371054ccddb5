#pragma once
// OSMesa contexts kept from one canvas to the next. llvmpipe compiles the shaders of a context's
// draws for that context, and making a context costs some 13 ms of its own, so a canvas that
// takes a context an earlier canvas drew with skips both (docs/performance.md, "Start-up").

struct osmesa_context;

namespace blocksim::renderer {

struct GlLibrary;

// A context that no canvas holds: a kept one, or else a new one; nullptr if Mesa cannot make
// one. The caller holds it until it keeps it again.
osmesa_context* TakeGlContext(const GlLibrary& gl);

// Keeps `context`, bound to no thread, for the next TakeGlContext. Kept contexts live until the
// process ends.
void KeepGlContext(osmesa_context* context);

// How many contexts TakeGlContext has made in this process: for tests and benchmarks.
int GlContextsMade();

}  // namespace blocksim::renderer
