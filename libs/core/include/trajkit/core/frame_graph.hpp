#pragma once
// The transformation graph of book §1.9 (spec/10 §3.2, (1.119)): frames are nodes, a directed
// edge parent → child carries T_{parent,child}. transform(from, to) composes the edges along
// a path left to right in travel order, with T along an arrow and T⁻¹ against it.
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "trajkit/core/frame.hpp"
#include "trajkit/core/types.hpp"

namespace trajkit {

class FrameGraph {
 public:
  /// T_{parent,child} as a function of the joint vector q, for q-dependent edges
  /// (e.g. [&robot](const VecX& q) { return flangeFrame(robot, q); }).
  using TransformFunction = std::function<Frame(const VecX& q)>;

  /// Add a frame without edges. Throws a bad-input Error if the name exists or is empty.
  void addFrame(const std::string& name);
  bool hasFrame(const std::string& name) const { return index_.count(name) != 0; }
  std::vector<std::string> frames() const { return names_; }

  /// Add the edge parent → child carrying the constant T_{parent,child}. Missing frames are
  /// created. Throws if parent == child or an edge between the two already exists (in
  /// either direction: one pair, one transform).
  void addTransform(const std::string& parent, const std::string& child, const Frame& T);
  /// The same with a q-dependent transform.
  void addTransform(const std::string& parent, const std::string& child, TransformFunction T);
  /// Replace the constant transform of an existing edge parent → child (e.g. a moving
  /// conveyor). Throws if there is no such edge.
  void setTransform(const std::string& parent, const std::string& child, const Frame& T);

  /// The frames on a shortest path from `from` to `to`, both included.
  /// Throws a bad-input Error for an unknown frame or when no path exists.
  std::vector<std::string> path(const std::string& from, const std::string& to) const;

  /// T_{from,to}: the pose of `to` in `from`   (1.112), (1.118), (1.119). q is passed to the
  /// q-dependent edges on the path (and ignored by constant ones).
  Frame transform(const std::string& from, const std::string& to, const VecX& q = VecX()) const;

 private:
  struct Edge {
    int parent = -1, child = -1;
    Frame constant;
    TransformFunction function;  ///< empty for constant edges
  };
  int addOrFind(const std::string& name);
  int require(const std::string& name) const;
  void addEdge(const std::string& parent, const std::string& child, Edge edge);
  std::vector<int> pathIndices(int from, int to) const;  ///< node indices, from first

  std::vector<std::string> names_;
  std::map<std::string, int> index_;
  std::vector<Edge> edges_;
  std::vector<std::vector<int>> incident_;  ///< per node: indices into edges_
};

}  // namespace trajkit
