#pragma once
// Disjoint sets of the integers 0..n-1 (union-find with path halving): the connected
// pieces of a mesh, for the front's main body (post/FrontPosition) and the pressure
// reference of walled-in pieces (mesh/BoundaryFlags).
#include <cstddef>
#include <vector>

namespace pfem {

class DisjointSets {
 public:
  explicit DisjointSets(std::size_t count) : parent_(count) {
    for (std::size_t i = 0; i < count; ++i) parent_[i] = int(i);
  }
  // The representative of i's set.
  int root(int i) {
    while (parent_[i] != i) i = parent_[i] = parent_[parent_[i]];
    return i;
  }
  void join(int a, int b) { parent_[root(a)] = root(b); }

 private:
  std::vector<int> parent_;
};

}  // namespace pfem
