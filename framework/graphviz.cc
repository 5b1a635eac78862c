#include "framework/graphviz.h"

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/graphviz.hpp>
#include <boost/graph/subgraph.hpp>
#include <map>
#include <sstream>

#include "framework/diagram.h"
#include "framework/leaf_system.h"
#include "framework/program.h"

namespace blocksim {

namespace {

using Attributes = std::map<std::string, std::string>;
using Graph = boost::subgraph<boost::adjacency_list<
    boost::vecS, boost::vecS, boost::directedS,
    boost::property<boost::vertex_attribute_t, Attributes>,
    boost::property<boost::edge_index_t, int, boost::property<boost::edge_attribute_t, Attributes>>,
    boost::property<
        boost::graph_name_t, std::string,
        boost::property<boost::graph_graph_attribute_t, Attributes,
                        boost::property<boost::graph_vertex_attribute_t, Attributes,
                                        boost::property<boost::graph_edge_attribute_t,
                                                        Attributes>>>>>>;

// Record labels treat these characters as syntax.
std::string EscapeRecord(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (std::string("{}|<> \"").find(c) != std::string::npos) out += '\\';
    out += c;
  }
  return out;
}

std::string PortList(const char* prefix, int n, auto name_of) {
  std::string cells;
  for (int i = 0; i < n; ++i) {
    cells += (i ? "|" : "") + std::string("<") + prefix + std::to_string(i) + ">" +
             EscapeRecord(name_of(i));
  }
  return cells;
}

class Drawer {
 public:
  explicit Drawer(const System& system) : system_(system), program_(system.program()) {}

  std::string Draw() {
    boost::get_property(graph_, boost::graph_name) = "blocksim";
    boost::get_property(graph_, boost::graph_graph_attribute)["rankdir"] = "LR";
    boost::get_property(graph_, boost::graph_graph_attribute)["label"] = system_.name();
    boost::get_property(graph_, boost::graph_vertex_attribute)["shape"] = "record";
    boost::get_property(graph_, boost::graph_vertex_attribute)["fontsize"] = "10";
    AddVertices(system_, graph_);
    AddEdges();
    std::ostringstream out;
    boost::write_graphviz(out, graph_);
    return out.str();
  }

 private:
  void AddVertices(const System& system, Graph& graph) {
    if (!system.is_diagram()) {
      const auto v = boost::add_vertex(graph);
      leaf_vertex_[&system] = graph.local_to_global(v);
      const std::string in = PortList("i", system.num_input_ports(),
                                      [&](int i) { return system.get_input_port(i).name(); });
      const std::string out = PortList("o", system.num_output_ports(),
                                       [&](int i) { return system.get_output_port(i).name(); });
      std::string label = "{";
      if (!in.empty()) label += "{" + in + "}|";
      label += EscapeRecord(system.name());
      if (!out.empty()) label += "|{" + out + "}";
      boost::put(boost::vertex_attribute, graph_, graph.local_to_global(v),
                 Attributes{{"label", label + "}"}});
      return;
    }
    const auto& diagram = static_cast<const Diagram&>(system);
    for (const auto& child : diagram.subsystems()) {
      if (child->is_diagram()) {
        Graph& cluster = graph.create_subgraph();
        boost::get_property(cluster, boost::graph_name) = "cluster_" + std::to_string(clusters_++);
        boost::get_property(cluster, boost::graph_graph_attribute)["label"] = child->name();
        AddVertices(*child, cluster);
      } else {
        AddVertices(*child, graph);
      }
    }
  }

  void Wire(std::size_t from, std::size_t to, const std::string& tail, const std::string& head) {
    auto [e, added] = boost::add_edge(from, to, graph_);
    Attributes& a = boost::get(boost::edge_attribute, graph_)[e];
    if (!tail.empty()) a["tailport"] = tail;
    if (!head.empty()) a["headport"] = head;
  }

  void AddEdges() {
    // Each signal segment is written by one leaf output or one of the system's own inputs.
    std::map<int, std::pair<std::size_t, std::string>> writer;
    for (int i = 0; i < system_.num_input_ports(); ++i) {
      const auto v = boost::add_vertex(graph_);
      boost::put(boost::vertex_attribute, graph_, v,
                 Attributes{{"label", system_.get_input_port(i).name()}, {"shape", "plaintext"}});
      writer[program_.inputs[i].begin] = {v, ""};
    }
    for (const auto& slot : program_.slots) {
      for (std::size_t k = 0; k < slot.outputs.size(); ++k) {
        writer[slot.outputs[k].begin] = {leaf_vertex_.at(slot.leaf), "o" + std::to_string(k)};
      }
    }
    for (const auto& slot : program_.slots) {
      for (std::size_t i = 0; i < slot.inputs.size(); ++i) {
        const auto& [from, tail] = writer.at(slot.inputs[i].begin);
        Wire(from, leaf_vertex_.at(slot.leaf), tail, "i" + std::to_string(i));
      }
    }
    for (int i = 0; i < system_.num_output_ports(); ++i) {
      const auto v = boost::add_vertex(graph_);
      boost::put(boost::vertex_attribute, graph_, v,
                 Attributes{{"label", system_.get_output_port(i).name()}, {"shape", "plaintext"}});
      const auto& [from, tail] = writer.at(program_.outputs[i].begin);
      Wire(from, v, tail, "");
    }
  }

  const System& system_;
  const Program& program_;
  Graph graph_;
  std::map<const System*, std::size_t> leaf_vertex_;
  int clusters_ = 0;
};

}  // namespace

std::string MakeGraphviz(const System& system) { return Drawer(system).Draw(); }

}  // namespace blocksim
