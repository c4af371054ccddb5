#pragma once
// Writes a result file so that no half-written file is ever left where a result is expected:
// the text goes to a temporary file beside the target, which is renamed over it when complete.
// The temporary file is created by this process alone (O_CREAT | O_EXCL | O_NOFOLLOW): a file or
// a symbolic link already at its name is never written through, truncated or removed; the next
// name is tried instead.

#include <functional>
#include <ostream>
#include <string>

namespace blocksim {

// Calls `write` with a stream on a temporary file, then renames it to `path`. On any failure
// (including an exception from `write`) the temporary file is removed and an Error is thrown
// that names `path` and says why (the system's reason, e.g. "No space left on device").
void WriteFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write);

// The same for binary producers that write to a path themselves (e.g. libpng): `write` gets the
// name of the empty temporary file this call created. An Error it throws about that name is
// reported about `path`.
void WriteFileAtomicallyVia(const std::string& path,
                            const std::function<void(const std::string& temp_path)>& write);

// The name of the temporary file for `path` at the given attempt (0, 1, ...): beside the target,
// with this process's id, so that concurrent writers do not collide.
std::string TemporaryPath(const std::string& path, int attempt);

}  // namespace blocksim
