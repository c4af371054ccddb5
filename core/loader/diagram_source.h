#pragma once
// A diagram file and every model file it includes, read and parsed once: the include graph is
// walked first (iteratively, each file once, however many blocks name it), then any number of
// instances are built from it without reading a file again. A study builds one instance per run.

#include <map>
#include <memory>
#include <string>

#include "core/loader/diagram_spec.h"

namespace blocksim {

class DiagramSource {
 public:
  // Reads `path` and every model it includes. Throws Error at file:line:column for an
  // unreadable or malformed file, a model file that is missing or is a <diagram>, and for
  // `path` itself being a <model>.
  static DiagramSource Read(const std::string& path);

  const DiagramSpec& diagram() const { return *diagram_; }

  // The model that `block` (a type="model" block of one of this source's files) names.
  const DiagramSpec& Model(const BlockSpec& block) const;

  // The key by which a file is known: its canonical path, so that a file reached by two
  // relative paths is one file.
  static std::string CanonicalKey(const std::string& path);
  // Where a model block's file is: relative to the file that names it.
  static std::string ModelPath(const DiagramSpec& including, const BlockSpec& block);

 private:
  DiagramSource() = default;

  std::map<std::string, std::shared_ptr<const DiagramSpec>> files_;  // by canonical key
  std::map<const BlockSpec*, const DiagramSpec*> models_;            // what each model block names
  std::shared_ptr<const DiagramSpec> diagram_;
};

}  // namespace blocksim
