#pragma once
// The fenced code blocks of a Markdown file, each with the marker written on the line just before
// its opening fence (docs/README.md defines the markers).

#include <string>
#include <vector>

namespace blocksim::docs_test {

// What the marker line says about a block; kNone when there is no marker.
enum class MarkerKind {
  kNone,
  kNotRun,        // <!-- not run: REASON -->       a command the test does not run
  kIllustrative,  // <!-- illustrative: REASON -->  shown, not checked
  kOutput,        // <!-- output -->                the previous shell block's output
  kExit,          // <!-- exit N -->                a shell block that exits with N
  kFragment,      // <!-- fragment -->              XML that is part of a document
  kCopyOf,        // <!-- copy of PATH -->          exactly the file PATH
  kExcerptOf,     // <!-- excerpt of PATH -->       consecutive lines of the file PATH
  kSaveAs,        // <!-- save as PATH -->          a document the reader saves as PATH
};

struct Marker {
  MarkerKind kind = MarkerKind::kNone;
  std::string argument;  // the reason, path or exit code
  std::string varies;    // for kOutput: a regex for what differs from run to run
};

struct DocBlock {
  std::string file;  // the Markdown file, as given
  int line = 0;      // of the opening fence, from 1
  std::string language;
  Marker marker;
  std::string text;  // the lines between the fences, without the fence's indentation
};

// Where a block is, as `file:line`, for failure messages.
std::string Where(const DocBlock& block);

// Reads the marker of an HTML comment line (without the comment's delimiters); throws
// std::runtime_error for a comment that is not a known marker.
Marker ParseMarker(const std::string& comment);

// The fenced blocks of `markdown`, read from `file`; throws std::runtime_error naming file and
// line for a bad marker or a fence left open.
std::vector<DocBlock> ExtractBlocks(const std::string& file, const std::string& markdown);

}  // namespace blocksim::docs_test
