#pragma once
// A diagram or model file as written, before any expression is evaluated: the loader's neutral
// form between the XML text and the built Diagram. Every entry keeps the origin of its element.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/base/errors.h"
#include "core/loader/figure_spec.h"
#include "core/simulator_config.h"

namespace blocksim {

// An attribute that is a value: a block parameter, a model override, a simulation setting.
struct Argument {
  std::string name;
  std::string text;
};

struct ParameterDefinition {
  std::string name;
  std::optional<std::string> value;  // a model parameter without one must be given by its user
  std::string unit;
  Origin origin;
};

struct BlockSpec {
  std::string name;
  std::string type;                 // a registered type, or "model"
  std::string src;                  // the model file, relative to the file that names it
  std::vector<Argument> arguments;  // every other attribute, in order
  Origin origin;

  bool is_model() const { return type == "model"; }
};

struct PortSpec {
  std::string name;
  Origin origin;
};

struct ConnectionSpec {
  std::string from;
  std::string to;
  Origin origin;
};

struct SimulationSpec {
  std::vector<Argument> settings;  // start, stop, step, ... as expressions; solver as text
  std::optional<std::uint64_t> seed;
  Origin origin;
};

struct LogSpec {
  LogRequest request;
  Origin origin;
};

enum class FileKind { kDiagram, kModel };

struct DiagramSpec {
  FileKind kind = FileKind::kDiagram;
  std::string path;
  std::uint64_t content_hash = 0;  // Fnv1a64 of the file's bytes as read
  std::string name;
  Origin origin;  // the root element
  std::vector<ParameterDefinition> parameters;
  // Models only.
  std::vector<PortSpec> inports;
  std::vector<PortSpec> outports;
  std::vector<BlockSpec> blocks;
  std::vector<ConnectionSpec> connections;
  // Diagrams only.
  std::optional<SimulationSpec> simulation;
  std::vector<LogSpec> logs;
  std::vector<FigureSpec> figures;
};

}  // namespace blocksim
