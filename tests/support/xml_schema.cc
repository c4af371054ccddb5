#include "tests/support/xml_schema.h"

#include <array>
#include <cstdio>

#include "tests/support/source_tree.h"

namespace blocksim::test_support {

SchemaValidation ValidateAgainstSchema(const std::string& schema, const std::string& file) {
  const std::string command =
      "xmllint --noout --schema '" + SourceDir() + "/docs/" + schema + "' '" + file + "' 2>&1";
  SchemaValidation result;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return result;
  std::array<char, 256> buffer;
  while (fgets(buffer.data(), buffer.size(), pipe)) result.output += buffer.data();
  result.valid = pclose(pipe) == 0;
  return result;
}

}  // namespace blocksim::test_support
