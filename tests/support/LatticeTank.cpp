#include "support/LatticeTank.hpp"

#include <map>
#include <random>
#include <stdexcept>
#include <utility>

#include "fem/P1Element.hpp"

namespace pfem {

CaseState makeLatticeTank(const LatticeTankOptions& o) {
  if (o.columns < 1 || o.rows < 1 || o.tankColumns < o.columns + 1 || o.wallRows < 1 ||
      !(o.spacing > 0) || !(o.jitter >= 0 && o.jitter < 0.25))
    throw std::invalid_argument("makeLatticeTank: inconsistent options");
  CaseState state;
  Nodes& nodes = state.nodes;
  nodes.materialNames = {"water"};
  nodes.patchNames = {"walls"};
  const double h = o.spacing;
  std::map<std::pair<int, int>, int> index;  // lattice (i, j) -> node
  auto add = [&](int i, int j, bool wall) {
    if (index.count({i, j})) return;
    index[{i, j}] =
        static_cast<int>(nodes.add(Vector(i * h, j * h), wall ? Vector::Zero() : o.velocity, h,
                                   static_cast<std::int64_t>(nodes.size()), wall ? -1 : 0,
                                   wall ? 0 : -1, wall ? NodeFlag::wall : std::uint8_t{0}));
  };
  // Wall nodes along the wall polyline (left wall down, bottom, right wall up).
  for (int j = o.wallRows; j >= 1; --j) add(0, j, true);
  for (int i = 0; i <= o.tankColumns; ++i) add(i, 0, true);
  for (int j = 1; j <= o.wallRows; ++j) add(o.tankColumns, j, true);
  for (std::size_t k = 0; k + 1 < nodes.size(); ++k)
    state.wallSegments.push_back({static_cast<int>(k), static_cast<int>(k + 1)});
  for (int j = 1; j <= o.rows; ++j)
    for (int i = 1; i <= o.columns; ++i) add(i, j, false);

  auto node = [&](int i, int j) {
    auto it = index.find({i, j});
    return it == index.end() ? -1 : it->second;
  };
  for (int j = 0; j < std::max(o.rows, o.wallRows); ++j)
    for (int i = 0; i < o.tankColumns; ++i) {
      const int a = node(i, j), b = node(i + 1, j), c = node(i + 1, j + 1), d = node(i, j + 1);
      if (a < 0 || b < 0 || c < 0 || d < 0) continue;
      const bool alternate = (i + j) % 2 == 1;
      const Triangle first = alternate ? Triangle{a, b, d} : Triangle{a, b, c};
      const Triangle second = alternate ? Triangle{b, c, d} : Triangle{a, c, d};
      for (const Triangle& t : {first, second})
        if (!(nodes.isWall(t[0]) && nodes.isWall(t[1]) && nodes.isWall(t[2])))
          state.triangles.push_back(t);
    }

  // Free surface: particles on an edge that only one triangle uses.
  std::map<std::pair<int, int>, int> edgeUse;
  for (const Triangle& t : state.triangles)
    for (int k = 0; k < 3; ++k) {
      const int p = t[k], q = t[(k + 1) % 3];
      ++edgeUse[{std::min(p, q), std::max(p, q)}];
    }
  for (const auto& [edge, uses] : edgeUse)
    if (uses == 1)
      for (int n : {edge.first, edge.second})
        if (!nodes.isWall(n)) nodes.flags[n] |= NodeFlag::freeSurface;

  if (o.jitter > 0) {
    std::mt19937 random(o.seed);
    std::uniform_real_distribution<double> shift(-o.jitter * h, o.jitter * h);
    for (std::size_t n = 0; n < nodes.size(); ++n)
      if (nodes.flags[n] == 0) nodes.x[n] += Vector(shift(random), shift(random));
  }
  fem::ElementGeometry g;
  for (const Triangle& t : state.triangles)
    if (!fem::computeGeometry({nodes.x[t[0]], nodes.x[t[1]], nodes.x[t[2]]}, g))
      throw std::logic_error("makeLatticeTank: a triangle is not counter-clockwise");
  return state;
}

}  // namespace pfem
