#pragma once
// SI dimension sets as OpenFOAM writes them: [mass length time temperature moles current
// luminous-intensity], e.g. dynamic viscosity [1 -1 -1 0 0 0 0].
#include <array>
#include <string>

namespace pfem {

struct Dimensions {
  std::array<int, 7> exponents{};  // kg m s K mol A cd

  constexpr Dimensions() = default;
  constexpr Dimensions(int kg, int m, int s, int K = 0, int mol = 0, int A = 0, int cd = 0)
      : exponents{kg, m, s, K, mol, A, cd} {}
  constexpr bool operator==(const Dimensions&) const = default;
  std::string str() const;  // "[1 -1 -1 0 0 0 0]"
};

namespace dimensions {
inline constexpr Dimensions dimless{0, 0, 0};
inline constexpr Dimensions length{0, 1, 0};
inline constexpr Dimensions time{0, 0, 1};
inline constexpr Dimensions velocity{0, 1, -1};
inline constexpr Dimensions acceleration{0, 1, -2};
inline constexpr Dimensions density{1, -3, 0};
inline constexpr Dimensions pressure{1, -1, -2};          // also stress, shear modulus
inline constexpr Dimensions dynamicViscosity{1, -1, -1};  // Pa s
inline constexpr Dimensions slipCoefficient{-1, 2, 1};    // beta: (m/s) / Pa
}  // namespace dimensions

}  // namespace pfem
