#pragma once
// Validation of an XML file against one of the project's schemas (docs/*.xsd) with xmllint,
// the reference validator, so that the schemas are checked by a tool that is not ours.

#include <string>

namespace blocksim::test_support {

struct SchemaValidation {
  bool valid = false;
  std::string output;  // xmllint's messages
};

// Validates `file` against the schema docs/`schema` of the source tree.
SchemaValidation ValidateAgainstSchema(const std::string& schema, const std::string& file);

}  // namespace blocksim::test_support
