#include "core/loader/diagram_builder.h"

#include <algorithm>
#include <filesystem>

#include "core/loader/block_builder.h"
#include "core/loader/parameter_scope.h"
#include "core/loader/spec_parser.h"
#include "core/loader/xml_source.h"

namespace blocksim {
namespace {

std::string CanonicalKey(const std::filesystem::path& path) {
  return std::filesystem::weakly_canonical(path).string();
}

}  // namespace

DiagramBuilder::DiagramBuilder(const BlockRegistry& registry, std::uint64_t run_seed)
    : registry_(registry), run_seed_(run_seed) {}

Diagram DiagramBuilder::Build(const DiagramSpec& spec, const Scope& scope) {
  chain_ = {{CanonicalKey(spec.path), spec.path}};
  return BuildFile(spec, scope, "");
}

Diagram DiagramBuilder::BuildFile(const DiagramSpec& spec, const Scope& scope,
                                  const std::string& prefix) {
  Diagram diagram(spec.name);
  for (const PortSpec& port : spec.inports) diagram.AddInport(port.name, port.origin);
  for (const PortSpec& port : spec.outports) diagram.AddOutport(port.name, port.origin);
  for (const BlockSpec& block : spec.blocks) {
    const std::string full_name = prefix + block.name;
    if (block.is_model()) {
      AddModelBlock(diagram, spec, block, scope, full_name);
    } else {
      BuiltBlock built = BuildBlock(block, full_name, scope, registry_, run_seed_);
      diagram.Add(block.name, std::move(built.block), std::move(built.recipe), block.origin);
      instances_.push_back(std::move(built.instance));
    }
  }
  for (const ConnectionSpec& connection : spec.connections) {
    diagram.Connect(connection.from, connection.to, connection.origin);
  }
  return diagram;
}

void DiagramBuilder::AddModelBlock(Diagram& diagram, const DiagramSpec& including,
                                   const BlockSpec& block, const Scope& scope,
                                   const std::string& full_name) {
  Include include;
  const DiagramSpec& model = LoadModel(including, block, full_name, include);
  const Scope model_scope = EvaluateModelParameters(model, block, full_name, scope);
  chain_.push_back(std::move(include));
  Diagram subsystem = BuildFile(model, model_scope, full_name + "/");
  chain_.pop_back();
  diagram.AddSubsystem(block.name, std::move(subsystem), block.origin);
}

const DiagramSpec& DiagramBuilder::LoadModel(const DiagramSpec& including, const BlockSpec& block,
                                             const std::string& full_name, Include& include) {
  const std::string instance = "block '" + full_name + "'";
  const std::filesystem::path path =
      (std::filesystem::path(including.path).parent_path() / block.src).lexically_normal();
  include.display = path.string();
  if (!std::filesystem::is_regular_file(path)) {
    throw Error(block.origin, instance + ": model file '" + block.src +
                                  "' not found (looked for '" + include.display + "')");
  }
  include.key = CanonicalKey(path);
  const auto cycle = std::find_if(chain_.begin(), chain_.end(),
                                  [&](const Include& i) { return i.key == include.key; });
  if (cycle != chain_.end()) {
    std::string chain;
    for (auto it = cycle; it != chain_.end(); ++it) chain += it->display + " -> ";
    throw Error(block.origin, instance + ": model '" + include.display +
                                  "' includes itself: " + chain + include.display);
  }
  auto cached = models_.find(include.key);
  if (cached == models_.end()) {
    DiagramSpec spec = ParseSpec(XmlSource::Read(include.display));
    if (spec.kind != FileKind::kModel) {
      throw Error(block.origin, instance + ": '" + include.display +
                                    "' is a <diagram>; type=\"model\" blocks name <model> files");
    }
    cached = models_.emplace(include.key, std::move(spec)).first;
  }
  return cached->second;
}

}  // namespace blocksim
