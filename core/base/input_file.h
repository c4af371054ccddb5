#pragma once
// Files blocksim reads (diagrams, models, studies, CSV) must be regular files: a directory would
// read as nothing ("malformed XML"), and a device such as /dev/zero or a FIFO may never end.

#include <string>

namespace blocksim {

// Throws Error naming `path` when it is missing, a directory, or not a regular file.
void RequireRegularFile(const std::string& path);

}  // namespace blocksim
