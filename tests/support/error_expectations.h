#pragma once
// The check most error tests make: an action fails with a blocksim::Error at an exact origin
// (file:line:col) whose message names what it must.

#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

namespace blocksim::test_support {

// Passes when `action` throws a blocksim::Error whose origin is exactly `origin` and whose
// message contains every fragment.
::testing::AssertionResult FailsAt(const std::function<void()>& action, const std::string& origin,
                                   const std::vector<std::string>& fragments);

}  // namespace blocksim::test_support
