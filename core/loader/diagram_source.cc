#include "core/loader/diagram_source.h"

#include <deque>
#include <filesystem>

#include "core/loader/spec_parser.h"
#include "core/loader/xml_source.h"

namespace blocksim {

std::string DiagramSource::CanonicalKey(const std::string& path) {
  return std::filesystem::weakly_canonical(path).string();
}

std::string DiagramSource::ModelPath(const DiagramSpec& including, const BlockSpec& block) {
  return (std::filesystem::path(including.path).parent_path() / block.src)
      .lexically_normal()
      .string();
}

DiagramSource DiagramSource::Read(const std::string& path) {
  DiagramSource source;
  auto root = std::make_shared<const DiagramSpec>(ParseSpec(XmlSource::Read(path)));
  if (root->kind != FileKind::kDiagram) {
    throw Error(root->origin, "'" + path +
                                  "' is a <model>: run a <diagram> that uses it through "
                                  "a type=\"model\" block");
  }
  source.diagram_ = root;
  source.files_[CanonicalKey(path)] = root;
  std::deque<const DiagramSpec*> unread_includes{root.get()};
  while (!unread_includes.empty()) {
    const DiagramSpec& including = *unread_includes.front();
    unread_includes.pop_front();
    for (const BlockSpec& block : including.blocks) {
      if (!block.is_model()) continue;
      const std::string model_path = ModelPath(including, block);
      const std::string instance = "block '" + block.name + "'";
      if (!std::filesystem::is_regular_file(model_path)) {
        throw Error(block.origin, instance + ": model file '" + block.src +
                                      "' not found (looked for '" + model_path + "')");
      }
      const std::string key = CanonicalKey(model_path);
      if (const auto known = source.files_.find(key); known != source.files_.end()) {
        source.models_[&block] = known->second.get();
        continue;
      }
      auto model = std::make_shared<const DiagramSpec>(ParseSpec(XmlSource::Read(model_path)));
      if (model->kind != FileKind::kModel) {
        throw Error(block.origin, instance + ": '" + model_path +
                                      "' is a <diagram>; type=\"model\" blocks name <model> files");
      }
      source.files_[key] = model;
      source.models_[&block] = model.get();
      unread_includes.push_back(model.get());
    }
  }
  return source;
}

const DiagramSpec& DiagramSource::Model(const BlockSpec& block) const {
  return *models_.at(&block);
}

}  // namespace blocksim
