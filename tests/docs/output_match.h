#pragma once
// Whether a command's output is the output a doc shows. The doc's text is compared line by line;
// a line `...` stands for any number of lines, and where the doc's `varies` regex matches, any
// text that regex matches is accepted (a wall time, an absolute path).

#include <string>

namespace blocksim::docs_test {

bool OutputMatches(const std::string& shown, const std::string& actual, const std::string& varies);

}  // namespace blocksim::docs_test
