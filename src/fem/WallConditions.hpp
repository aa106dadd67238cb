#pragma once
// The boundary conditions the step solver reads (doc/theory.md, "Boundary conditions"):
// each wall patch has a condition object, built from the case, that gives each of its
// nodes a constraint; free-surface particles get p = 0. The degree-of-freedom numbering
// takes these constraints (fem/DofNumbering.hpp), not the node flags.
//
// constant/wallConditions (optional; a patch it does not name is noSlip):
//   tank { type noSlip; }
// The slip law of the paper's eq. 4 (`type slip; beta ...; tau0 ...;`) is the next type:
// it will constrain only the normal velocity of its nodes (see fem/WallNormals.hpp).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/CaseState.hpp"
#include "io/Dictionary.hpp"

namespace pfem::fem {

// Which values of a node are prescribed (all to zero so far, so no lifting is needed).
struct NodeConstraint {
  std::uint8_t fixed = 0;  // bit c: component c (0..dim-1 the velocity, dim the pressure)

  static constexpr std::uint8_t velocity = (1u << dim) - 1;
  static constexpr std::uint8_t pressure = 1u << dim;
  bool isFixed(int component) const { return fixed & (1u << component); }
};

class WallCondition {
 public:
  virtual ~WallCondition() = default;
  virtual const std::string& type() const = 0;
  // The constraint of a wall node of this patch (`normal`: its wall normal, into the fluid).
  virtual NodeConstraint constraint(const Vector& normal) const = 0;
};

// u = 0 on the wall.
class NoSlip final : public WallCondition {
 public:
  static inline const std::string typeName = "noSlip";
  const std::string& type() const override { return typeName; }
  NodeConstraint constraint(const Vector& /*normal*/) const override {
    return {NodeConstraint::velocity};
  }
};

class WallConditions {
 public:
  // Every patch noSlip.
  explicit WallConditions(const std::vector<std::string>& patchNames = {});
  // From constant/wallConditions (nullptr: none, all noSlip). InputError for a name that
  // is no patch, an unknown type (both with "did you mean") or an unknown key.
  static WallConditions read(const Dictionary* dict, const std::vector<std::string>& patchNames);

  // The condition of patch `patch` (a Nodes::patch index); noSlip beyond the patches read.
  const WallCondition& operator[](int patch) const;

  // Each node's constraint: a wall node its patch's, a free-surface particle p = 0, others
  // none. normals: per node, into the fluid (WallNormals::ofNodes); empty: zero vectors.
  std::vector<NodeConstraint> constraints(const Nodes& nodes,
                                          const std::vector<Vector>& normals = {}) const;

 private:
  std::vector<std::shared_ptr<const WallCondition>> conditions_;
};

}  // namespace pfem::fem
