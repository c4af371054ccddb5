// The picture `blocksim draw` makes, before Graphviz: which boxes, ports, wires and clusters a
// loaded diagram becomes, and the key parameters printed in a box.

#include "apps/diagram_graph.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "apps/key_parameters.h"
#include "blocks/standard_blocks.h"
#include "core/loader/diagram_loader.h"
#include "tests/cli/cli_fixture.h"

namespace blocksim {
namespace {

DiagramGraph Fig4Graph(int depth) {
  const LoadedFile loaded_file = LoadDiagram(
      test_support::SourceDir() + "/diagrams/paper/fig4_disturbance.xml", StandardBlocks());
  return BuildDiagramGraph(loaded_file, StandardBlocks(), depth);
}

const GraphNode& Node(const DiagramGraph& graph, const std::string& id) {
  const auto node = std::find_if(graph.nodes.begin(), graph.nodes.end(),
                                 [&](const GraphNode& n) { return n.id == id; });
  if (node == graph.nodes.end()) throw std::runtime_error("no node " + id);
  return *node;
}

int IndexOf(const DiagramGraph& graph, const std::string& id) {
  return static_cast<int>(&Node(graph, id) - graph.nodes.data());
}

// The edges from node `from` to node `to` as (from_port, to_port) pairs.
std::vector<std::pair<int, int>> Wires(const DiagramGraph& graph, const std::string& from,
                                       const std::string& to) {
  std::vector<std::pair<int, int>> wires;
  for (const GraphEdge& edge : graph.edges) {
    if (edge.from_node == IndexOf(graph, from) && edge.to_node == IndexOf(graph, to)) {
      wires.emplace_back(edge.from_port, edge.to_port);
    }
  }
  return wires;
}

TEST(DrawGraphTest, ClosedSubsystemsAreBoxesWithTheirBoundaryPorts) {
  const DiagramGraph graph = Fig4Graph(0);
  const GraphNode& drive = Node(graph, "nleso_drive");
  EXPECT_EQ(drive.kind, GraphNode::Kind::kSubsystem);
  EXPECT_EQ(drive.inputs, (std::vector<std::string>{"v", "T_ext"}));
  EXPECT_EQ(drive.outputs, (std::vector<std::string>{"y", "y_measured", "v_applied", "x2", "x3"}));
  EXPECT_TRUE(drive.type.ends_with("models/pmdc_drive.xml")) << drive.type;
  // nleso_drive.v_applied -> nleso.u_applied: output 2 to input 2 (r, y, u_applied).
  EXPECT_EQ(Wires(graph, "nleso_drive", "nleso"),
            (std::vector<std::pair<int, int>>{{1, 1}, {2, 2}}));
  EXPECT_TRUE(graph.clusters.empty());
}

TEST(DrawGraphTest, OpenSubsystemsWireThroughTheirPortNodes) {
  const DiagramGraph graph = Fig4Graph(kAllLevels);
  ASSERT_EQ(graph.clusters.size(), 4u);
  EXPECT_EQ(graph.clusters[0].id, "nleso");
  EXPECT_TRUE(graph.clusters[0].file.ends_with("models/eadrc_nleso.xml")) << graph.clusters[0].file;
  const GraphNode& r = Node(graph, "nleso.r");
  EXPECT_EQ(r.kind, GraphNode::Kind::kInport);
  EXPECT_EQ(r.cluster, 0);
  EXPECT_EQ(Node(graph, "nleso.u").kind, GraphNode::Kind::kOutport);
  // Outside: ref.y -> nleso's inport r; inside: r -> sond.r.
  EXPECT_EQ(Wires(graph, "ref", "nleso.r"), (std::vector<std::pair<int, int>>{{0, -1}}));
  EXPECT_EQ(Wires(graph, "nleso.r", "nleso/sond"), (std::vector<std::pair<int, int>>{{-1, 0}}));
  // Subsystem to subsystem: nleso's outport u -> nleso_drive's inport v.
  EXPECT_EQ(Wires(graph, "nleso.u", "nleso_drive.v"), (std::vector<std::pair<int, int>>{{-1, -1}}));
  EXPECT_EQ(Node(graph, "nleso/eso").cluster, 0);
}

TEST(DrawGraphTest, VectorWiresAreLabelledWithTheirWidth) {
  const DiagramGraph graph = Fig4Graph(kAllLevels);
  int labelled = 0;
  for (const GraphEdge& edge : graph.edges) {
    if (edge.label.empty()) continue;
    ++labelled;
    EXPECT_EQ(edge.label, "[3]");
    const std::string& from = graph.nodes[edge.from_node].id;
    EXPECT_TRUE(from.ends_with("/eso") || from.ends_with(".xhat")) << from;
  }
  // Per controller the ESO's xhat feeds the feedback, the law and the outport xhat.
  EXPECT_EQ(labelled, 2 * 3);
}

TEST(DrawGraphTest, ASubsystemOutputHasTheWidthOfWhatDrivesItInside) {
  test_support::ScratchDir dir;
  dir.Write("pair.xml", R"(<model name="pair">
  <ports><inport name="a"/><outport name="y"/></ports>
  <blocks><block name="mux" type="Mux"/></blocks>
  <connections>
    <connect from="a" to="mux.u1"/><connect from="a" to="mux.u2"/><connect from="mux.y" to="y"/>
  </connections>
</model>)");
  const std::string file = dir.Write("top.xml", R"(<diagram name="top">
  <blocks>
    <block name="one" type="Constant" value="1"/>
    <block name="pair" type="model" src="pair.xml"/>
    <block name="gain" type="Gain" width="2"/>
  </blocks>
  <connections><connect from="one.y" to="pair.a"/><connect from="pair.y" to="gain.u"/></connections>
</diagram>)");
  const LoadedFile loaded_file = LoadDiagram(file, StandardBlocks());
  const DiagramGraph closed = BuildDiagramGraph(loaded_file, StandardBlocks(), 0);
  ASSERT_EQ(closed.edges.size(), 2u);
  EXPECT_EQ(closed.edges[0].label, "");
  EXPECT_EQ(closed.edges[1].label, "[2]");
  const DiagramGraph open = BuildDiagramGraph(loaded_file, StandardBlocks());
  for (const GraphEdge& edge : open.edges) {
    const bool after_mux =
        open.nodes[edge.from_node].id == "pair/mux" || open.nodes[edge.from_node].id == "pair.y";
    EXPECT_EQ(edge.label, after_mux ? "[2]" : "") << open.nodes[edge.from_node].id;
  }
}

TEST(DrawGraphTest, LeafBoxesShowTypeAndKeyParameters) {
  const DiagramGraph graph = Fig4Graph(kAllLevels);
  const GraphNode& load = Node(graph, "load");
  EXPECT_EQ(load.type, "Step");
  EXPECT_EQ(load.details, (std::vector<std::string>{"time=5", "after=2"}));
  const GraphNode& eso = Node(graph, "nleso/eso");
  // Required parameters have no default, so they always show: the first three, then a count.
  EXPECT_EQ(eso.details,
            (std::vector<std::string>{"w0=35", "b0=1.755", "x0=[0.5 0 0]", "+5 more"}));
  EXPECT_EQ(eso.inputs, (std::vector<std::string>{"y", "u"}));
  EXPECT_EQ(eso.outputs, (std::vector<std::string>{"xhat"}));
  EXPECT_EQ(Node(graph, "leso/inlsef").details,
            (std::vector<std::string>{"k11=1.764", "k12=0.7195", "k21=0.7622", "+5 more"}));
  EXPECT_EQ(Node(graph, "nleso/inlsef").details,
            (std::vector<std::string>{"k11=1.956", "k12=1.222", "k21=0.5023", "+5 more"}));
}

TEST(DrawKeyParametersTest, ShowsWhatDiffersFromTheDefaultsUpToALimit) {
  auto number = [](std::string name, std::optional<double> default_value) {
    ParameterSpec spec;
    spec.name = std::move(name);
    if (default_value) spec.default_value = *default_value;
    return spec;
  };
  BlockType type;
  type.name = "T";
  type.parameters = {number("a", 1.0), number("b", 1.0), number("c", 1.0),
                     number("d", std::nullopt), number("e", 1.0)};
  const Parameters all_set{{"a", 2.0}, {"b", 1.0}, {"c", 3.0}, {"d", 4.0}, {"e", 5.0}};
  EXPECT_EQ(KeyParameters(all_set, type),
            (std::vector<std::string>{"a=2", "c=3", "d=4", "+1 more"}));
  EXPECT_EQ(KeyParameters(all_set, type, 4),
            (std::vector<std::string>{"a=2", "c=3", "d=4", "e=5"}));
  EXPECT_TRUE(KeyParameters({{"a", 1.0}, {"b", 1.0}}, type).empty());
}

TEST(DrawKeyParametersTest, ValuesAreShort) {
  EXPECT_EQ(ShortValue(1.1882 / (0.82 * 0.2752 * 3), ParameterKind::kNumber), "1.755");
  EXPECT_EQ(ShortValue(1e-4, ParameterKind::kNumber), "0.0001");
  EXPECT_EQ(ShortValue(123456789.0, ParameterKind::kInteger), "123456789");
  EXPECT_EQ(ShortValue(std::vector<double>{0.5, 0, 0}, ParameterKind::kVector), "[0.5 0 0]");
  EXPECT_EQ(ShortValue(std::vector<double>{1, 2, 3, 4, 5}, ParameterKind::kVector),
            "[1 2 3 4 ...]");
  EXPECT_EQ(ShortValue(std::string("+-"), ParameterKind::kText), "+-");
}

}  // namespace
}  // namespace blocksim
