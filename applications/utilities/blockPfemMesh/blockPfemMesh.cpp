// blockPfemMesh: turns system/blockPfemMeshDict (walls and bodies) into the case's
// initial state 0/: wall nodes, particles (a layer on each body's free sides, a lattice
// inside), and their alpha-shape mesh
// (doc/theory.md, "Initial state"). Everything is read and checked before anything is
// written, so bad input never touches an existing 0/.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>

#include "core/Stopwatch.hpp"
#include "geometry/Scene.hpp"
#include "io/Arguments.hpp"
#include "io/CaseFiles.hpp"
#include "io/Dictionary.hpp"
#include "io/Gravity.hpp"
#include "io/TimeNames.hpp"
#include "materials/TransportProperties.hpp"
#include "mesh/AlphaShapeMesher.hpp"
#include "mesh/RemeshCriterion.hpp"
#include "mesh/RemeshingControls.hpp"
#include "post/VolumeAudit.hpp"
#include "solve/ParticleMotion.hpp"

namespace fs = std::filesystem;
using namespace pfem;

namespace {

struct Alpha {
  double value = 1.3;
  std::string source = "default";
};

// The initial mesh uses the solver's alpha, so that the solver's first remesh does not
// change the mesh it starts from: system/pfemSolution remeshing/alpha if given, else
// blockPfemMeshDict's alpha, else 1.3. Only that one key of pfemSolution is read here;
// the solver checks the rest of it.
// Both with the solver's range (readAlpha), so that 0/ is never meshed with an alpha the
// solver refuses.
// `solution`: system/pfemSolution, or nullptr when the case has none.
Alpha initialAlpha(const Dictionary& meshDict, const Dictionary* solution) {
  Alpha alpha;
  if (meshDict.found("alpha"))
    alpha = {readAlpha(meshDict, "alpha", alpha.value), "system/blockPfemMeshDict alpha"};
  if (!solution) return alpha;
  const Dictionary* remeshing = solution->findDict("remeshing");
  if (!remeshing || !remeshing->found("alpha")) return alpha;
  return {readAlpha(*remeshing, "alpha", alpha.value), "system/pfemSolution remeshing/alpha"};
}

// The box outside which the solver removes particles: system/pfemSolution's `domain` if
// given (only that entry is read here), else the solver's default from the walls.
DomainBox solverDomain(const Dictionary* solution, const CaseState& state) {
  if (const Dictionary* d = solution ? solution->findDict("domain") : nullptr) {
    const BoundingBox box = readBox(*d);
    return DomainBox{box.min, box.max};
  }
  return ParticleMotion::defaultDomain(state);
}

// A body with particles outside the domain would lose them at the first step: refused,
// naming the body, before anything is written.
void checkBodiesInDomain(const Scene& scene, const PlacedNodes& placed, const CaseState& state,
                         const DomainBox& domain) {
  std::size_t next = 0;
  for (std::size_t n : placed.wallNodesPerPatch) next += n;
  for (std::size_t b = 0; b < scene.bodies.size(); ++b) {
    std::size_t outside = 0;
    for (std::size_t k = 0; k < placed.particlesPerBody[b]; ++k)
      outside += !domain.contains(state.nodes.x[next + k]);
    if (outside > 0) {
      std::ostringstream box;
      box << "(" << domain.min.x() << " " << domain.min.y() << ") to (" << domain.max.x() << " "
          << domain.max.y() << ")";
      const Body& body = scene.bodies[b];
      throw InputError(body.where, body.keyPath,
                       std::to_string(outside) + " of the " +
                           std::to_string(placed.particlesPerBody[b]) + " particles of body '" +
                           body.name + "' lie outside the domain " + box.str() +
                           ", where the solver removes them; move the body, or give "
                           "system/pfemSolution a domain { min ...; max ...; } that holds it");
    }
    next += placed.particlesPerBody[b];
  }
}

std::string fixed(double value, int precision = 6) {
  std::ostringstream s;
  s << std::setprecision(precision) << value;
  return s.str();
}

void printSummary(const Scene& scene, const TransportProperties& transport,
                  const PlacedNodes& placed, const CaseState& state,
                  const MeshingStatistics& meshing, const Alpha& alpha) {
  std::cout << "\nWalls (patches):\n";
  for (std::size_t w = 0; w < scene.walls.size(); ++w) {
    const Wall& wall = scene.walls[w];
    std::cout << "    " << std::left << std::setw(20) << wall.name << std::setw(6)
              << patchTypeName(wall.condition.type) << " h " << std::setw(12) << fixed(wall.spacing)
              << std::right << std::setw(9) << placed.wallNodesPerPatch[w] << " wall nodes\n";
  }
  std::cout << "\nBodies:\n";
  for (std::size_t b = 0; b < scene.bodies.size(); ++b) {
    const Body& body = scene.bodies[b];
    std::cout << "    " << std::left << std::setw(20) << body.name << std::setw(14) << body.material
              << " h " << std::setw(12) << fixed(body.spacing) << std::right << std::setw(9)
              << placed.particlesPerBody[b] << " particles\n";
  }

  std::cout << "\nMesh: alpha " << alpha.value << " (" << alpha.source << ")\n"
            << "    Delaunay triangles     " << meshing.delaunayTriangles << "\n"
            << "    kept triangles         " << meshing.keptTriangles << "\n"
            << "    free-surface particles " << meshing.freeSurfaceNodes << "\n"
            << "    isolated particles     " << meshing.isolatedParticles << "\n";

  // The worst triangle of 0/: slivers along sloping or curved walls would show here.
  double worstQuality = 1.0;
  for (const Triangle& t : state.triangles)
    worstQuality = std::min(
        worstQuality, shapeQuality(state.nodes.x[t[0]], state.nodes.x[t[1]], state.nodes.x[t[2]]));
  std::cout << "    worst element quality  " << fixed(worstQuality, 3)
            << " (4 sqrt(3) area / sum of squared edges: 1 for an equilateral triangle)\n";

  // Meshed against geometric area: the alpha shape of the particles and wall nodes covers
  // the body (see fillBody), up to half cells where a free side meets a wall beyond it.
  const std::vector<double> meshed = materialAreas(state.nodes, state.triangles);
  std::vector<double> geometric(transport.materials.size(), 0.0);
  for (const Body& body : scene.bodies) geometric[body.materialIndex] += body.area();
  std::cout << "\nArea per material [m^2]:\n    " << std::left << std::setw(20) << "material"
            << std::setw(16) << "meshed" << std::setw(16) << "geometric"
            << "meshed/geometric\n";
  for (std::size_t m = 0; m < transport.materials.size(); ++m) {
    if (geometric[m] == 0.0 && meshed[m] == 0.0) continue;  // a phase no body uses
    std::cout << "    " << std::setw(20) << transport.materials[m].name << std::setw(16)
              << fixed(meshed[m], 8) << std::setw(16) << fixed(geometric[m], 8)
              << (geometric[m] > 0.0 ? fixed(meshed[m] / geometric[m], 6) : "-") << "\n";
  }
  std::cout << std::right;
  for (std::size_t m = 0; m < transport.materials.size(); ++m)
    if (geometric[m] > 0.0 && std::abs(meshed[m] / geometric[m] - 1.0) > 0.01)
      std::cout << "Warning: the mesh of '" << transport.materials[m].name << "' covers "
                << fixed(meshed[m] / geometric[m], 4)
                << " of its bodies' area: is a body thinner than h, or does one end on a "
                   "wall beyond its corner?\n";
  std::size_t wallNodes = 0;
  for (std::size_t n : placed.wallNodesPerPatch) wallNodes += n;
  std::cout << "\nNodes: " << state.nodes.size() << " (" << wallNodes << " wall nodes, "
            << state.nodes.size() - wallNodes << " particles), " << state.triangles.size()
            << " triangles, " << state.wallSegments.size() << " wall segments\n";
}

int blockPfemMesh(int argc, char** argv) {
  const Stopwatch clock;
  Arguments arguments("blockPfemMesh",
                      "Fills the bodies of system/blockPfemMeshDict with particles, discretizes "
                      "its walls, meshes them and writes the initial time folder 0/.");
  arguments.addFlag("overwrite", "replace an existing 0/ folder");
  arguments.parse(argc, argv);
  const fs::path caseDir = arguments.caseDir();
  const bool overwrite = arguments.flag("overwrite");
  std::cout << "blockPfemMesh (pfemFoam " << PFEM_VERSION
            << ")\nCase: " << fs::weakly_canonical(fs::absolute(caseDir)).string() << "\n\n";

  // 1. Read and check the input, all of it, before anything is written.
  std::cout << "Reading constant/transportProperties\n";
  const TransportProperties transport =
      TransportProperties::read(Dictionary::fromFile(caseDir / "constant" / "transportProperties"));
  std::cout << "Reading system/blockPfemMeshDict\n";
  const Dictionary meshDict = Dictionary::fromFile(caseDir / "system" / "blockPfemMeshDict");
  const Scene scene = Scene::read(meshDict, transport.names());
  scene.checkArrangement();
  // system/pfemSolution is optional here; only remeshing/alpha and domain are read.
  const fs::path solutionFile = caseDir / "system" / "pfemSolution";
  const std::optional<Dictionary> solution =
      fs::exists(solutionFile) ? std::optional<Dictionary>(Dictionary::fromFile(solutionFile))
                               : std::nullopt;
  const Dictionary* solutionDict = solution ? &*solution : nullptr;
  const Alpha alpha = initialAlpha(meshDict, solutionDict);
  const double readSeconds = clock.seconds();

  const fs::path zero = caseDir / timeName(0.0);
  if (fs::exists(zero) && !overwrite)
    throw InputError("the initial time folder " + zero.string() +
                     " exists already; run with -overwrite to replace it");

  // 2. Wall nodes, then particles (see fillBody).
  CaseState state;
  const PlacedNodes placed = placeNodes(scene, transport.names(), state);
  bool elastic = false;
  for (const Body& body : scene.bodies)
    elastic = elastic || transport.materials[body.materialIndex].shearModulus.has_value();
  if (elastic) state.nodes.elasticStress.assign(state.nodes.size(), {0.0, 0.0, 0.0});
  checkBodiesInDomain(scene, placed, state, solverDomain(solutionDict, state));
  const double placeSeconds = clock.seconds();

  // 3. The initial mesh.
  // With gravity, as the solver meshes (the free surface at walls depends on what is level).
  const fs::path gravityFile = caseDir / "constant" / "g";
  const Vector up = fs::exists(gravityFile)
                        ? upwards(readGravity(Dictionary::fromFile(gravityFile)))
                        : Vector::Zero();
  const MeshingStatistics meshing =
      AlphaShapeMesher(alpha.value, up).mesh(state.nodes, state.triangles);
  const double meshSeconds = clock.seconds();

  // 4. Write 0/ (atomically) and the case's .pvd.
  printSummary(scene, transport, placed, state, meshing, alpha);
  const fs::path written = writeTimeFolder(caseDir, timeName(0.0), state, overwrite);
  const fs::path pvd = writePvd(caseDir);
  std::cout << "\nWrote " << written.string() << " and " << pvd.string() << "\n";
  std::size_t laterTimes = 0;
  for (const TimeFolder& folder : listTimeFolders(caseDir)) laterTimes += folder.value > 0.0;
  if (laterTimes > 0)
    std::cout << "Note: " << laterTimes
              << " later time folder(s) from an earlier run remain; they do not follow from "
                 "this 0/ (cleanCase removes them)\n";
  const double totalSeconds = clock.seconds();
  std::cout << "Wall time " << fixed(totalSeconds, 3) << " s (read and check "
            << fixed(readSeconds, 3) << " s, particles " << fixed(placeSeconds - readSeconds, 3)
            << " s, mesh " << fixed(meshSeconds - placeSeconds, 3) << " s, write "
            << fixed(totalSeconds - meshSeconds, 3) << " s)\nEnd\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return runApplication("blockPfemMesh", [&] { return blockPfemMesh(argc, argv); });
}
