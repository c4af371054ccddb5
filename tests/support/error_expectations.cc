#include "tests/support/error_expectations.h"

#include "core/base/errors.h"

namespace blocksim::test_support {

testing::AssertionResult FailsAt(const std::function<void()>& action, const std::string& origin,
                                 const std::vector<std::string>& fragments) {
  try {
    action();
  } catch (const Error& e) {
    if (e.origin().where != origin) {
      return testing::AssertionFailure() << "origin '" << e.origin().where << "', expected '"
                                         << origin << "'; message: " << e.what();
    }
    for (const std::string& fragment : fragments) {
      if (e.message().find(fragment) == std::string::npos) {
        return testing::AssertionFailure() << "message lacks \"" << fragment << "\": " << e.what();
      }
    }
    return testing::AssertionSuccess() << e.what();
  }
  return testing::AssertionFailure() << "no error";
}

}  // namespace blocksim::test_support
