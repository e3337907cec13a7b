#include "trajkit/core/frame_graph.hpp"

#include <algorithm>
#include <deque>

#include "trajkit/core/error.hpp"

namespace trajkit {

void FrameGraph::addFrame(const std::string& name) {
  if (name.empty()) throwBadInput("FrameGraph: a frame name must not be empty");
  if (hasFrame(name)) throwBadInput("FrameGraph: frame '" + name + "' already exists");
  addOrFind(name);
}

int FrameGraph::addOrFind(const std::string& name) {
  if (name.empty()) throwBadInput("FrameGraph: a frame name must not be empty");
  auto it = index_.find(name);
  if (it != index_.end()) return it->second;
  const int i = static_cast<int>(names_.size());
  names_.push_back(name);
  index_.emplace(name, i);
  incident_.emplace_back();
  return i;
}

int FrameGraph::require(const std::string& name) const {
  auto it = index_.find(name);
  if (it == index_.end()) {
    std::string known;
    for (const auto& n : names_) known += (known.empty() ? "" : ", ") + n;
    throwBadInput("FrameGraph: unknown frame '" + name + "' (known frames: " +
                  (known.empty() ? "none" : known) + ")");
  }
  return it->second;
}

void FrameGraph::addEdge(const std::string& parent, const std::string& child, Edge edge) {
  if (parent == child) throwBadInput("FrameGraph: an edge from '" + parent + "' to itself");
  if (hasFrame(parent) && hasFrame(child)) {
    const int p = index_.at(parent), c = index_.at(child);
    for (int e : incident_[p])
      if ((edges_[e].parent == p && edges_[e].child == c) ||
          (edges_[e].parent == c && edges_[e].child == p))
        throwBadInput("FrameGraph: frames '" + parent + "' and '" + child +
                      "' are already connected by an edge");
  }
  edge.parent = addOrFind(parent);
  edge.child = addOrFind(child);
  const int e = static_cast<int>(edges_.size());
  edges_.push_back(std::move(edge));
  incident_[edges_[e].parent].push_back(e);
  incident_[edges_[e].child].push_back(e);
}

void FrameGraph::addTransform(const std::string& parent, const std::string& child,
                              const Frame& T) {
  Edge edge;
  edge.constant = T;
  addEdge(parent, child, std::move(edge));
}

void FrameGraph::addTransform(const std::string& parent, const std::string& child,
                              TransformFunction T) {
  if (!T) throwBadInput("FrameGraph: empty transform function for '" + parent + "' -> '" +
                        child + "'");
  Edge edge;
  edge.function = std::move(T);
  addEdge(parent, child, std::move(edge));
}

void FrameGraph::setTransform(const std::string& parent, const std::string& child,
                              const Frame& T) {
  const int p = require(parent), c = require(child);
  for (int e : incident_[p]) {
    if (edges_[e].parent == p && edges_[e].child == c) {
      edges_[e].constant = T;
      edges_[e].function = nullptr;
      return;
    }
  }
  throwBadInput("FrameGraph: no edge '" + parent + "' -> '" + child + "' to set");
}

std::vector<int> FrameGraph::pathIndices(int from, int to) const {
  // Breadth-first search: the path with the fewest edges (fewest roundings).
  std::vector<int> previous(names_.size(), -1);
  std::deque<int> queue{from};
  previous[from] = from;
  while (!queue.empty() && previous[to] < 0) {
    const int n = queue.front();
    queue.pop_front();
    for (int e : incident_[n]) {
      const int m = edges_[e].parent == n ? edges_[e].child : edges_[e].parent;
      if (previous[m] < 0) {
        previous[m] = n;
        queue.push_back(m);
      }
    }
  }
  if (previous[to] < 0)
    throwBadInput("FrameGraph: no path from frame '" + names_[from] + "' to frame '" +
                  names_[to] + "' (they are in unconnected parts of the graph)");
  std::vector<int> nodes{to};
  while (nodes.back() != from) nodes.push_back(previous[nodes.back()]);
  std::reverse(nodes.begin(), nodes.end());
  return nodes;
}

std::vector<std::string> FrameGraph::path(const std::string& from, const std::string& to) const {
  std::vector<std::string> out;
  for (int i : pathIndices(require(from), require(to))) out.push_back(names_[i]);
  return out;
}

Frame FrameGraph::transform(const std::string& from, const std::string& to,
                            const VecX& q) const {
  const std::vector<int> nodes = pathIndices(require(from), require(to));
  Frame T = Frame::Identity();
  for (size_t k = 0; k + 1 < nodes.size(); ++k) {
    const int a = nodes[k], b = nodes[k + 1];
    for (int e : incident_[a]) {
      const Edge& edge = edges_[e];
      if (!((edge.parent == a && edge.child == b) || (edge.parent == b && edge.child == a)))
        continue;
      const Frame Te = edge.function ? edge.function(q) : edge.constant;  // T_{parent,child}
      T = T * (edge.parent == a ? Te : Te.inverse());  // along the arrow: T; against: T⁻¹
      break;
    }
  }
  return T;
}

}  // namespace trajkit
