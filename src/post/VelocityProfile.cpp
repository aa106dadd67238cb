#include "post/VelocityProfile.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

namespace pfem {

namespace {

struct Line {
  Vector start, end;
  int points;
};

Line readLine(const Dictionary& dict) {
  dict.checkKeys({"type", "start", "end", "points", "component"});
  Line line{dict.get<Vector>("start"), dict.get<Vector>("end"), dict.get<int>("points")};
  if (!((line.end - line.start).norm() > 0))
    dict.error("end", "expected an end point different from start");
  if (line.points < 1 || line.points > 100000)
    dict.error("points",
               "expected between 1 and 100000 sample points, found " + std::to_string(line.points));
  return line;
}

std::vector<Vector> samplePoints(const Line& line) {
  std::vector<Vector> points;
  for (int k = 0; k < line.points; ++k)
    points.push_back(line.start + (k + 0.5) / line.points * (line.end - line.start));
  return points;
}

std::vector<std::string> columns(const std::vector<Vector>& points) {
  std::vector<std::string> names{"time"};
  for (const Vector& p : points) {
    char text[64];
    std::snprintf(text, sizeof text, "u(%g,%g)", p.x(), p.y());
    names.push_back(text);
  }
  return names;
}

std::string vectorText(const Vector& v) {
  char text[64];
  std::snprintf(text, sizeof text, "(%g %g)", v.x(), v.y());
  return text;
}

Vector readComponent(const Dictionary& dict) {
  Vector c = dict.getOrDefault<Vector>("component", Vector(1, 0));
  if (!(c.norm() > 0)) dict.error("component", "expected a non-zero direction");
  return c.normalized();
}

}  // namespace

std::optional<Vector> meshVelocityAt(const Nodes& nodes, const std::vector<Triangle>& triangles,
                                     const Vector& point) {
  for (const Triangle& t : triangles) {
    const Vector &a = nodes.x[t[0]], &b = nodes.x[t[1]], &c = nodes.x[t[2]];
    const double area = triangleArea(a, b, c);
    if (!(area > 0)) continue;
    // Barycentric coordinates; a point on a shared edge takes the first triangle.
    const double la = triangleArea(point, b, c) / area, lb = triangleArea(a, point, c) / area;
    const double lc = 1.0 - la - lb;
    constexpr double onEdge = -1e-12;
    if (la < onEdge || lb < onEdge || lc < onEdge) continue;
    return Vector(la * nodes.u[t[0]] + lb * nodes.u[t[1]] + lc * nodes.u[t[2]]);
  }
  return std::nullopt;
}

VelocityProfile::VelocityProfile(const std::string& name, const Dictionary& dict,
                                 const FunctionContext& context)
    : points_(samplePoints(readLine(dict))),
      component_(readComponent(dict)),
      file_(postProcessingFile(context.caseDir, name, context.startTimeName, "profile.dat"),
            columns(points_),
            {"Velocity along " + vectorText(component_) +
             " of the meshed field at each point (x,y) of the line [m/s] (nan: no material)"}) {}

void VelocityProfile::execute(const CaseState& state) {
  std::vector<double> row{state.time};
  lastMax_ = 0.0;
  for (const Vector& p : points_) {
    const std::optional<Vector> u = meshVelocityAt(state.nodes, state.triangles, p);
    const double value = u ? u->dot(component_) : std::numeric_limits<double>::quiet_NaN();
    if (u) lastMax_ = std::max(lastMax_, std::abs(value));
    row.push_back(value);
  }
  file_.append(row);
}

std::string VelocityProfile::progress() const {
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "max|u| %.4g", lastMax_);
  return buffer;
}

}  // namespace pfem
