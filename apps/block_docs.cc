#include "apps/block_docs.h"

#include <algorithm>
#include <memory>
#include <sstream>

#include "core/base/errors.h"
#include "core/base/numbers.h"

namespace blocksim {
namespace {

// The registered types by category, in the order of AllBlockCategories(); empty categories are
// left out.
std::vector<std::pair<BlockCategory, std::vector<const BlockType*>>> ByCategory(
    const BlockRegistry& registry) {
  std::vector<std::pair<BlockCategory, std::vector<const BlockType*>>> groups;
  for (BlockCategory category : AllBlockCategories()) {
    std::vector<const BlockType*> types;
    for (const BlockType* type : registry.All()) {
      if (type->category == category) types.push_back(type);
    }
    if (!types.empty()) groups.emplace_back(category, std::move(types));
  }
  return groups;
}

struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};

std::string EscapeMarkdownCell(const std::string& text) {
  std::string escaped;
  for (char c : text) {
    if (c == '|') escaped += '\\';
    escaped += c == '\n' ? ' ' : c;
  }
  return escaped;
}

std::string FormatTable(const Table& table, DocStyle style, const std::string& indent) {
  std::ostringstream out;
  if (style == DocStyle::kMarkdown) {
    auto row = [&](const std::vector<std::string>& cells) {
      out << '|';
      for (const std::string& cell : cells) out << ' ' << EscapeMarkdownCell(cell) << " |";
      out << '\n';
    };
    row(table.header);
    out << '|';
    for (size_t i = 0; i < table.header.size(); ++i) out << "---|";
    out << '\n';
    for (const auto& cells : table.rows) row(cells);
    return out.str();
  }
  std::vector<size_t> widths(table.header.size());
  for (size_t i = 0; i < widths.size(); ++i) {
    widths[i] = table.header[i].size();
    for (const auto& cells : table.rows) widths[i] = std::max(widths[i], cells[i].size());
  }
  auto row = [&](const std::vector<std::string>& cells) {
    std::string line = indent;
    for (size_t i = 0; i < cells.size(); ++i) {
      line += cells[i];
      if (i + 1 < cells.size()) line += std::string(widths[i] - cells[i].size() + 2, ' ');
    }
    out << line.substr(0, line.find_last_not_of(' ') + 1) << '\n';
  };
  row(table.header);
  for (const auto& cells : table.rows) row(cells);
  return out.str();
}

std::string Join(const std::vector<std::string>& items, const std::string& separator) {
  std::string joined;
  for (const std::string& item : items) joined += (joined.empty() ? "" : separator) + item;
  return joined;
}

// GitHub's anchor for a "### Name" heading.
std::string Lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

std::string Feedthrough(const Block& block, const OutputPort& port) {
  std::vector<std::string> inputs;
  for (int i = 0; i < block.num_inputs(); ++i) {
    if (port.feedthrough.all() || port.feedthrough.DependsOn(i)) {
      inputs.push_back(block.input_port(i).name);
    }
  }
  return inputs.empty() ? "none" : Join(inputs, ", ");
}

Table PortTable(const Block& block) {
  Table table{{"port", "direction", "width", "unit", "feedthrough from"}, {}};
  for (int i = 0; i < block.num_inputs(); ++i) {
    const InputPort& port = block.input_port(i);
    table.rows.push_back({port.name, "input", std::to_string(port.width), port.unit, ""});
  }
  for (int i = 0; i < block.num_outputs(); ++i) {
    const OutputPort& port = block.output_port(i);
    table.rows.push_back(
        {port.name, "output", std::to_string(port.width), port.unit, Feedthrough(block, port)});
  }
  return table;
}

std::string StateNames(const std::vector<std::string>& names, int size) {
  std::string text = std::to_string(size);
  if (!names.empty()) text += " (" + Join(names, ", ") + ")";
  return text;
}

std::vector<std::string> StateLines(const Block& block) {
  std::vector<std::string> lines;
  lines.push_back("continuous states: " + (block.continuous_state_size() == 0
                                               ? std::string("none")
                                               : StateNames(block.continuous_state_names(),
                                                            block.continuous_state_size())));
  std::string discrete = "discrete states: ";
  if (block.discrete_state_size() == 0) {
    discrete += "none";
  } else {
    const SampleTime& sample = block.sample_time();
    discrete += StateNames(block.discrete_state_names(), block.discrete_state_size()) +
                ", sampled every " + FormatNumber(sample.period) + " s";
    if (sample.offset != 0) discrete += " from " + FormatNumber(sample.offset) + " s";
  }
  lines.push_back(discrete);
  lines.push_back("zero crossings: " + (block.num_zero_crossings() == 0
                                            ? std::string("none")
                                            : std::to_string(block.num_zero_crossings())));
  return lines;
}

// The rule reads as a predicate ("must be positive and finite"); under the column "must be" it
// is shown without those words.
std::string RuleCell(const std::string& rule) {
  const std::string prefix = "must be ";
  return rule.starts_with(prefix) ? rule.substr(prefix.size()) : rule;
}

Table ParameterSpecTable(const BlockType& type) {
  Table table{{"parameter", "kind", "default", "unit", "must be", "tunable", "description"}, {}};
  for (const ParameterSpec& spec : type.parameters) {
    table.rows.push_back({spec.name, ToString(spec.kind),
                          spec.default_value ? ToString(*spec.default_value) : "required",
                          spec.unit, RuleCell(spec.rule), spec.tunable ? "yes" : "no", spec.help});
  }
  return table;
}

// "w0 = 35, b0 = 1.75512".
std::string ExampleLine(const Parameters& example) {
  std::vector<std::string> values;
  for (const auto& [name, value] : example.entries())
    values.push_back(name + " = " + ToString(value));
  return Join(values, ", ");
}

std::string RequiredParameters(const BlockType& type) {
  std::vector<std::string> names;
  for (const ParameterSpec& spec : type.parameters) {
    if (!spec.default_value) names.push_back(spec.name);
  }
  return Join(names, ", ");
}

}  // namespace

std::string ListBlockTypes(const BlockRegistry& registry) {
  Table table{{"type", "category", "summary"}, {}};
  for (const auto& [category, types] : ByCategory(registry)) {
    for (const BlockType* type : types) {
      table.rows.push_back({type->name, ToString(category), type->summary});
    }
  }
  return FormatTable(table, DocStyle::kText, "");
}

std::string DescribeBlockType(const BlockType& type, DocStyle style) {
  const bool markdown = style == DocStyle::kMarkdown;
  const std::string indent = markdown ? "" : "  ";
  std::ostringstream out;
  auto heading = [&](const std::string& title) {
    out << '\n' << (markdown ? "**" + title + "**\n\n" : title + ":\n");
  };
  if (markdown) {
    out << "### " << type.name << "\n\n" << type.summary << '\n';
  } else {
    out << type.name << " (" << ToString(type.category) << ")\n" << indent << type.summary << '\n';
  }

  if (!type.equations.empty()) {
    heading("Equations");
    if (markdown) out << "```text\n";
    std::istringstream lines(type.equations);
    for (std::string line; std::getline(lines, line);) out << indent << line << '\n';
    if (markdown) out << "```\n";
  }

  std::unique_ptr<Block> block;
  std::string why_not;
  try {
    block = type.make(BlockRegistry::Complete(type, type.example));
  } catch (const Error& error) {
    why_not = error.message();
  }
  if (block) {
    heading(type.example.entries().empty() ? "Ports (with the default parameters)"
                                           : "Ports (with the example parameters)");
    out << FormatTable(PortTable(*block), style, indent);
    heading("States");
    for (const std::string& line : StateLines(*block)) {
      out << (markdown ? "- " : indent) << line << '\n';
    }
  } else {
    const std::string required = RequiredParameters(type);
    heading("Ports");
    out << indent << "The ports and states depend on the parameters"
        << (required.empty() ? " (" + why_not + ")" : " (required: " + required + ")") << ".\n";
  }

  heading("Parameters");
  if (type.parameters.empty()) {
    out << indent << "none\n";
  } else {
    out << FormatTable(ParameterSpecTable(type), style, indent);
  }

  if (!type.example.entries().empty()) {
    heading("Example");
    out << indent << (markdown ? "`" + ExampleLine(type.example) + "`" : ExampleLine(type.example))
        << '\n';
  }
  return out.str();
}

std::string BlocksMarkdown(const BlockRegistry& registry) {
  std::ostringstream out;
  out << "# Block reference\n\n"
         "Generated from the block registry by `blocksim blocks --markdown`; do not edit by "
         "hand.\n"
         "After changing a block, regenerate it with `cmake --build <build dir> --target "
         "blocks_doc`.\n\n"
         "Ports and states are those of a block built with its example parameters (its defaults "
         "where it\n"
         "has no example); widths that follow a parameter change with it. \"Feedthrough from\" "
         "lists the\n"
         "inputs an output reads at the same instant: an output with none depends on the block's "
         "state\n"
         "only. A parameter whose default is \"required\" has no neutral value and must be given; "
         "\"must be\"\n"
         "is the rule its value obeys; a tunable parameter may change from run to run without a "
         "new\n"
         "compile. The example gives working values for the required parameters.\n";
  const auto groups = ByCategory(registry);
  out << "\n## Contents\n\n";
  for (const auto& [category, types] : groups) {
    std::vector<std::string> names;
    for (const BlockType* type : types)
      names.push_back("[" + type->name + "](#" + Lower(type->name) + ")");
    out << "- " << ToString(category) << ": " << Join(names, ", ") << '\n';
  }
  for (const auto& [category, types] : groups) {
    out << "\n## " << ToString(category) << '\n';
    for (const BlockType* type : types)
      out << '\n' << DescribeBlockType(*type, DocStyle::kMarkdown);
  }
  return out.str();
}

}  // namespace blocksim
