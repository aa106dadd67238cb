#pragma once
// Test support for the film tutorials (binghamFilm, mohrCoulombFilm): run a copy and read
// the last velocity profile across the layer (its `profile` function, velocityProfile) and
// the layer's depth there (its `depth` function, surfaceElevation).
#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

#include "support/CaseRunner.hpp"

namespace pfem::test {

struct FilmProfile {
  double time = 0, depth = 0;
  std::vector<double> u;  // at (k + 0.5)/N of the profile line, k = 0 .. N-1
};

// blockPfemMesh and the solver on the case of `c`, then the last rows of its functions.
inline FilmProfile runFilm(const CaseRunner& c) {
  FilmProfile p;
  EXPECT_EQ(c.run("blockPfemMesh").exitStatus, 0);
  const auto solver = c.run("pfemFoamLikeSolver");
  EXPECT_EQ(solver.exitStatus, 0) << solver.output;
  const auto profile = CaseRunner::table(c.dir() / "postProcessing/profile/0/profile.dat");
  const auto gauge = CaseRunner::table(c.dir() / "postProcessing/depth/0/elevation.dat");
  if (profile.empty() || gauge.empty()) {
    ADD_FAILURE() << "no profile or depth written";
    return p;
  }
  p.time = profile.back()[0];
  p.depth = gauge.back()[1];
  p.u.assign(profile.back().begin() + 1, profile.back().end());
  return p;
}

// The largest |u - analytic(y)| / scale over the samples inside the layer, the profile
// line running from y = 0 to `height`; `sampled` counts them.
inline double worstDifference(const FilmProfile& p, double height,
                              const std::function<double(double)>& analytic, double scale,
                              int& sampled) {
  double worst = 0;
  sampled = 0;
  for (std::size_t k = 0; k < p.u.size(); ++k) {
    const double y = (k + 0.5) / p.u.size() * height;
    if (y > p.depth || std::isnan(p.u[k])) continue;
    worst = std::max(worst, std::abs(p.u[k] - analytic(y)) / scale);
    ++sampled;
  }
  return worst;
}

}  // namespace pfem::test
