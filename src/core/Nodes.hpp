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

struct Nodes;

// What the particle operations do to a field (see Nodes::forEachField).
enum class Blend {
  mean,   // the mean of the two particles' values
  kept,   // merging: the surviving particle keeps its own value
  owner,  // inserting: the value of the edge's particle end (wall nodes carry no material)
  fresh,  // inserting: the field's value for a new node (its id is set by the caller)
};

// One array of Nodes, declared once: its VTK point-data name (empty for the positions,
// which are the VTK points), what merging two particles into one and inserting one in the
// middle of an edge do to it, and whether it is a history field (present only when a law
// needs it; an empty array is then left alone by every operation). Reordering and
// compacting move every value with its node.
template <class T>
struct NodeField {
  using value_type = T;
  const char* name;
  std::vector<T> Nodes::*values;
  Blend onMerge;
  Blend onInsert;
  bool history = false;
  T initial = T{};  // a new node's value (Nodes::add, Blend::fresh)
};

struct Nodes {
  std::vector<Vector> x;            // position [m]
  std::vector<Vector> u;            // velocity [m/s]
  std::vector<double> p;            // pressure [Pa]
  std::vector<double> h;            // local spacing [m]
  std::vector<std::int64_t> id;     // persistent node id, unique in a case, kept for life
  std::vector<int> material;        // index into materialNames; -1 for wall nodes
  std::vector<int> patch;           // index into patchNames; -1 for particles
  std::vector<std::uint8_t> flags;  // NodeFlag bits
  // Elastic-phase history (paper eq. 6): deviatoric elastic stress (xx, yy, xy).
  // Empty when no material has an elastic phase: a scene pays only for what it uses.
  std::vector<std::array<double, 3>> elasticStress;

  std::vector<std::string> materialNames;  // material index -> name (transportProperties)
  std::vector<std::string> patchNames;     // patch index -> wall name (blockPfemMeshDict)

  // Calls visit(NodeField<T>) for every array above, in this order (the order of the time
  // folder's point data). A new history array (a plastic strain, a 3D stress) is declared
  // here and nowhere else.
  template <class Visitor>
  static void forEachField(Visitor&& visit);

  std::size_t size() const { return x.size(); }
  bool isWall(std::size_t i) const { return flags[i] & NodeFlag::wall; }

  // Appends one node; returns its index. History fields in use get their initial value.
  std::size_t add(const Vector& position, const Vector& velocity, double spacing,
                  std::int64_t nodeId, int materialIndex, int patchIndex, std::uint8_t nodeFlags);

  // Merges particle `from` into particle `into` (each field as its onMerge says); the
  // caller then removes `from`.
  void merge(std::size_t from, std::size_t into);
  // Appends a particle in the middle of nodes a and b (each field as its onInsert says;
  // `owner` is the end whose value an owner field takes) with id nodeId; returns its index.
  std::size_t insertBetween(std::size_t a, std::size_t b, std::size_t owner, std::int64_t nodeId);

  // Capacity for n nodes in every array (history fields only when in use).
  void reserve(std::size_t n);
  // n nodes in every array; the history fields too when withHistory (else they are emptied).
  void resize(std::size_t n, bool withHistory);

  // Keeps the nodes whose keep[i] is true, in order (all arrays, history included).
  void compact(const std::vector<bool>& keep);
  // Applies a new order: order[k] = old index of the node that becomes k.
  void permute(const std::vector<int>& order);

  // Throws std::logic_error if the arrays disagree in length.
  void checkConsistent() const;
};

template <class Visitor>
void Nodes::forEachField(Visitor&& visit) {
  visit(NodeField<Vector>{"", &Nodes::x, Blend::mean, Blend::mean});
  visit(NodeField<std::int64_t>{"nodeId", &Nodes::id, Blend::kept, Blend::fresh});
  visit(NodeField<Vector>{"U", &Nodes::u, Blend::mean, Blend::mean});
  visit(NodeField<double>{"p", &Nodes::p, Blend::mean, Blend::mean});
  visit(NodeField<double>{"h", &Nodes::h, Blend::kept, Blend::mean});
  visit(NodeField<int>{"material", &Nodes::material, Blend::kept, Blend::owner});
  visit(NodeField<int>{"patch", &Nodes::patch, Blend::kept, Blend::fresh, false, -1});
  // Written as one 0/1 array per NodeFlag bit; a new particle is flagged by the mesher.
  visit(NodeField<std::uint8_t>{"flags", &Nodes::flags, Blend::kept, Blend::fresh});
  visit(NodeField<std::array<double, 3>>{"elasticStress", &Nodes::elasticStress, Blend::mean,
                                         Blend::mean, true});
}

}  // namespace pfem
