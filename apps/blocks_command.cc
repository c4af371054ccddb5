#include "apps/blocks_command.h"

#include "apps/block_docs.h"

namespace blocksim {

int BlocksCommand(const BlocksOptions& options, const BlockRegistry& registry, std::ostream& out,
                  std::ostream& err) {
  const DocStyle style = options.markdown ? DocStyle::kMarkdown : DocStyle::kText;
  if (options.type.empty()) {
    out << (options.markdown ? BlocksMarkdown(registry) : ListBlockTypes(registry));
    return 0;
  }
  const BlockType* type = registry.Find(options.type);
  if (!type) {
    err << "error: unknown block type '" << options.type << "' (did you mean '"
        << registry.ClosestName(options.type) << "'?)\n";
    return 1;
  }
  out << DescribeBlockType(*type, style);
  return 0;
}

}  // namespace blocksim
