#include "apps/diagram_labels.h"

#include <vector>

namespace blocksim {
namespace {

constexpr const char* kPortColor = "#1f5f99";
constexpr const char* kTypeColor = "#555555";
constexpr const char* kBlockFill = "#ffffff";
constexpr const char* kSubsystemFill = "#e3eefa";

std::string Font(const std::string& text, int size, const char* color = nullptr) {
  std::string open = "<FONT POINT-SIZE=\"" + std::to_string(size) + "\"";
  if (color) open += std::string(" COLOR=\"") + color + "\"";
  return open + ">" + EscapeHtml(text) + "</FONT>";
}

// One column of port cells. The outer table has no padding, so a cell's outer side is the box's
// border and an edge ends on it.
std::string PortColumn(const std::vector<std::string>& names, std::string (*id)(int),
                       const char* align) {
  std::string rows;
  for (size_t i = 0; i < names.size(); ++i) {
    rows += "<TR><TD PORT=\"" + id(static_cast<int>(i)) + "\" ALIGN=\"" + align + "\">" +
            Font(names[i], 9, kPortColor) + "</TD></TR>";
  }
  return "<TD><TABLE BORDER=\"0\" CELLBORDER=\"0\" CELLSPACING=\"0\" CELLPADDING=\"4\">" + rows +
         "</TABLE></TD>";
}

}  // namespace

std::string InputPortId(int index) { return "i" + std::to_string(index); }
std::string OutputPortId(int index) { return "o" + std::to_string(index); }

std::string NodeLabel(const GraphNode& node) {
  const bool subsystem = node.kind == GraphNode::Kind::kSubsystem;
  // Graphviz spaces <BR/> lines by their font sizes only, so the bold name's '_' would cross out
  // the type below it; a thin empty line keeps them apart. (A nested table of lines would be
  // stretched to the height of the port columns.)
  std::string middle = "<B>" + EscapeHtml(node.name) + "</B><BR/>" + Font(" ", 3) + "<BR/>" +
                       Font(node.type, 10, kTypeColor);
  for (const std::string& line : node.details) middle += "<BR/>" + Font(line, 9);
  std::string row;
  if (!node.inputs.empty()) row += PortColumn(node.inputs, InputPortId, "LEFT");
  row += "<TD CELLPADDING=\"5\">" + middle + "</TD>";
  if (!node.outputs.empty()) row += PortColumn(node.outputs, OutputPortId, "RIGHT");
  return std::string("<TABLE BORDER=\"") + (subsystem ? "2" : "1") +
         "\" CELLBORDER=\"0\" CELLSPACING=\"0\" CELLPADDING=\"0\" STYLE=\"ROUNDED\" BGCOLOR=\"" +
         (subsystem ? kSubsystemFill : kBlockFill) + "\"><TR>" + row + "</TR></TABLE>";
}

std::string ClusterLabel(const GraphCluster& cluster) {
  return "<B>" + EscapeHtml(cluster.name) + "</B>  " + Font(cluster.file, 9, kTypeColor);
}

std::string EscapeHtml(const std::string& text) {
  std::string escaped;
  for (const char c : text) {
    switch (c) {
      case '&':
        escaped += "&amp;";
        break;
      case '<':
        escaped += "&lt;";
        break;
      case '>':
        escaped += "&gt;";
        break;
      case '"':
        escaped += "&quot;";
        break;
      default:
        escaped += c;
    }
  }
  return escaped;
}

}  // namespace blocksim
