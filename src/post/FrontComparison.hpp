#pragma once
// Scoring a simulated surge front against Martin & Moyce (1952) (doc/theory.md,
// "References"): in dimensionless form Z = x / a, T = t sqrt(2 g / a) (n^2 = 2), the relative
// RMS error of Z over the experimental points with T in [Tmin, Tmax], after the best single
// delay dT in [0, dTmax] of the simulated curve. The experiment's gate takes time to open,
// so an accurate simulation runs ahead by a nearly constant dT; the delay is reported.
#include <vector>

namespace pfem {

struct FrontComparison {
  double rawError = 0.0;      // relative RMS error with no delay
  double delayedError = 0.0;  // relative RMS error after the best delay
  double delay = 0.0;         // the best dT (dimensionless)
  int points = 0;             // experimental points compared
};

// simulatedT, simulatedZ: the simulated curve (T increasing). reference: (T, Z) points.
// Points whose delayed T falls outside the simulated curve are not compared.
FrontComparison compareFront(const std::vector<double>& simulatedT,
                             const std::vector<double>& simulatedZ,
                             const std::vector<double>& referenceT,
                             const std::vector<double>& referenceZ, double Tmin = 0.8,
                             double Tmax = 3.3, double maxDelay = 0.3);

// Linear interpolation of (t, y) at s (t increasing); clamps outside.
double interpolate(const std::vector<double>& t, const std::vector<double>& y, double s);

}  // namespace pfem
