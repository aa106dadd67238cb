#include "post/SurfaceElevation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <utility>

#include "io/NameTable.hpp"

namespace pfem {

namespace {

constexpr double none = -std::numeric_limits<double>::infinity();

// The lowest and highest y of triangle (a, b, c) on the line x = gauge ({+inf, -inf} if it
// misses it).
std::pair<double, double> spanAt(const Vector& a, const Vector& b, const Vector& c, double gauge) {
  std::pair<double, double> span{-none, none};
  const Vector* corners[3] = {&a, &b, &c};
  for (int k = 0; k < 3; ++k) {
    const Vector& p = *corners[k];
    const Vector& q = *corners[(k + 1) % 3];
    const double low = std::min(p.x(), q.x()), high = std::max(p.x(), q.x());
    if (gauge < low || gauge > high) continue;
    // The edge's height at the gauge (a vertical edge: both ends).
    if (high > low) {
      const double y = p.y() + (q.y() - p.y()) * (gauge - p.x()) / (q.x() - p.x());
      span = {std::min(span.first, y), std::max(span.second, y)};
    } else {
      span = {std::min({span.first, p.y(), q.y()}), std::max({span.second, p.y(), q.y()})};
    }
  }
  return span;
}

// On one gauge's line: the stretch [low, high] of a triangle, and whether it is the
// material's.
struct Span {
  double low, high;
  bool ofMaterial;
  bool operator<(const Span& other) const { return low < other.low; }
};

// The highest point of the material in the lowest unbroken stretch of `spans` (the column
// of fluid standing on the bottom, whatever its materials: water over a slide's deposit is
// one column), or -infinity when the material is not in it. Two triangles that share an
// edge meet at the same height up to round-off (each computes the crossing from its own
// corners), so gaps below a nanometre per kilometre are none.
double columnTop(std::vector<Span>& spans) {
  std::sort(spans.begin(), spans.end());
  double top = none, materialTop = none;
  for (const Span& s : spans) {
    if (top != none && s.low > top + 1e-12 * (1.0 + std::abs(top))) break;  // a gap
    top = std::max(top, s.high);
    if (s.ofMaterial) materialTop = std::max(materialTop, s.high);
  }
  return materialTop;
}

const NameTable<GaugeSurface>& surfaceTypes() {
  static const NameTable<GaugeSurface> table(
      "surface", {{"highest", GaugeSurface::highest}, {"column", GaugeSurface::column}});
  return table;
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
                                     int material, const std::vector<double>& gauges,
                                     GaugeSurface surface) {
  std::vector<double> elevation(gauges.size(), none);
  std::vector<std::vector<Span>> spans(surface == GaugeSurface::column ? gauges.size() : 0);
  for (const Triangle& t : triangles) {
    int particles = 0, ofMaterial = 0;
    for (int v : t) {
      particles += !nodes.isWall(v);
      ofMaterial += !nodes.isWall(v) && nodes.material[v] == material;
    }
    const bool isMaterial = 2 * ofMaterial >= particles;
    // The column counts every triangle; the highest surface only the material's.
    if (!isMaterial && surface != GaugeSurface::column) continue;
    const Vector &a = nodes.x[t[0]], &b = nodes.x[t[1]], &c = nodes.x[t[2]];
    const double low = std::min({a.x(), b.x(), c.x()}), high = std::max({a.x(), b.x(), c.x()});
    for (std::size_t g = 0; g < gauges.size(); ++g)
      if (gauges[g] >= low && gauges[g] <= high) {
        const auto span = spanAt(a, b, c, gauges[g]);
        if (surface == GaugeSurface::column)
          spans[g].push_back({span.first, span.second, isMaterial});
        else
          elevation[g] = std::max(elevation[g], span.second);
      }
  }
  if (surface == GaugeSurface::column)
    for (std::size_t g = 0; g < gauges.size(); ++g) elevation[g] = columnTop(spans[g]);
  return elevation;
}

SurfaceElevation::SurfaceElevation(const std::string& name, const Dictionary& dict,
                                   const FunctionContext& context)
    : material_(functionMaterial(dict, context)),
      gauges_(dict.get<std::vector<double>>("x")),
      surface_(surfaceTypes().select(dict, "surface", "highest")),
      file_(postProcessingFile(context.caseDir, name, context.startTimeName, "elevation.dat"),
            columns(gauges_),
            {"Free-surface elevation of '" + dict.get<std::string>("material") + "': " +
             (surface_ == GaugeSurface::column
                  ? "on the vertical line x = gauge, its highest point in the column of mesh "
                    "standing on the bottom (any material), spray above a gap left out [m] "
                    "(-inf: none in the column)"
                  : "the top of its meshed region on the vertical line x = gauge [m] (-inf: "
                    "dry)")}) {
  dict.checkKeys({"type", "material", "x", "surface"});
  if (gauges_.empty()) dict.error("x", "expected at least one gauge position, as x (0.1 0.2);");
  // A gauge beyond every wall and particle of the case reads -inf (dry) for ever, which a
  // run would only reveal at its end: most likely a typing mistake or a gauge given in
  // other units or from another origin, so it is refused before the first step.
  for (double x : gauges_) {
    char text[96];
    std::snprintf(text, sizeof text, "gauge x = %g", x);
    if (!std::isfinite(x)) dict.error("x", std::string(text) + ": expected a finite position [m]");
    if (context.extent && (x < context.extent->min.x() || x > context.extent->max.x()))
      dict.error("x", std::string(text) +
                          " is outside the case: expected a position within its walls and "
                          "particles, " +
                          describeExtent(*context.extent));
  }
}

void SurfaceElevation::execute(const CaseState& state) {
  last_ = surfaceElevation(state.nodes, state.triangles, material_, gauges_, surface_);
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
