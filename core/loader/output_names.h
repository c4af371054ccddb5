#pragma once
// Names from a diagram that end up on disk or in a CSV header: a diagram's (or study's) name is
// the folder of its results under `-o`, a figure's `file` a path inside that folder, a logged
// signal's name a column of signals.csv. They are checked as text when the file is loaded, so
// that no diagram can write outside `-o`, and `validate` finds what `run` would trip over.

#include <optional>
#include <string>
#include <string_view>

#include "core/loader/xml_tree.h"

namespace blocksim {

// What is wrong with `name` as one file or folder name, or nullopt: it must not be empty, "." or
// "..", and must hold no '/', '\' or control character.
std::optional<std::string> FileNameProblem(std::string_view name);

// What is wrong with `path` as a path below a folder, or nullopt: '/'-separated parts that are
// each a file name as above, so neither absolute nor climbing out with "..".
std::optional<std::string> RelativePathProblem(std::string_view path);

// What is wrong with `name` as a column of signals.csv, or nullopt: not empty, not "time" (the
// first column), and no comma, quote or control character (each would break the header).
std::optional<std::string> ColumnNameProblem(std::string_view name);

// Throws Error at the element, naming the attribute and its value, when `problem` holds one.
void ThrowIfProblem(const XmlElement& element, std::string_view attribute, std::string_view value,
                    const std::optional<std::string>& problem);

}  // namespace blocksim
