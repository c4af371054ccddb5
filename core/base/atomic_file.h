#pragma once
// Writes a result file so that no half-written file is ever left where a result is expected:
// the text goes to a temporary file beside the target, which is renamed over it when complete.

#include <functional>
#include <ostream>
#include <string>

namespace blocksim {

// Calls `write` with a stream on a temporary file, then renames it to `path`. On any failure
// (including an exception from `write`) the temporary file is removed and an Error is thrown.
void WriteFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write);

// The same for binary producers that write to a path themselves (e.g. libpng).
void WriteFileAtomicallyVia(const std::string& path,
                            const std::function<void(const std::string& temp_path)>& write);

}  // namespace blocksim
