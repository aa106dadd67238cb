#pragma once
// The node store: particles (which carry the fluid) and fixed wall nodes, in one
// structure-of-arrays so that meshing, assembly and output see one numbering.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/Vector.hpp"

namespace pfem {

// Bits of Nodes::flags.
namespace NodeFlag {
inline constexpr std::uint8_t wall = 1;         // fixed wall node (belongs to a patch)
inline constexpr std::uint8_t freeSurface = 2;  // particle on the boundary of the mesh (p = 0)
inline constexpr std::uint8_t isolated = 4;     // particle in no element: moves ballistically
inline constexpr std::uint8_t interface = 8;    // particle next to a particle of another material
}  // namespace NodeFlag

struct Nodes {
  std::vector<Vector> x;             // position [m]
  std::vector<Vector> u;             // velocity [m/s]
  std::vector<double> p;             // pressure [Pa]
  std::vector<double> h;             // local spacing [m]
  std::vector<std::int64_t> id;      // persistent node id, unique in a case, kept for life
  std::vector<int> material;         // index into materialNames; -1 for wall nodes
  std::vector<int> patch;            // index into patchNames; -1 for particles
  std::vector<std::uint8_t> flags;   // NodeFlag bits
  // Elastic-phase history (paper eq. 6): deviatoric elastic stress (xx, yy, xy).
  // Empty when no material has an elastic phase: a scene pays only for what it uses.
  std::vector<std::array<double, 3>> elasticStress;

  std::vector<std::string> materialNames;  // material index -> name (transportProperties)
  std::vector<std::string> patchNames;     // patch index -> wall name (blockPfemMeshDict)

  std::size_t size() const { return x.size(); }
  bool isWall(std::size_t i) const { return flags[i] & NodeFlag::wall; }

  // Appends one node; returns its index.
  std::size_t add(const Vector& position, const Vector& velocity, double spacing,
                  std::int64_t nodeId, int materialIndex, int patchIndex, std::uint8_t nodeFlags);

  // Capacity for n nodes in every array (elasticStress only when it is in use).
  void reserve(std::size_t n);
  // n nodes in every array; elasticStress too when withElasticStress (else it is emptied).
  void resize(std::size_t n, bool withElasticStress);

  // Keeps the nodes whose keep[i] is true, in order (all arrays, history included).
  void compact(const std::vector<bool>& keep);

  // Throws std::logic_error if the arrays disagree in length.
  void checkConsistent() const;
};

}  // namespace pfem
