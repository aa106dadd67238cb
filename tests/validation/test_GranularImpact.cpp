// granularImpact (tutorials/granularImpact) at one angle, coarse and cut short after the
// impact: what must hold whatever the resolution.
//
//  - No force before the sand can be there. The front of a block released on a slope is
//    bounded by the frictionless shallow-water dam break in the frame that slides down with
//    g sin(theta): in that frame the block collapses under g cos(theta), and its front runs
//    at most at Ritter's 2 sqrt(g cos(theta) H) (H the block's height). So the front is at
//    most 2 sqrt(g cos H) t + g sin t^2 / 2 down the slope, and it cannot reach the obstacle,
//    `runout` away, before the time that makes this the runout; sand with friction arrives
//    later. Until then the obstacle is dry and its force is exactly 0 (no triangle touches it).
//  - The impact: the sand does arrive before the end, and pushes the obstacle down the
//    slope: the force's mean over the steps after first contact is positive along the
//    obstacle's normal (a single step's force scatters, a pull included, as contacts are
//    made and broken at remeshes); no sand is beyond the obstacle before first contact.
//  - Mass: until the first contact the block only flows down an empty flume, and its meshed
//    volume (volume.dat) stays within 4% of the released one: the volume correction keeps
//    it within 1% at most steps, but a remesh of the thin, fast front can take 2.4% at once
//    at this spacing (the worst step seen), which the correction gives back over its
//    relaxation steps. No sand is beyond the obstacle then, and after it the meshed sand
//    beyond the obstacle plus the meshed sand behind it never exceed what was released by
//    more than the same 4%.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "support/CaseRunner.hpp"

using pfem::test::CaseRunner;

namespace {

double entryOf(const std::string& text, const std::string& key) {
  const std::size_t at = text.find("\n" + key + " ");
  EXPECT_NE(at, std::string::npos) << key;
  return std::stod(text.substr(text.find_first_not_of(' ', at + key.size() + 1)));
}

}  // namespace

TEST(GranularImpact, NoForceBeforeTheFrontCanArriveThenAnImpactAndTheSandIsAccountedFor) {
  CaseRunner c("granularImpact");
  const double theta = 60;  // the fastest of the tutorial's angles: the shortest run to contact
  c.setEntry("system/flume", "theta", std::to_string(theta));
  c.setEntry("system/blockPfemMeshDict", "spacing", "0.03");  // H/10
  c.setEntry("system/controlDict", "endTime", "1.1");         // past first contact (0.8 s)
  c.setEntry("system/controlDict", "writeInterval", "0.1");
  ASSERT_EQ(c.run("blockPfemMesh").exitStatus, 0);
  const pfem::test::RunResult solver = c.run("pfemFoamLikeSolver");
  ASSERT_EQ(solver.exitStatus, 0) << solver.output.substr(
      solver.output.size() > 3000 ? solver.output.size() - 3000 : 0);

  const std::string flume = CaseRunner::read(c.dir() / "system" / "flume");
  const double runout = entryOf(flume, "runout"), height = entryOf(flume, "blockHeight");
  const double g = 9.81, angle = theta * std::numbers::pi / 180;
  const double front = 2 * std::sqrt(g * std::cos(angle) * height);  // Ritter's front speed
  const double a = 0.5 * g * std::sin(angle);
  const double earliest = (-front + std::sqrt(front * front + 4 * a * runout)) / (2 * a);

  const auto force =
      CaseRunner::table(c.dir() / "postProcessing" / "wallForce" / "0" / "force.dat");
  ASSERT_FALSE(force.empty());
  double firstContact = -1, impulse = 0, previous = 0;
  for (const auto& row : force) {
    const double t = row[0], fn = row[3];
    if (t < earliest) {
      EXPECT_EQ(fn, 0.0) << "a force on the dry obstacle at t = " << t << " s, before " << earliest
                         << " s";
    }
    if (fn != 0 && firstContact < 0) firstContact = t;
    if (firstContact >= 0) impulse += fn * (t - previous);
    previous = t;
  }
  ASSERT_GT(firstContact, 0.0) << "the sand never reached the obstacle";
  EXPECT_GE(firstContact, earliest);
  EXPECT_GT(impulse, 0.0) << "the obstacle was pulled up the slope on the mean";

  const auto over =
      CaseRunner::table(c.dir() / "postProcessing" / "overtopped" / "0" / "massInRegion.dat");
  const auto kept =
      CaseRunner::table(c.dir() / "postProcessing" / "retained" / "0" / "massInRegion.dat");
  const auto volume = CaseRunner::table(c.dir() / "postProcessing" / "volume" / "0" / "volume.dat");
  ASSERT_EQ(over.size(), volume.size());
  ASSERT_EQ(kept.size(), volume.size());
  const double rho = 1379, released = rho * volume.front()[1];
  ASSERT_GT(released, 0.0);
  for (std::size_t k = 0; k < over.size(); ++k) {
    const double t = over[k][0];
    ASSERT_DOUBLE_EQ(volume[k][0], t);
    if (t < firstContact) {
      EXPECT_EQ(over[k][3], 0.0) << "sand particles beyond the obstacle at t = " << t << " s";
      EXPECT_NEAR(rho * volume[k][1], released, 0.04 * released) << "at t = " << t;
    }
    EXPECT_LE(over[k][1] + kept[k][1], 1.04 * released) << "at t = " << t;
  }
}
