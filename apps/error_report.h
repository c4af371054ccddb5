#pragma once
// One line per error for the terminal, always naming where it comes from.

#include <exception>
#include <string>
#include <string_view>

namespace blocksim {

// The error's own "origin: error: message" when it has an origin, else prefixed with `file`
// (the diagram or CSV being processed), so that every line names a file. Control characters are
// escaped (PrintableText), since messages quote names and values from the input.
std::string ErrorReport(const std::exception& error, const std::string& file);

// `text` with every control character but line breaks and tabs (which messages use to lay out
// hints) written as an escape (\r, \xHH), so that text from a file or an argument cannot move
// the cursor, recolour or clear the terminal. Names that could hold a line break (diagram names,
// figure files, log names) are refused at load.
std::string PrintableText(std::string_view text);

}  // namespace blocksim
