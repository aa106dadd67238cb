#include "geometry/Scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <unordered_map>

#include "io/NameTable.hpp"

namespace pfem {

namespace {

std::string format(const Vector& p) {
  std::ostringstream s;
  s << "(" << p.x() << " " << p.y() << ")";
  return s.str();
}

std::string number(double value) {
  std::ostringstream s;
  s << value;
  return s.str();
}

// Sizes blockPfemMesh refuses before allocating anything: a case the machine could not run
// (the solver needs about 1 kB per node; 24 GB hold some 2e7 nodes), or a lattice over a
// body's bounding box whose marks alone would not fit.
constexpr double maxNodes = 2e7;
constexpr double maxLatticePoints = 2e8;
// Coordinates beyond this many spacings from the origin: lattice and cell indices would no
// longer be exact in 64-bit integers and doubles (and no case is that large).
constexpr double maxCoordinateInSpacings = 1e12;

void checkCoordinates(const Dictionary& dict, const std::string& key,
                      const std::vector<Vector>& points, double h) {
  for (const Vector& p : points)
    if (!p.allFinite() || p.cwiseAbs().maxCoeff() > maxCoordinateInSpacings * h)
      dict.error(key, "the point " + format(p) + " is " + number(p.cwiseAbs().maxCoeff() / h) +
                          " spacings h = " + number(h) + " from the origin, more than " +
                          number(maxCoordinateInSpacings) +
                          ": a coordinate or the spacing is wrong");
}

// A spacing entry must be a positive length.
double readSpacing(const Dictionary& dict, const std::string& key) {
  const double h = dict.get<double>(key);
  if (!(h > 0.0) || !std::isfinite(h))
    dict.error(key, "the spacing h must be a positive length [m], found " + number(h));
  return h;
}

// The entry's own spacing, else the file's default, else an error at the entry.
double spacingOf(const Dictionary& dict, const std::optional<double>& defaultSpacing,
                 const std::string& what) {
  if (dict.found("spacing")) return readSpacing(dict, "spacing");
  if (defaultSpacing) return *defaultSpacing;
  dict.error("spacing",
             "no spacing for " + what + ": give 'spacing' here or at the top of blockPfemMeshDict");
}

Wall readWall(const Dictionary& dict, const std::string& name,
              const std::optional<double>& defaultSpacing) {
  dict.checkKeys({"type", "points", "closed", "spacing"});
  Wall wall;
  wall.name = name;
  wall.where = dict.where();
  wall.keyPath = dict.keyPath();
  // Walls are one kind in blockPfemMeshDict; how the flow meets each (noSlip, slip, ...) is
  // constant/wallConditions'.
  static const NameTable<PatchType> wallTypes("wall type", {{"wall", PatchType::wall}});
  wall.condition.type = wallTypes.select(dict, "type");
  wall.points = dict.get<std::vector<Vector>>("points");
  wall.closed = dict.getOrDefault<bool>("closed", false);
  wall.spacing = spacingOf(dict, defaultSpacing, "wall '" + name + "'");

  const std::size_t needed = wall.closed ? 3 : 2;
  if (wall.points.size() < needed)
    dict.error("points", std::string("a") + (wall.closed ? " closed" : "n open") +
                             " wall needs at least " + std::to_string(needed) + " points, found " +
                             std::to_string(wall.points.size()));
  for (std::size_t s = 0; s < wall.segmentCount(); ++s)
    if (wall.segmentStart(s) == wall.segmentEnd(s))
      dict.error("points", "segment " + std::to_string(s) + " has zero length (point " +
                               format(wall.segmentStart(s)) + " repeated)");
  checkCoordinates(dict, "points", wall.points, wall.spacing);
  double nodes = 0;
  for (std::size_t s = 0; s < wall.segmentCount(); ++s)
    nodes += (wall.segmentEnd(s) - wall.segmentStart(s)).norm() / wall.spacing;
  if (nodes > maxNodes)
    dict.error("spacing", "wall '" + name + "' would have " + number(nodes) +
                              " nodes at spacing h = " + number(wall.spacing) + ", more than the " +
                              number(maxNodes) + " a case can hold; make h larger");
  return wall;
}

Body readBody(const Dictionary& dict, const std::string& name,
              const std::optional<double>& defaultSpacing,
              const std::vector<std::string>& materialNames) {
  Body body;
  body.name = name;
  body.where = dict.where();
  body.keyPath = dict.keyPath();
  static const NameTable<BodyShape> shapes(
      "shape", {{"box", BodyShape::box}, {"polygon", BodyShape::polygon}});
  body.shape = shapes.select(dict, "shape");
  if (body.shape == BodyShape::box)
    dict.checkKeys({"material", "shape", "min", "max", "U", "spacing"});
  else
    dict.checkKeys({"material", "shape", "points", "U", "spacing"});

  body.material = dict.get<std::string>("material");
  const auto known = std::find(materialNames.begin(), materialNames.end(), body.material);
  if (known == materialNames.end())
    dict.error("material", "unknown material '" + body.material +
                               "'; the phases in constant/transportProperties are (" +
                               joined(materialNames, " ") + ")");
  body.materialIndex = int(known - materialNames.begin());
  body.velocity = dict.getOrDefault<Vector>("U", Vector::Zero());
  body.spacing = spacingOf(dict, defaultSpacing, "body '" + name + "'");

  if (body.shape == BodyShape::box) {
    const Vector lower = dict.get<Vector>("min");
    const Vector upper = dict.get<Vector>("max");
    if (!(upper.x() > lower.x() && upper.y() > lower.y()))
      dict.error("max", "a box needs max > min in both directions; min is " + format(lower) +
                            ", max is " + format(upper));
    body.boundary = {lower, {upper.x(), lower.y()}, upper, {lower.x(), upper.y()}};
  } else {
    body.boundary = dict.get<std::vector<Vector>>("points");
    if (body.boundary.size() < 3)
      dict.error("points", "a polygon needs at least 3 points, found " +
                               std::to_string(body.boundary.size()));
    if (const auto crossing = findSelfIntersection(body.boundary)) {
      const auto [i, j] = *crossing;
      const std::size_t n = body.boundary.size();
      auto edge = [&](int k) {
        return "edge " + std::to_string(k) + " " + format(body.boundary[k]) + "-" +
               format(body.boundary[(k + 1) % n]);
      };
      if (i == j)
        dict.error("points", "the polygon repeats the point " + format(body.boundary[i]) + " (" +
                                 edge(i) + " has zero length)");
      dict.error("points", "the polygon intersects itself: " + edge(i) + " meets " + edge(j) +
                               "; give its points in order around its boundary");
    }
    if (signedArea(body.boundary) == 0.0) dict.error("points", "the polygon has no area");
    if (signedArea(body.boundary) < 0.0) std::reverse(body.boundary.begin(), body.boundary.end());
  }
  checkCoordinates(dict, body.shape == BodyShape::box ? "max" : "points", body.boundary,
                   body.spacing);
  const BoundingBox box = boundingBox(body.boundary);
  const double lattice = ((box.max.x() - box.min.x()) / body.spacing + 1) *
                         ((box.max.y() - box.min.y()) / body.spacing + 1);
  if (lattice > maxLatticePoints || body.area() / (body.spacing * body.spacing) > maxNodes)
    dict.error("spacing", "body '" + name + "' would need " + number(lattice) +
                              " lattice points at spacing h = " + number(body.spacing) +
                              " (a case holds " + number(maxNodes) + " nodes); make h larger");
  return body;
}

// Top-level values other than ours are the user's variables for $name expansion
// (`H 0.1; ... max ($L $H);`), as in OpenFOAM's blockMeshDict. A sub-dictionary we do not
// know, or a name one typo away from one of ours (`spacng`), is still an error.
void checkTopLevelKeys(const Dictionary& dict) {
  const std::vector<std::string> known{"spacing", "alpha", "walls", "bodies"};
  for (const std::string& key : dict.keys()) {
    if (std::find(known.begin(), known.end(), key) != known.end()) continue;
    const std::string near = nearestKey(key, known);
    if (dict.isDict(key) || !near.empty())
      dict.error(key, "unknown key '" + key + "'" +
                          (near.empty() ? "; valid keys are: " + joined(known, " ")
                                        : "; did you mean '" + near + "'?") +
                          " (other top-level values are taken as variables for $name)");
  }
}

// The relative size below which two bodies count as touching rather than overlapping.
constexpr double contactTolerance = 1e-6;

// Moves the body's vertices that lie within onWallTolerance h of a wall onto it (onto the
// wall's corner when that is as near), so that a body drawn against a sloping or curved
// wall with rounded coordinates rests on it exactly; vertices that then coincide are merged.
void attachToWalls(Body& body, const std::vector<Wall>& walls) {
  const double reach = onWallTolerance * body.spacing;
  for (Vector& v : body.boundary) {
    double closest = reach;
    Vector target = v;
    bool onCorner = false;
    for (const Wall& wall : walls)
      for (const Vector& corner : wall.points)
        if (const double d = (corner - v).norm(); d <= reach && (!onCorner || d < closest))
          closest = d, target = corner, onCorner = true;
    if (!onCorner)
      for (const Wall& wall : walls)
        for (std::size_t s = 0; s < wall.segmentCount(); ++s) {
          const Vector q = closestPointOnSegment(v, wall.segmentStart(s), wall.segmentEnd(s));
          if (const double d = (q - v).norm(); d <= closest) closest = d, target = q;
        }
    v = target;
  }
  Polygon merged;
  for (const Vector& v : body.boundary)
    if (merged.empty() || v != merged.back()) merged.push_back(v);
  while (merged.size() > 1 && merged.back() == merged.front()) merged.pop_back();
  if (merged.size() < 3 || signedArea(merged) <= 0.0)
    throw InputError(body.where, body.keyPath,
                     "body '" + body.name + "' has no area left once its vertices within " +
                         number(onWallTolerance) + " h of a wall are put on the wall");
  body.boundary = merged;
}

}  // namespace

BoundingBox readBox(const Dictionary& dict) {
  dict.checkKeys({"min", "max"});
  const BoundingBox box{dict.get<Vector>("min"), dict.get<Vector>("max")};
  if (!(box.max.array() > box.min.array()).all())
    dict.error("max", "expected max above min in every direction");
  return box;
}

Scene Scene::read(const Dictionary& dict, const std::vector<std::string>& materialNames) {
  checkTopLevelKeys(dict);
  Scene scene;
  std::optional<double> defaultSpacing;
  if (dict.found("spacing")) defaultSpacing = readSpacing(dict, "spacing");
  if (dict.found("alpha")) {
    scene.alpha = dict.get<double>("alpha");
    if (!(*scene.alpha > 0.0)) dict.error("alpha", "alpha must be > 0 (typically 1.2-1.4)");
  }

  if (const Dictionary* walls = dict.findDict("walls")) {
    for (const std::string& name : walls->keys()) {
      if (!walls->isDict(name))
        walls->error(name, "expected a wall sub-dictionary '" + name + " { type wall; ... }'");
      scene.walls.push_back(readWall(walls->subDict(name), name, defaultSpacing));
    }
  } else if (dict.found("walls")) {
    dict.error("walls", "expected a sub-dictionary 'walls { ... }'");
  }

  const Dictionary& bodies = dict.subDict("bodies");
  for (const std::string& name : bodies.keys()) {
    if (!bodies.isDict(name))
      bodies.error(name,
                   "expected a body sub-dictionary '" + name + " { material ...; shape ...; }'");
    scene.bodies.push_back(readBody(bodies.subDict(name), name, defaultSpacing, materialNames));
  }
  if (scene.bodies.empty()) dict.error("bodies", "no bodies: give at least one body");
  for (Body& body : scene.bodies) attachToWalls(body, scene.walls);
  return scene;
}

void Scene::checkArrangement() const {
  for (std::size_t j = 0; j < bodies.size(); ++j)
    for (std::size_t i = 0; i < j; ++i) {
      const double tolerance = contactTolerance * std::min(bodies[i].spacing, bodies[j].spacing);
      if (interiorsOverlap(bodies[i].boundary, bodies[j].boundary, tolerance))
        throw InputError(bodies[j].where, bodies[j].keyPath,
                         "bodies '" + bodies[i].name + "' and '" + bodies[j].name +
                             "' overlap; bodies may touch but not share area");
    }
  for (const Body& body : bodies)
    for (const Wall& wall : walls)
      for (std::size_t s = 0; s < wall.segmentCount(); ++s)
        if (segmentCrossesInterior(wall.segmentStart(s), wall.segmentEnd(s), body.boundary,
                                   onWallTolerance * body.spacing))
          throw InputError(body.where, body.keyPath,
                           "body '" + body.name + "' crosses wall '" + wall.name +
                               "': its segment " + format(wall.segmentStart(s)) + "-" +
                               format(wall.segmentEnd(s)) +
                               " passes through the body; a body may rest on a wall but not "
                               "cut through one");
}

namespace {

// Finds a wall node already made at (nearly) the same place, so that walls meeting at a
// corner share that node instead of stacking two nodes there.
class WallNodeIndex {
 public:
  explicit WallNodeIndex(double cellSize) : cell_(cellSize), tolerance_(1e-6 * cellSize) {}

  int find(const std::vector<Vector>& positions, const Vector& p) const {
    const auto [i, j] = cellOf(p);
    for (std::int64_t dj = -1; dj <= 1; ++dj)
      for (std::int64_t di = -1; di <= 1; ++di) {
        const auto found = cells_.find(key(i + di, j + dj));
        if (found == cells_.end()) continue;
        for (int node : found->second)
          if ((positions[node] - p).norm() <= tolerance_) return node;
      }
    return -1;
  }
  void add(const Vector& p, int node) {
    const auto [i, j] = cellOf(p);
    cells_[key(i, j)].push_back(node);
  }

 private:
  std::pair<std::int64_t, std::int64_t> cellOf(const Vector& p) const {
    return {std::int64_t(std::floor(p.x() / cell_)), std::int64_t(std::floor(p.y() / cell_))};
  }
  static std::uint64_t key(std::int64_t i, std::int64_t j) {
    return (std::uint64_t(i) << 32) ^ (std::uint64_t(j) & 0xffffffffu);
  }
  double cell_, tolerance_;
  std::unordered_map<std::uint64_t, std::vector<int>> cells_;
};

}  // namespace

PlacedNodes placeNodes(const Scene& scene, const std::vector<std::string>& materialNames,
                       CaseState& state) {
  PlacedNodes placed;
  Nodes& nodes = state.nodes;

  // Particles first (into their own arrays), so the node arrays are sized once.
  std::vector<LineSegment> walls, earlierBodies;
  for (const Wall& wall : scene.walls)
    for (std::size_t s = 0; s < wall.segmentCount(); ++s)
      walls.push_back({wall.segmentStart(s), wall.segmentEnd(s)});
  std::vector<std::vector<Vector>> particles;
  std::size_t particleCount = 0;
  for (const Body& body : scene.bodies) {
    particles.push_back(fillBody(body.boundary, body.spacing, walls, earlierBodies));
    if (particles.back().empty())
      throw InputError(body.where, body.keyPath,
                       "no particle fits in body '" + body.name +
                           "' with spacing h = " + number(body.spacing) +
                           ": every lattice point is outside it or closer than h/2 to a wall "
                           "or to an earlier body, and its free sides closer than h/4 to a wall; "
                           "make it larger or h smaller");
    particleCount += particles.back().size();
    placed.particlesPerBody.push_back(particles.back().size());
    // Later bodies keep h/2 away from this one, so a shared side gets one row of particles.
    for (std::size_t k = 0; k < body.boundary.size(); ++k)
      earlierBodies.push_back({body.boundary[k], body.boundary[(k + 1) % body.boundary.size()]});
  }

  // A body's vertex on a wall (where a free surface meets a sloping bank, say) is a wall
  // node, so that the free surface ends on the wall at its own level.
  std::vector<Vector> bodyVertices;
  for (const Body& body : scene.bodies)
    bodyVertices.insert(bodyVertices.end(), body.boundary.begin(), body.boundary.end());
  std::vector<WallDiscretization> discretized;
  std::size_t wallNodeBound = 0;
  double smallestWallSpacing = 1e300;
  for (const Wall& wall : scene.walls) {
    discretized.push_back(discretizeWall(wall, bodyVertices));
    wallNodeBound += discretized.back().nodes.size();
    smallestWallSpacing = std::min(smallestWallSpacing, wall.spacing);
  }

  const std::size_t total = wallNodeBound + particleCount;
  nodes.reserve(total);

  WallNodeIndex wallNodeIndex(smallestWallSpacing);
  placed.wallNodesPerPatch.assign(scene.walls.size(), 0);
  for (std::size_t w = 0; w < scene.walls.size(); ++w) {
    const WallDiscretization& d = discretized[w];
    std::vector<int> global(d.nodes.size());
    for (std::size_t k = 0; k < d.nodes.size(); ++k) {
      int node = wallNodeIndex.find(nodes.x, d.nodes[k]);
      if (node < 0) {
        node = int(nodes.add(d.nodes[k], Vector::Zero(), scene.walls[w].spacing,
                             std::int64_t(nodes.size()), -1, int(w), NodeFlag::wall));
        wallNodeIndex.add(d.nodes[k], node);
        ++placed.wallNodesPerPatch[w];
      }
      global[k] = node;
    }
    for (const auto& segment : d.segments)
      state.wallSegments.push_back({global[segment[0]], global[segment[1]]});
  }

  for (std::size_t b = 0; b < scene.bodies.size(); ++b) {
    const Body& body = scene.bodies[b];
    for (const Vector& p : particles[b])
      nodes.add(p, body.velocity, body.spacing, std::int64_t(nodes.size()), body.materialIndex, -1,
                0);
    std::vector<Vector>().swap(particles[b]);  // free as we go: 10^6 particles are 16 MB
  }

  nodes.materialNames = materialNames;
  nodes.patchNames.clear();
  for (const Wall& wall : scene.walls) nodes.patchNames.push_back(wall.name);
  return placed;
}

}  // namespace pfem
