#include "apps/graphviz_render.h"

#include <cgraph.h>
#include <gvc.h>

#include <memory>
#include <sstream>

#include "apps/diagram_labels.h"
#include "core/base/errors.h"

namespace blocksim {
namespace {

constexpr const char* kFont = "DejaVu Sans";

// cgraph 2.42 takes char* for strings it only reads.
char* Chars(const std::string& text) { return const_cast<char*>(text.c_str()); }

void Set(void* object, const std::string& name, const std::string& value) {
  agsafeset(object, Chars(name), Chars(value), Chars(""));
}

void SetHtml(Agraph_t* root, void* object, const std::string& name, const std::string& html) {
  agsafeset(object, Chars(name), agstrdup_html(root, Chars(html)), Chars(""));
}

// Graphviz reports through a process-wide handler; while one of these lives, its messages are
// collected here instead of going to stderr.
class GraphvizMessages {
 public:
  GraphvizMessages() : previous_(agseterrf(&Collect)) { text_ = &collected_; }
  ~GraphvizMessages() {
    agseterrf(previous_);
    text_ = nullptr;
  }
  GraphvizMessages(const GraphvizMessages&) = delete;
  GraphvizMessages& operator=(const GraphvizMessages&) = delete;

  std::vector<std::string> Lines() const {
    std::vector<std::string> lines;
    std::istringstream in(collected_);
    for (std::string line; std::getline(in, line);) {
      if (!line.empty()) lines.push_back(line);
    }
    return lines;
  }

 private:
  // Called with pieces of a message ("Warning", ": ", the text).
  static int Collect(char* piece) {
    if (text_) *text_ += piece;
    return 0;
  }

  static inline std::string* text_ = nullptr;
  agusererrf previous_;
  std::string collected_;
};

void Fail(const std::string& what, const GraphvizMessages& messages) {
  std::string text = "Graphviz could not " + what;
  for (const std::string& line : messages.Lines()) text += "; " + line;
  throw Error({}, text);
}

struct GraphClose {
  void operator()(Agraph_t* graph) const { agclose(graph); }
};
struct ContextFree {
  void operator()(GVC_t* context) const { gvFreeContext(context); }
};

// One Graphviz context for the process, made at its first drawing; gvContext() loads the
// installed plugins (the config6 file): dot layout, SVG and cairo PNG. Graphviz 2.42's pango
// plugin remembers the last font it measured by a pointer to the font name the context owns,
// so a drawing made after an earlier context was freed would read freed memory (AddressSanitizer
// found it in a process that draws twice).
GVC_t* ProcessContext() {
  static const std::unique_ptr<GVC_t, ContextFree> context(gvContext());
  return context.get();
}

void StyleGraph(Agraph_t* root, const DiagramGraph& graph) {
  agattr(root, AGRAPH, Chars("rankdir"), Chars("LR"));
  agattr(root, AGRAPH, Chars("bgcolor"), Chars("white"));
  agattr(root, AGRAPH, Chars("fontname"), Chars(kFont));
  agattr(root, AGRAPH, Chars("nodesep"), Chars("0.35"));
  agattr(root, AGRAPH, Chars("ranksep"), Chars("0.8"));
  agattr(root, AGRAPH, Chars("pad"), Chars("0.2"));
  agattr(root, AGRAPH, Chars("labelloc"), Chars("t"));
  agattr(root, AGRAPH, Chars("labeljust"), Chars("l"));
  Set(root, "label", graph.title);
  Set(root, "fontsize", "14");
  agattr(root, AGNODE, Chars("fontname"), Chars(kFont));
  agattr(root, AGNODE, Chars("shape"), Chars("plain"));
  agattr(root, AGEDGE, Chars("fontname"), Chars(kFont));
  agattr(root, AGEDGE, Chars("fontsize"), Chars("8"));
  agattr(root, AGEDGE, Chars("color"), Chars("#455a64"));
  agattr(root, AGEDGE, Chars("arrowsize"), Chars("0.6"));
}

std::vector<Agraph_t*> AddClusters(Agraph_t* root, const DiagramGraph& graph) {
  std::vector<Agraph_t*> clusters;
  for (const GraphCluster& cluster : graph.clusters) {
    Agraph_t* parent = cluster.parent < 0 ? root : clusters[cluster.parent];
    // dot draws a subgraph as a box only when its name starts with "cluster".
    Agraph_t* subgraph = agsubg(parent, Chars("cluster " + cluster.id), 1);
    SetHtml(root, subgraph, "label", ClusterLabel(cluster));
    Set(subgraph, "fontsize", "11");
    Set(subgraph, "style", "rounded,filled");
    Set(subgraph, "fillcolor", cluster.parent < 0 ? "#f4f6f8" : "#e8ecf0");
    Set(subgraph, "color", "#8a9bab");
    clusters.push_back(subgraph);
  }
  return clusters;
}

std::vector<Agnode_t*> AddNodes(Agraph_t* root, const DiagramGraph& graph,
                                const std::vector<Agraph_t*>& clusters) {
  std::vector<Agnode_t*> nodes;
  for (const GraphNode& node : graph.nodes) {
    Agnode_t* n = agnode(node.cluster < 0 ? root : clusters[node.cluster], Chars(node.id), 1);
    if (node.kind == GraphNode::Kind::kInport || node.kind == GraphNode::Kind::kOutport) {
      // A subsystem's port: a small pill where the outside wire meets the inside one.
      Set(n, "shape", "box");
      Set(n, "style", "rounded,filled");
      Set(n, "fillcolor", "#fff4dc");
      Set(n, "color", "#b08a3e");
      Set(n, "fontsize", "9");
      Set(n, "width", "0.3");
      Set(n, "height", "0.25");
      Set(n, "margin", "0.06,0.02");
      Set(n, "label", node.name);
    } else {
      SetHtml(root, n, "label", NodeLabel(node));
    }
    nodes.push_back(n);
  }
  return nodes;
}

// A cluster's inports in one column at its left, its outports in one at its right.
void AlignPorts(const DiagramGraph& graph, const std::vector<Agraph_t*>& clusters,
                const std::vector<Agnode_t*>& nodes) {
  for (size_t c = 0; c < clusters.size(); ++c) {
    for (const GraphNode::Kind kind : {GraphNode::Kind::kInport, GraphNode::Kind::kOutport}) {
      const bool inports = kind == GraphNode::Kind::kInport;
      Agraph_t* column = agsubg(
          clusters[c], Chars((inports ? "inports " : "outports ") + graph.clusters[c].id), 1);
      Set(column, "rank", inports ? "min" : "max");
      for (size_t n = 0; n < nodes.size(); ++n) {
        if (graph.nodes[n].kind == kind && graph.nodes[n].cluster == static_cast<int>(c)) {
          agsubnode(column, nodes[n], 1);
        }
      }
    }
  }
}

void AddEdges(Agraph_t* root, const DiagramGraph& graph, const std::vector<Agnode_t*>& nodes) {
  for (const GraphEdge& edge : graph.edges) {
    // Compass points keep wires leaving on the right and arriving on the left, as drawn.
    const std::string tail_port = edge.from_port < 0 ? "e" : OutputPortId(edge.from_port) + ":e";
    const std::string head_port = edge.to_port < 0 ? "w" : InputPortId(edge.to_port) + ":w";
    Agnode_t* tail = nodes[edge.from_node];
    Agnode_t* head = nodes[edge.to_node];
    // A loop's returning wire is laid out from its destination to its source and drawn with the
    // arrow at its tail, so that it does not turn the signal flow around.
    Agedge_t* e =
        edge.feedback ? agedge(root, head, tail, nullptr, 1) : agedge(root, tail, head, nullptr, 1);
    Set(e, "tailport", edge.feedback ? head_port : tail_port);
    Set(e, "headport", edge.feedback ? tail_port : head_port);
    if (edge.feedback) Set(e, "dir", "back");
    if (!edge.label.empty()) Set(e, "label", edge.label);
  }
}

}  // namespace

std::vector<std::string> RenderWithGraphviz(const DiagramGraph& graph, const std::string& format,
                                            const std::string& path) {
  GraphvizMessages messages;
  GVC_t* context = ProcessContext();
  const std::unique_ptr<Agraph_t, GraphClose> root(agopen(Chars("diagram"), Agdirected, nullptr));
  StyleGraph(root.get(), graph);
  const std::vector<Agraph_t*> clusters = AddClusters(root.get(), graph);
  const std::vector<Agnode_t*> nodes = AddNodes(root.get(), graph, clusters);
  AlignPorts(graph, clusters, nodes);
  AddEdges(root.get(), graph, nodes);
  if (gvLayout(context, root.get(), "dot") != 0) Fail("lay out the diagram", messages);
  const int rendered = gvRenderFilename(context, root.get(), format.c_str(), path.c_str());
  gvFreeLayout(context, root.get());
  if (rendered != 0) Fail("write the " + format + " image", messages);
  return messages.Lines();
}

}  // namespace blocksim
