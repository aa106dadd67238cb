// constant/transportProperties: phases, their models and parameters, every bad value
// reported at its key path.
#include <gtest/gtest.h>

#include <string>

#include "materials/BinghamMohrCoulomb.hpp"
#include "materials/Newtonian.hpp"
#include "materials/TransportProperties.hpp"

using namespace pfem;

namespace {

const std::string goodFile = R"(
FoamFile { format ascii; class dictionary; object transportProperties; }
phases (water landslide);
water
{
    transportModel  Newtonian;
    rho             [1 -3 0 0 0 0 0] 1000;
    mu              [1 -1 -1 0 0 0 0] 1e-3;
}
landslide
{
    transportModel  BinghamMohrCoulomb;
    rho             [1 -3 0 0 0 0 0] 1379;
    mu              1;
    phi             35;
    c               [1 -1 -2 0 0 0 0] 10;
    n               [0 0 1 0 0 0 0] 1000;
    G               1e6;
}
)";

TransportProperties readText(const std::string& text) {
  return TransportProperties::read(Dictionary::fromString(text, "transportProperties"));
}

// Replaces the first occurrence of `from` in the good file.
std::string edited(const std::string& from, const std::string& to) {
  std::string text = goodFile;
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

// The InputError of reading `text`: its key path and message.
InputError errorOf(const std::string& text) {
  try {
    readText(text);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError for:\n" << text;
  return InputError("none");
}

}  // namespace

TEST(TransportProperties, ReadsBothModels) {
  const TransportProperties t = readText(goodFile);
  ASSERT_EQ(t.materials.size(), 2u);
  EXPECT_EQ(t.names(), (std::vector<std::string>{"water", "landslide"}));
  EXPECT_EQ(t.index("landslide"), 1);
  EXPECT_EQ(t.index("oil"), -1);

  const MaterialProperties& water = t.materials[0];
  EXPECT_EQ(water.transportModel(), "Newtonian");
  EXPECT_EQ(water.law->phaseName(), "water");
  EXPECT_DOUBLE_EQ(water.law->density(), 1000.0);
  EXPECT_DOUBLE_EQ(dynamic_cast<const Newtonian&>(*water.law).dynamicViscosity(), 1e-3);
  EXPECT_FALSE(water.shearModulus);
  EXPECT_EQ(water.law->historySize(), 0);

  const MaterialProperties& slide = t.materials[1];
  EXPECT_EQ(slide.transportModel(), "BinghamMohrCoulomb");
  const BinghamMohrCoulomb::Parameters& m =
      dynamic_cast<const BinghamMohrCoulomb&>(*slide.law).parameters();
  EXPECT_DOUBLE_EQ(slide.law->density(), 1379.0);
  EXPECT_DOUBLE_EQ(m.viscosity, 1.0);
  EXPECT_DOUBLE_EQ(m.frictionAngleDegrees, 35.0);
  EXPECT_DOUBLE_EQ(m.cohesion, 10.0);
  EXPECT_DOUBLE_EQ(m.regularization, 1000.0);
  ASSERT_TRUE(slide.shearModulus);
  EXPECT_DOUBLE_EQ(*slide.shearModulus, 1e6);
  EXPECT_EQ(slide.law->historySize(), 3);  // the elastic stress (xx, yy, xy)
}

TEST(TransportProperties, ShearModulusIsOptional) {
  const TransportProperties t = readText(edited("G               1e6;", ""));
  EXPECT_FALSE(t.materials[1].shearModulus);
}

TEST(TransportProperties, EachBadValueIsReportedAtItsKeyPath) {
  struct Case {
    std::string from, to, keyPath, says;
  };
  const std::vector<Case> cases{
      {"1000;\n    mu", "0;\n    mu", "water/rho", "density must be > 0"},
      {"1e-3;", "-1e-3;", "water/mu", "viscosity must be >= 0"},
      {"phi             35;", "phi 90;", "landslide/phi", "[0, 90)"},
      {"phi             35;", "phi -1;", "landslide/phi", "[0, 90)"},
      {"] 10;", "] -5;", "landslide/c", "cohesion must be >= 0"},
      {"] 1000;\n    G", "] 0;\n    G", "landslide/n", "must be > 0"},
      {"G               1e6;", "G 0;", "landslide/G", "shear modulus must be > 0"},
      // Dimensions that do not match what the key means.
      {"rho             [1 -3 0 0 0 0 0] 1000;", "rho [1 -1 -1 0 0 0 0] 1000;", "water/rho", ""},
      {"n               [0 0 1 0 0 0 0]", "n [0 0 -1 0 0 0 0]", "landslide/n", ""},
      // Unknown models and keys, including a parameter the model does not use.
      {"Newtonian;", "Newtonien;", "water/transportModel",
       "'Newtonien' is not a valid transportModel; valid words are: Newtonian, "
       "BinghamMohrCoulomb (did you mean 'Newtonian'?)"},
      {"mu              [1 -1 -1 0 0 0 0] 1e-3;", "mu [1 -1 -1 0 0 0 0] 1e-3; phi 30;", "water/phi",
       "unknown key 'phi'"},
      {"mu              1;", "mu 1; nu 2;", "landslide/nu", "unknown key 'nu'"},
      // Missing parameters.
      {"phi             35;", "", "landslide/phi", ""},
      {"mu              [1 -1 -1 0 0 0 0] 1e-3;", "", "water/mu", ""},
      // Phases without their sub-dictionary, listed twice, or not at all.
      {"phases (water landslide);", "phases (water landslide mud);", "phases", "'mud'"},
      {"phases (water landslide);", "phases (water water landslide);", "phases", "twice"},
      {"phases (water landslide);", "phases ();", "phases", "no phases"},
      // A sub-dictionary that is not a listed phase is an unknown key.
      {"phases (water landslide);", "phases (water);", "landslide", "unknown key 'landslide'"},
  };
  for (const Case& c : cases) {
    const InputError e = errorOf(edited(c.from, c.to));
    EXPECT_EQ(e.keyPath(), c.keyPath) << c.to << "\n" << e.what();
    EXPECT_NE(std::string(e.what()).find(c.says), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("transportProperties"), std::string::npos) << e.what();
    EXPECT_GT(e.where().line, 0) << e.what();
  }
}
