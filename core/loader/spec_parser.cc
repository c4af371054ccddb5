#include "core/loader/spec_parser.h"

#include <algorithm>
#include <filesystem>

#include "core/base/hash64.h"
#include "core/base/join_names.h"
#include "core/loader/element_rules.h"
#include "core/loader/expression.h"
#include "core/loader/figure_parser.h"
#include "core/loader/output_names.h"
#include "core/loader/port_reference.h"
#include "core/loader/xml_tree.h"

namespace blocksim {
namespace {

std::vector<ParameterDefinition> ParseParameters(const XmlElement& element, FileKind kind) {
  CheckAttributes(element, {});
  CheckChildren(element, {{"parameter", true}});
  std::vector<ParameterDefinition> parameters;
  for (const XmlElement& child : element.children) {
    CheckAttributes(child, {"name", "value", "unit"});
    CheckChildren(child, {});
    ParameterDefinition parameter{RequiredAttribute(child, "name"), std::nullopt, "", child.origin};
    if (const auto problem = CheckParameterName(parameter.name))
      throw Error(child.origin, *problem);
    for (const ParameterDefinition& earlier : parameters) {
      if (earlier.name == parameter.name) {
        throw Error(child.origin, "parameter '" + parameter.name + "' is defined twice (first at " +
                                      earlier.origin.where + ")");
      }
    }
    if (const std::string* value = child.Find("value")) {
      parameter.value = *value;
    } else if (kind == FileKind::kDiagram) {
      RequiredAttribute(child, "value");  // only a model's parameters may wait for a value
    }
    if (const std::string* unit = child.Find("unit")) parameter.unit = *unit;
    parameters.push_back(std::move(parameter));
  }
  return parameters;
}

void ParsePorts(const XmlElement& element, DiagramSpec& spec) {
  CheckAttributes(element, {});
  CheckChildren(element, {{"inport"}, {"outport"}}, /*ordered=*/false);
  for (const XmlElement& child : element.children) {
    CheckAttributes(child, {"name"});
    CheckChildren(child, {});
    PortSpec port{RequiredAttribute(child, "name"), child.origin};
    (child.name == "inport" ? spec.inports : spec.outports).push_back(std::move(port));
  }
}

std::vector<BlockSpec> ParseBlocks(const XmlElement& element) {
  CheckAttributes(element, {});
  CheckChildren(element, {{"block", true}});
  std::vector<BlockSpec> blocks;
  for (const XmlElement& child : element.children) {
    CheckChildren(child, {});
    BlockSpec block{
        RequiredAttribute(child, "name"), RequiredAttribute(child, "type"), "", {}, child.origin};
    if (const std::string* src = child.Find("src")) {
      if (!block.is_model()) {
        throw Error(child.origin, "block '" + block.name +
                                      "': attribute 'src' belongs to type=\"model\" blocks only");
      }
      block.src = *src;
    } else if (block.is_model()) {
      throw Error(child.origin,
                  "block '" + block.name + "': a type=\"model\" block needs attribute 'src'");
    }
    for (const XmlAttribute& attribute : child.attributes) {
      if (attribute.name != "name" && attribute.name != "type" && attribute.name != "src") {
        block.arguments.push_back({attribute.name, attribute.value});
      }
    }
    blocks.push_back(std::move(block));
  }
  return blocks;
}

std::vector<ConnectionSpec> ParseConnections(const XmlElement& element, FileKind kind) {
  CheckAttributes(element, {});
  CheckChildren(element, {{"connect", true}});
  std::vector<ConnectionSpec> connections;
  for (const XmlElement& child : element.children) {
    CheckAttributes(child, {"from", "to"});
    CheckChildren(child, {});
    ConnectionSpec connection{RequiredAttribute(child, "from"), RequiredAttribute(child, "to"),
                              child.origin};
    for (const auto& [attribute, reference] :
         {std::pair{"from", &connection.from}, std::pair{"to", &connection.to}}) {
      if (const auto problem = CheckConnectionEnd(*reference, kind == FileKind::kModel)) {
        throw Error(child.origin, DescribeAttribute(child, attribute) + ": " + *problem);
      }
    }
    connections.push_back(std::move(connection));
  }
  return connections;
}

SimulationSpec ParseSimulation(const XmlElement& element) {
  CheckAttributes(element, {"solver", "start", "stop", "step", "rtol", "atol", "max-step",
                            "output-step", "event-tolerance", "seed"});
  CheckChildren(element, {});
  SimulationSpec simulation{{}, std::nullopt, element.origin};
  for (const XmlAttribute& attribute : element.attributes) {
    if (attribute.name == "seed") {
      simulation.seed = PlainSeed(element, "seed", attribute.value);
    } else {
      simulation.settings.push_back({attribute.name, attribute.value});
    }
  }
  return simulation;
}

std::vector<LogSpec> ParseLog(const XmlElement& element) {
  CheckAttributes(element, {});
  CheckChildren(element, {{"signal", true}});
  std::vector<LogSpec> logs;
  for (const XmlElement& child : element.children) {
    CheckAttributes(child, {"port", "element", "as"});
    CheckChildren(child, {});
    LogSpec log;
    log.request.port = RequiredAttribute(child, "port");
    log.origin = child.origin;
    if (const auto problem = CheckSignalReference(log.request.port)) {
      throw Error(child.origin, DescribeAttribute(child, "port") + ": " + *problem);
    }
    if (const std::string* element_text = child.Find("element")) {
      log.request.element = PlainInteger(child, "element", *element_text, 0);
    }
    const std::string* as = child.Find("as");
    log.request.name = as ? *as : log.request.port;
    if (as) ThrowIfProblem(child, "as", *as, ColumnNameProblem(*as));
    for (const LogSpec& earlier : logs) {
      if (earlier.request.name == log.request.name) {
        throw Error(child.origin, "signal name '" + log.request.name +
                                      "' is logged twice (first at " + earlier.origin.where + ")");
      }
    }
    logs.push_back(std::move(log));
  }
  return logs;
}

void CheckFigureSignals(const DiagramSpec& spec) {
  for (const FigureSpec& figure : spec.figures) {
    for (const FigureAxesSpec& axes : figure.axes) {
      for (const FigureLineSpec& line : axes.lines) {
        const bool logged =
            std::any_of(spec.logs.begin(), spec.logs.end(),
                        [&](const LogSpec& log) { return log.request.name == line.signal; });
        if (!logged) {
          throw Error(
              line.origin,
              "<line> plots signal '" + line.signal + "', which no <signal> logs (logged: " +
                  JoinNames(spec.logs, [](const LogSpec& log) { return log.request.name; }) + ")");
        }
      }
    }
  }
}

}  // namespace

DiagramSpec ParseSpec(const XmlSource& source) {
  const XmlElement root = ParseXml(source);
  DiagramSpec spec;
  spec.path = source.path();
  spec.content_hash = Fnv1a64(source.text());
  spec.origin = root.origin;
  if (root.name == "diagram") {
    spec.kind = FileKind::kDiagram;
    CheckChildren(
        root,
        {{"parameters"}, {"simulation"}, {"blocks"}, {"connections"}, {"log"}, {"figure", true}});
  } else if (root.name == "model") {
    spec.kind = FileKind::kModel;
    CheckChildren(root, {{"parameters"}, {"ports"}, {"blocks"}, {"connections"}});
  } else {
    throw Error(root.origin,
                "the root element must be <diagram> or <model>, got <" + root.name + ">");
  }
  CheckAttributes(root, {"name"});
  const std::string* name = root.Find("name");
  // Without a name a diagram is named after its file; read from the standard input, "stdin".
  const bool from_stdin = source.path() == XmlSource::kStandardInputName;
  spec.name = name         ? *name
              : from_stdin ? std::string("stdin")
                           : std::filesystem::path(source.path()).stem().string();
  // A diagram's name is the folder its run writes into.
  if (spec.kind == FileKind::kDiagram) {
    ThrowIfProblem(root, "name", spec.name, FileNameProblem(spec.name));
  }
  for (const XmlElement& child : root.children) {
    if (child.name == "parameters") {
      spec.parameters = ParseParameters(child, spec.kind);
    } else if (child.name == "ports") {
      ParsePorts(child, spec);
    } else if (child.name == "blocks") {
      spec.blocks = ParseBlocks(child);
    } else if (child.name == "connections") {
      spec.connections = ParseConnections(child, spec.kind);
    } else if (child.name == "simulation") {
      spec.simulation = ParseSimulation(child);
    } else if (child.name == "log") {
      spec.logs = ParseLog(child);
    } else {
      spec.figures.push_back(ParseFigure(child));
    }
  }
  CheckFigureSignals(spec);
  return spec;
}

}  // namespace blocksim
