#pragma once
// What this process has mapped, for the tests of libraries opened only when needed.

#include <string>

namespace blocksim::test_support {

// Whether a file whose path contains `name` ("libOSMesa") is mapped into this process.
bool LibraryMapped(const std::string& name);

}  // namespace blocksim::test_support
