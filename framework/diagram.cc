#include "framework/diagram.h"

#include <algorithm>
#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/depth_first_search.hpp>
#include <boost/graph/topological_sort.hpp>
#include <stdexcept>

#include "framework/leaf_system.h"
#include "framework/program.h"
#include "framework/random.h"

namespace blocksim {

Diagram::~Diagram() {
  for (const auto& s : subsystems_) s->parent_ = nullptr;
}

const System& Diagram::GetSubsystemByName(std::string_view name) const {
  std::string names;
  for (const auto& s : subsystems_) {
    if (s->name() == name) return *s;
    names += (names.empty() ? "" : ", ") + s->name();
  }
  ThrowInvalid("has no subsystem '" + std::string(name) + "' (it has: " + names + ")");
}

const OutputPort* Diagram::GetSource(const InputPort& input) const {
  auto it = connections_.find(&input);
  return it == connections_.end() ? nullptr : it->second;
}

int Diagram::GetExportingInput(const InputPort& input) const {
  auto it = exporting_input_.find(&input);
  return it == exporting_input_.end() ? -1 : it->second;
}

namespace {

// The dependency graph: one vertex per leaf output port; an edge src -> dst when dst is
// direct-feedthrough on an input that src drives. A cycle is an algebraic loop.
struct Feed {
  const InputPort* input;
};
using DependencyGraph =
    boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS, boost::no_property, Feed>;
using Vertex = boost::graph_traits<DependencyGraph>::vertex_descriptor;
using Edge = boost::graph_traits<DependencyGraph>::edge_descriptor;

struct FoundCycle {
  Edge back_edge;
};

struct CycleFinder : boost::default_dfs_visitor {
  std::vector<Edge>* tree_parent;
  void tree_edge(Edge e, const DependencyGraph& g) const { (*tree_parent)[boost::target(e, g)] = e; }
  void back_edge(Edge e, const DependencyGraph&) const { throw FoundCycle{e}; }
};

class Flattener {
 public:
  Flattener(const Diagram& root, Program& p) : root_(root), p_(p) {}

  void Run() {
    for (int i = 0; i < root_.num_input_ports(); ++i) {
      p_.inputs.push_back({p_.num_signals, root_.get_input_port(i).size()});
      p_.num_signals += root_.get_input_port(i).size();
    }
    AddLeaves(root_);
    for (auto& slot : p_.slots) {
      for (int i = 0; i < slot.leaf->num_input_ports(); ++i) {
        slot.inputs.push_back(ResolveInput(slot.leaf->get_input_port(i)));
      }
    }
    for (int i = 0; i < root_.num_output_ports(); ++i) {
      const auto [s, port] = ResolveOutput(root_.GetExportedOutput(i));
      p_.outputs.push_back(p_.slots[s].outputs[port]);
    }
    OrderOutputs();
  }

 private:
  void AddLeaves(const System& system) {
    if (system.is_diagram()) {
      for (const auto& child : static_cast<const Diagram&>(system).subsystems()) AddLeaves(*child);
      return;
    }
    const auto& leaf = static_cast<const LeafSystem&>(system);
    const int s = static_cast<int>(p_.slots.size());
    LeafSlot slot;
    slot.leaf = &leaf;
    slot.index = s;
    slot.stream = StreamId(leaf.path());
    slot.xc = {p_.num_continuous, leaf.num_continuous_states()};
    slot.xd = {p_.num_discrete, leaf.num_discrete_states()};
    p_.num_continuous += leaf.num_continuous_states();
    p_.num_discrete += leaf.num_discrete_states();
    for (int i = 0; i < leaf.num_output_ports(); ++i) {
      vertex_at_signal_[p_.num_signals] = num_vertices_ + i;
      slot.outputs.push_back({p_.num_signals, leaf.get_output_port(i).size()});
      p_.num_signals += leaf.get_output_port(i).size();
    }
    if (leaf.num_continuous_states() > 0) p_.continuous_slots.push_back(s);
    for (int e = 0; e < static_cast<int>(leaf.periodic_events().size()); ++e) {
      const auto& ev = leaf.periodic_events()[e];
      p_.events.push_back({s, e, ev.period_s, ev.offset_s});
    }
    if (leaf.initialization_update()) p_.initialization_slots.push_back(s);
    first_vertex_.push_back(num_vertices_);
    num_vertices_ += leaf.num_output_ports();
    p_.slot_of[&leaf] = s;
    p_.slots.push_back(std::move(slot));
  }

  // The leaf output port behind `out`, looking through nested diagrams' exported outputs.
  std::pair<int, int> ResolveOutput(const OutputPort& out) const {
    const OutputPort* port = &out;
    while (port->system().is_diagram()) {
      port = &static_cast<const Diagram&>(port->system()).GetExportedOutput(port->index());
    }
    return {p_.slot_of.at(&port->system()), port->index()};
  }

  // Where `in` reads from: a leaf output, or one of the root diagram's inputs.
  Segment ResolveInput(const InputPort& in) const {
    const InputPort* port = &in;
    while (true) {
      const Diagram* d = port->system().parent();
      if (const OutputPort* source = d->GetSource(*port)) {
        const auto [s, out] = ResolveOutput(*source);
        return p_.slots[s].outputs[out];
      }
      const int exported = d->GetExportingInput(*port);
      if (d == &root_) return p_.inputs[exported];
      port = &d->get_input_port(exported);
    }
  }

  // Reverse lookup of a signal segment to the leaf output that writes it (-1: root input).
  int VertexWriting(const Segment& seg) const {
    auto it = vertex_at_signal_.find(seg.begin);
    return it == vertex_at_signal_.end() ? -1 : it->second;
  }

  void OrderOutputs() {
    DependencyGraph g(num_vertices_);
    std::vector<std::pair<int, int>> vertex_port(num_vertices_);
    for (int s = 0; s < static_cast<int>(p_.slots.size()); ++s) {
      const LeafSystem& leaf = *p_.slots[s].leaf;
      for (int k = 0; k < leaf.num_output_ports(); ++k) {
        const int dst = first_vertex_[s] + k;
        vertex_port[dst] = {s, k};
        for (int i : leaf.feedthrough_inputs(k)) {
          const int src = VertexWriting(p_.slots[s].inputs[i]);
          if (src >= 0) boost::add_edge(src, dst, Feed{&leaf.get_input_port(i)}, g);
        }
      }
    }
    std::vector<Edge> tree_parent(num_vertices_);
    try {
      CycleFinder finder;
      finder.tree_parent = &tree_parent;
      boost::depth_first_search(g, boost::visitor(finder));
    } catch (const FoundCycle& found) {
      ThrowLoop(g, tree_parent, found.back_edge, vertex_port);
    }
    std::vector<Vertex> reversed;
    boost::topological_sort(g, std::back_inserter(reversed));
    std::vector<std::vector<int>> sources(num_vertices_);
    for (auto [e, end] = boost::edges(g); e != end; ++e) {
      sources[boost::target(*e, g)].push_back(static_cast<int>(boost::source(*e, g)));
    }
    // What the derivatives need, and what the events (and initialization updates) need.
    const std::vector<bool> needed = NeededBy(p_.continuous_slots, sources);
    std::vector<int> event_slots = p_.initialization_slots;
    for (const ScheduledEvent& ev : p_.events) event_slots.push_back(ev.slot);
    const std::vector<bool> needed_by_events = NeededBy(event_slots, sources);
    // An output varies between events if it reads time or continuous state, or reads an output
    // that varies.
    std::vector<bool> varies(num_vertices_, false);
    for (auto it = reversed.rbegin(); it != reversed.rend(); ++it) {
      const auto [s, k] = vertex_port[*it];
      bool v = p_.slots[s].leaf->output_reads_time_or_state(k);
      for (int u : sources[*it]) v = v || varies[u];
      varies[*it] = v;
      p_.output_order.push_back(vertex_port[*it]);
      if (needed_by_events[*it]) p_.event_order.push_back(vertex_port[*it]);
      if (needed[*it]) (v ? p_.derivative_order : p_.refresh_order).push_back(vertex_port[*it]);
    }
  }

  // The output vertices the inputs of `slots` read, and, through direct feedthrough, whatever
  // those read.
  std::vector<bool> NeededBy(const std::vector<int>& slots,
                             const std::vector<std::vector<int>>& sources) const {
    std::vector<bool> needed(num_vertices_, false);
    std::vector<int> stack;
    for (int s : slots) {
      for (const Segment& in : p_.slots[s].inputs) {
        const int v = VertexWriting(in);
        if (v >= 0 && !needed[v]) needed[v] = true, stack.push_back(v);
      }
    }
    while (!stack.empty()) {
      const int v = stack.back();
      stack.pop_back();
      for (int u : sources[v]) {
        if (!needed[u]) needed[u] = true, stack.push_back(u);
      }
    }
    return needed;
  }

  [[noreturn]] void ThrowLoop(const DependencyGraph& g, const std::vector<Edge>& tree_parent,
                              Edge back, const std::vector<std::pair<int, int>>& vertex_port) const {
    // The back edge u -> v closes the cycle v -> ... -> u -> v along DFS tree edges.
    std::vector<Edge> cycle{back};
    for (Vertex w = boost::source(back, g); w != boost::target(back, g);) {
      const Edge e = tree_parent[w];
      cycle.push_back(e);
      w = boost::source(e, g);
    }
    std::reverse(cycle.begin(), cycle.end());
    auto port_name = [&](Vertex v) {
      const auto [s, k] = vertex_port[v];
      return p_.slots[s].leaf->get_output_port(k).FullName();
    };
    std::string text = port_name(boost::source(cycle.front(), g));
    for (const Edge& e : cycle) {
      text += " -> " + g[e].input->FullName() + " => " + port_name(boost::target(e, g));
    }
    throw std::invalid_argument(
        "algebraic loop in diagram '" + root_.path() + "': " + text +
        " ('A -> B' is a connection, 'B => C' is direct feedthrough; break the loop with a "
        "block whose output depends only on its state, e.g. a ZeroOrderHold or an Integrator)");
  }

  const Diagram& root_;
  Program& p_;
  std::vector<int> first_vertex_;
  std::unordered_map<int, int> vertex_at_signal_;  // signal offset -> output vertex
  int num_vertices_ = 0;
};

}  // namespace

std::unique_ptr<Program> Diagram::Compile() const {
  auto p = std::make_unique<Program>();
  Flattener(*this, *p).Run();
  p->Finalize();
  return p;
}

}  // namespace blocksim
