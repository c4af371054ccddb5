#include "apps/draw_command.h"

#include <algorithm>
#include <cctype>
#include <exception>
#include <filesystem>

#include "apps/error_report.h"
#include "apps/graphviz_render.h"
#include "blocks/standard_blocks.h"
#include "core/base/atomic_file.h"
#include "core/base/errors.h"
#include "core/loader/diagram_loader.h"

namespace blocksim {
namespace {

// The Graphviz output format for the file's extension.
std::string ImageFormat(const std::string& output) {
  std::string extension = std::filesystem::path(output).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension == ".svg" || extension == ".png") return extension.substr(1);
  throw Error({output},
              "cannot draw to a '" + extension + "' file: the output must end in .svg or .png");
}

void CreateParentDirectory(const std::string& output) {
  const std::filesystem::path parent = std::filesystem::path(output).parent_path();
  if (parent.empty()) return;
  std::error_code error;
  std::filesystem::create_directories(parent, error);
  if (error) throw Error({output}, "cannot create its directory: " + error.message());
}

}  // namespace

int DrawCommand(const DrawOptions& options, const BlockRegistry& registry, std::ostream& /*out*/,
                std::ostream& err) {
  try {
    const std::string format = ImageFormat(options.output);
    const LoadedFile file = LoadDiagram(options.file, registry);
    const DiagramGraph graph = BuildDiagramGraph(file, registry, options.depth);
    CreateParentDirectory(options.output);
    std::vector<std::string> warnings;
    WriteFileAtomicallyVia(options.output, [&](const std::string& temp_path) {
      warnings = RenderWithGraphviz(graph, format, temp_path);
    });
    for (const std::string& warning : warnings) err << options.output << ": " << warning << '\n';
    return 0;
  } catch (const std::exception& error) {
    err << ErrorReport(error, options.file) << '\n';
    return 1;
  }
}

}  // namespace blocksim
