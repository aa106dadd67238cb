#include "post/SurfaceElevation.hpp"

#include <algorithm>
#include <cstdio>
#include <limits>

namespace pfem {

namespace {

// The highest y of triangle (a, b, c) on the line x = gauge, or -infinity if it misses it.
double topAt(const Vector& a, const Vector& b, const Vector& c, double gauge) {
  double top = -std::numeric_limits<double>::infinity();
  const Vector* corners[3] = {&a, &b, &c};
  for (int k = 0; k < 3; ++k) {
    const Vector& p = *corners[k];
    const Vector& q = *corners[(k + 1) % 3];
    const double low = std::min(p.x(), q.x()), high = std::max(p.x(), q.x());
    if (gauge < low || gauge > high) continue;
    // The edge's height at the gauge (a vertical edge: its higher end).
    const double y = high > low ? p.y() + (q.y() - p.y()) * (gauge - p.x()) / (q.x() - p.x())
                                : std::max(p.y(), q.y());
    top = std::max(top, y);
  }
  return top;
}

std::vector<std::string> columns(const std::vector<double>& gauges) {
  std::vector<std::string> names{"time"};
  for (double x : gauges) {
    char text[48];
    std::snprintf(text, sizeof text, "eta(x=%g)", x);
    names.push_back(text);
  }
  return names;
}

}  // namespace

std::vector<double> surfaceElevation(const Nodes& nodes, const std::vector<Triangle>& triangles,
                                     int material, const std::vector<double>& gauges) {
  std::vector<double> elevation(gauges.size(), -std::numeric_limits<double>::infinity());
  for (const Triangle& t : triangles) {
    int particles = 0, ofMaterial = 0;
    for (int v : t) {
      particles += !nodes.isWall(v);
      ofMaterial += !nodes.isWall(v) && nodes.material[v] == material;
    }
    if (2 * ofMaterial < particles) continue;
    const Vector &a = nodes.x[t[0]], &b = nodes.x[t[1]], &c = nodes.x[t[2]];
    const double low = std::min({a.x(), b.x(), c.x()}), high = std::max({a.x(), b.x(), c.x()});
    for (std::size_t g = 0; g < gauges.size(); ++g)
      if (gauges[g] >= low && gauges[g] <= high)
        elevation[g] = std::max(elevation[g], topAt(a, b, c, gauges[g]));
  }
  return elevation;
}

SurfaceElevation::SurfaceElevation(const std::string& name, const Dictionary& dict,
                                   const FunctionContext& context)
    : material_(functionMaterial(dict, context)),
      gauges_(dict.get<std::vector<double>>("x")),
      file_(postProcessingFile(context.caseDir, name, context.startTimeName, "elevation.dat"),
            columns(gauges_),
            {"Free-surface elevation of '" + dict.get<std::string>("material") +
             "': the top of its meshed region on the vertical line x = gauge [m] (-inf: dry)"}) {
  dict.checkKeys({"type", "material", "x"});
  if (gauges_.empty()) dict.error("x", "expected at least one gauge position, as x (0.1 0.2);");
}

void SurfaceElevation::execute(const CaseState& state) {
  last_ = surfaceElevation(state.nodes, state.triangles, material_, gauges_);
  std::vector<double> row{state.time};
  row.insert(row.end(), last_.begin(), last_.end());
  file_.append(row);
}

std::string SurfaceElevation::progress() const {
  if (last_.empty()) return "";
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "eta %.4g", last_.front());
  return buffer;
}

}  // namespace pfem
