// The OpenFOAM-syntax dictionary reader: every syntax element, and for every malformed
// input an InputError that names the file, the line (and column), the key path, what was
// found and what was expected.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "io/Dictionary.hpp"

namespace fs = std::filesystem;
using pfem::Dictionary;
using pfem::InputError;
using testing::HasSubstr;

namespace {

// A fresh folder per test, removed afterwards; includes need real files.
class TempDir {
 public:
  TempDir() {
    static std::atomic<int> counter{0};
    path_ = fs::temp_directory_path() / ("pfem_test_Dictionary_" + std::to_string(::getpid()) +
                                         "_" + std::to_string(counter++));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  fs::path write(const std::string& name, const std::string& text) const {
    const fs::path file = path_ / name;
    fs::create_directories(file.parent_path());
    std::ofstream(file) << text;
    return file;
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// The InputError that `action` throws; the test fails (with an exception) if it throws none.
template <class Action>
InputError inputErrorOf(Action&& action) {
  try {
    action();
  } catch (const InputError& error) {
    return error;
  }
  throw std::runtime_error("expected an InputError, none was thrown");
}

InputError parseError(const std::string& text, const std::string& fileName = "testDict") {
  return inputErrorOf([&] { Dictionary::fromString(text, fileName); });
}

// Checks where an error points and that its message names the file and the key path.
void expectAt(const InputError& error, const std::string& file, int line, int column,
              const std::string& keyPath) {
  EXPECT_EQ(error.where().file, file) << error.what();
  EXPECT_EQ(error.where().line, line) << error.what();
  if (column > 0) {
    EXPECT_EQ(error.where().column, column) << error.what();
  }
  EXPECT_EQ(error.keyPath(), keyPath) << error.what();
  const std::string what = error.what();
  EXPECT_THAT(what, HasSubstr(file + ":" + std::to_string(line) + ":"));
  if (!keyPath.empty()) {
    EXPECT_THAT(what, HasSubstr("in '" + keyPath + "'"));
  }
}

}  // namespace

// ---- syntax ------------------------------------------------------------------------------

TEST(Dictionary, FoamFileHeaderIsReadButNotAKey) {
  const Dictionary dict = Dictionary::fromString(R"(
FoamFile
{
    version     2.0;
    format      ascii;
    class       dictionary;
    object      controlDict;
}
application pfemFoamLikeSolver;
)");
  EXPECT_EQ(dict.keys(), std::vector<std::string>{"application"});
  EXPECT_EQ(dict.subDict("FoamFile").get<std::string>("object"), "controlDict");
  EXPECT_DOUBLE_EQ(dict.subDict("FoamFile").get<double>("version"), 2.0);
  EXPECT_NO_THROW(dict.checkKeys({"application"}));
}

TEST(Dictionary, HeaderIsOptionalAndEmptyInputIsAnEmptyDictionary) {
  EXPECT_TRUE(Dictionary::fromString("").keys().empty());
  EXPECT_TRUE(Dictionary::fromString("  // only a comment\n").keys().empty());
  EXPECT_EQ(Dictionary::fromString("a 1;").get<int>("a"), 1);
}

TEST(Dictionary, KeysKeepFileOrderAndMultiTokenValuesKeepTheirItems) {
  const Dictionary dict = Dictionary::fromString("zeta 1;\nalpha word \"a string\" 2.5 (1 2);\n");
  EXPECT_EQ(dict.keys(), (std::vector<std::string>{"zeta", "alpha"}));
  const auto& items = dict.entry("alpha").items();
  ASSERT_EQ(items.size(), 4u);
  EXPECT_EQ(items[0].kind, pfem::ValueItem::Kind::word);
  EXPECT_EQ(items[0].text, "word");
  EXPECT_EQ(items[1].kind, pfem::ValueItem::Kind::string);
  EXPECT_EQ(items[1].text, "a string");
  EXPECT_EQ(items[2].kind, pfem::ValueItem::Kind::number);
  EXPECT_DOUBLE_EQ(items[2].number, 2.5);
  EXPECT_FALSE(items[2].isInteger);
  EXPECT_EQ(items[3].kind, pfem::ValueItem::Kind::list);
  EXPECT_EQ(items[3].items.size(), 2u);
  EXPECT_EQ(items[2].where.line, 2);
  EXPECT_EQ(items[2].where.column, 23);
}

TEST(Dictionary, NestedSubDictionariesKnowTheirKeyPaths) {
  const Dictionary dict = Dictionary::fromString(R"(
outer
{
    middle { inner { depth 3; } }
    value 1;
};
)");
  const Dictionary& inner = dict.subDict("outer").subDict("middle").subDict("inner");
  EXPECT_EQ(inner.keyPath(), "outer/middle/inner");
  EXPECT_EQ(inner.entry("depth").keyPath(), "outer/middle/inner/depth");
  EXPECT_EQ(inner.get<int>("depth"), 3);
  EXPECT_TRUE(dict.isDict("outer"));
  EXPECT_FALSE(dict.subDict("outer").isDict("value"));
  EXPECT_EQ(dict.findDict("absent"), nullptr);
  EXPECT_NE(dict.findDict("outer"), nullptr);
}

TEST(Dictionary, ListsWithAndWithoutCount) {
  const Dictionary dict = Dictionary::fromString(R"(
plain (1 2 3);
counted 3(4 5 6);
countedOnOwnLines
2
(
    7
    8
);
empty ();
emptyCounted 0();
uniform 3{0.5};
words (water landslide);
nested ((1 2) (3 4 5));
)");
  EXPECT_EQ(dict.get<std::vector<double>>("plain"), (std::vector<double>{1, 2, 3}));
  EXPECT_EQ(dict.get<std::vector<int>>("counted"), (std::vector<int>{4, 5, 6}));
  EXPECT_EQ(dict.get<std::vector<int>>("countedOnOwnLines"), (std::vector<int>{7, 8}));
  EXPECT_TRUE(dict.get<std::vector<double>>("empty").empty());
  EXPECT_TRUE(dict.get<std::vector<double>>("emptyCounted").empty());
  EXPECT_EQ(dict.get<std::vector<double>>("uniform"), (std::vector<double>{0.5, 0.5, 0.5}));
  EXPECT_EQ(dict.get<std::vector<std::string>>("words"),
            (std::vector<std::string>{"water", "landslide"}));
  EXPECT_EQ(dict.get<std::vector<std::vector<double>>>("nested"),
            (std::vector<std::vector<double>>{{1, 2}, {3, 4, 5}}));
}

TEST(Dictionary, VectorsAndListsOfVectors) {
  const Dictionary dict = Dictionary::fromString(R"(
g (0 -9.81);
openFoamStyle (0 -9.81 0);
points ((0 0) (1.5 0) (1.5 2));
notVector (1 2 3 4);
zNotZero (1 2 3);
)");
  const pfem::Vector g = dict.get<pfem::Vector>("g");
  EXPECT_DOUBLE_EQ(g.x(), 0.0);
  EXPECT_DOUBLE_EQ(g.y(), -9.81);
  EXPECT_DOUBLE_EQ(dict.get<pfem::Vector>("openFoamStyle").y(), -9.81);
  const auto points = dict.get<std::vector<pfem::Vector>>("points");
  ASSERT_EQ(points.size(), 3u);
  EXPECT_DOUBLE_EQ(points[2].x(), 1.5);
  EXPECT_DOUBLE_EQ(points[2].y(), 2.0);
  EXPECT_THAT(inputErrorOf([&] { dict.get<pfem::Vector>("notVector"); }).what(),
              HasSubstr("expected a vector (x y), found list '(1 2 3 4)'"));
  EXPECT_THAT(inputErrorOf([&] { dict.get<pfem::Vector>("zNotZero"); }).what(),
              HasSubstr("z component"));
}

TEST(Dictionary, WordsStringsNumbersAndBooleans) {
  const Dictionary dict = Dictionary::fromString(R"(
word        Newtonian;
string      "with spaces and a \"quote\"";
integer     -42;
real        2.5e-3;
leadingDot  .5;
plus        +3;
big         123456789012;
t1 true; t2 yes; t3 on; f1 false; f2 no; f3 off;
notBool     maybe;
)");
  EXPECT_EQ(dict.get<std::string>("word"), "Newtonian");
  EXPECT_EQ(dict.get<std::string>("string"), "with spaces and a \"quote\"");
  EXPECT_EQ(dict.get<int>("integer"), -42);
  EXPECT_DOUBLE_EQ(dict.get<double>("integer"), -42.0);
  EXPECT_DOUBLE_EQ(dict.get<double>("real"), 2.5e-3);
  EXPECT_DOUBLE_EQ(dict.get<double>("leadingDot"), 0.5);
  EXPECT_EQ(dict.get<int>("plus"), 3);
  EXPECT_EQ(dict.get<std::int64_t>("big"), 123456789012LL);
  for (const char* key : {"t1", "t2", "t3"}) EXPECT_TRUE(dict.get<bool>(key)) << key;
  for (const char* key : {"f1", "f2", "f3"}) EXPECT_FALSE(dict.get<bool>(key)) << key;
  const InputError error = inputErrorOf([&] { dict.get<bool>("notBool"); });
  EXPECT_THAT(error.what(), HasSubstr("found word 'maybe'"));
  EXPECT_THAT(error.what(), HasSubstr("yes/no"));
  EXPECT_THAT(inputErrorOf([&] { dict.get<int>("big"); }).what(), HasSubstr("out of range"));
  EXPECT_THAT(inputErrorOf([&] { dict.get<double>("word"); }).what(),
              HasSubstr("expected a number, found word 'Newtonian'"));
  EXPECT_THAT(inputErrorOf([&] { dict.get<std::string>("real"); }).what(),
              HasSubstr("expected a word or a quoted string, found number '2.5e-3'"));
}

TEST(Dictionary, IntegerLookUpRefusesFractionsButTakesWholeReals) {
  const Dictionary dict =
      Dictionary::fromString("fraction 1.5;\nwhole 2.0;\nexponent 1e3;\n", "numbers");
  const InputError error = inputErrorOf([&] { dict.get<int>("fraction"); });
  expectAt(error, "numbers", 1, 10, "fraction");
  EXPECT_THAT(error.what(), HasSubstr("expected an integer, found '1.5'"));
  EXPECT_EQ(dict.get<int>("whole"), 2);
  EXPECT_EQ(dict.get<int>("exponent"), 1000);
  EXPECT_THAT(
      inputErrorOf([&] { Dictionary::fromString("n (1 2.5);").get<std::vector<int>>("n"); }).what(),
      HasSubstr("element 2 of the list: expected an integer, found '2.5'"));
}

TEST(Dictionary, CommentsOfBothKinds) {
  const Dictionary dict = Dictionary::fromString(R"(
// a line comment
a 1; // after a value
/* a block
   comment over lines; b 99; */
b /* inside */ 2;
c (1 /* in a list */ 2 // and here
   3);
d value// glued to a word
;
)");
  EXPECT_EQ(dict.keys(), (std::vector<std::string>{"a", "b", "c", "d"}));
  EXPECT_EQ(dict.get<int>("b"), 2);
  EXPECT_EQ(dict.get<std::vector<int>>("c"), (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(dict.get<std::string>("d"), "value");
}

TEST(Dictionary, DefaultsApplyOnlyWhenAbsent) {
  const Dictionary dict = Dictionary::fromString("present 3;\n");
  EXPECT_EQ(dict.getOrDefault<int>("present", 7), 3);
  EXPECT_EQ(dict.getOrDefault<int>("absent", 7), 7);
  EXPECT_EQ(dict.getOrDefault<std::string>("absent", "x"), "x");
  EXPECT_TRUE(dict.found("present"));
  EXPECT_FALSE(dict.found("absent"));
}

TEST(Dictionary, LaterDuplicateReplacesAndLaterSubDictionaryMerges) {
  const Dictionary dict = Dictionary::fromString(R"(
a 1;
b { x 1; y 2; }
c 3;
a 10;
b { y 20; z 30; }
)");
  EXPECT_EQ(dict.keys(), (std::vector<std::string>{"a", "b", "c"}));  // replaced in place
  EXPECT_EQ(dict.get<int>("a"), 10);
  const Dictionary& b = dict.subDict("b");
  EXPECT_EQ(b.keys(), (std::vector<std::string>{"x", "y", "z"}));
  EXPECT_EQ(b.get<int>("x"), 1);
  EXPECT_EQ(b.get<int>("y"), 20);
  EXPECT_EQ(b.get<int>("z"), 30);
}

// ---- includes ----------------------------------------------------------------------------

TEST(Dictionary, IncludeIsRelativeToTheIncludingFile) {
  TempDir dir;
  dir.write("case/system/common/defaults", "FoamFile { object defaults; }\nnu 1e-6;\n");
  dir.write("case/system/common/more", "#include \"defaults\"\nrho 1000;\n");
  const fs::path main = dir.write("case/system/main", R"(
FoamFile { object main; }
#include "common/more"
water { #include "common/defaults" }
after $rho;
#includeIfPresent "doesNotExist"
#includeIfPresent "common/defaults"
)");
  const Dictionary dict = Dictionary::fromFile(main);
  EXPECT_EQ(dict.keys(), (std::vector<std::string>{"nu", "rho", "water", "after"}));
  EXPECT_DOUBLE_EQ(dict.get<double>("nu"), 1e-6);
  EXPECT_DOUBLE_EQ(dict.subDict("water").get<double>("nu"), 1e-6);
  EXPECT_EQ(dict.get<int>("after"), 1000);
  // The included files' headers do not replace the file's own.
  EXPECT_EQ(dict.subDict("FoamFile").get<std::string>("object"), "main");
  EXPECT_FALSE(dict.subDict("water").found("FoamFile"));
  // Entries remember the file they came from.
  EXPECT_EQ(fs::path(dict.entry("rho").where().file).filename(), "more");
  EXPECT_EQ(dict.entry("rho").where().line, 2);
}

TEST(Dictionary, MissingIncludeIsAnErrorAtTheDirective) {
  TempDir dir;
  const fs::path main = dir.write("main", "a 1;\nsub\n{\n    #include \"nowhere\"\n}\n");
  const InputError error = inputErrorOf([&] { Dictionary::fromFile(main); });
  expectAt(error, main.string(), 4, 5, "sub");
  EXPECT_THAT(error.what(), HasSubstr("cannot open the included file \"nowhere\""));
  EXPECT_THAT(error.what(), HasSubstr((dir.path() / "nowhere").string()));
}

TEST(Dictionary, IncludeNeedsAQuotedFileName) {
  const InputError error = parseError("#include defaults\n");
  expectAt(error, "testDict", 1, 10, "");
  EXPECT_THAT(error.what(), HasSubstr("expected a quoted file name after '#include', found "
                                      "word 'defaults'"));
}

TEST(Dictionary, IncludeCycleIsReportedWithTheChain) {
  TempDir dir;
  const fs::path a = dir.write("a", "x 1;\n#include \"b\"\n");
  const fs::path b = dir.write("b", "y 2;\n\n#include \"a\"\n");
  const InputError error = inputErrorOf([&] { Dictionary::fromFile(a); });
  expectAt(error, b.string(), 3, 1, "");
  EXPECT_THAT(error.what(), HasSubstr("include cycle: " + a.string() + " -> " + b.string() +
                                      " -> " + a.string()));
  // A file including itself is the shortest cycle.
  const fs::path self = dir.write("self", "#include \"self\"\n");
  EXPECT_THAT(inputErrorOf([&] { Dictionary::fromFile(self); }).what(),
              HasSubstr("include cycle: " + self.string() + " -> " + self.string()));
}

TEST(Dictionary, SameFileIncludedTwiceIsNotACycle) {
  TempDir dir;
  dir.write("common", "n 1;\n");
  const fs::path main = dir.write("main", "a { #include \"common\" }\nb { #include \"common\" }\n");
  const Dictionary dict = Dictionary::fromFile(main);
  EXPECT_EQ(dict.subDict("a").get<int>("n"), 1);
  EXPECT_EQ(dict.subDict("b").get<int>("n"), 1);
}

TEST(Dictionary, MissingFileIsAnErrorNamingIt) {
  const InputError error = inputErrorOf([] { Dictionary::fromFile("/nonexistent/controlDict"); });
  EXPECT_THAT(error.what(), HasSubstr("/nonexistent/controlDict"));
  EXPECT_THAT(error.what(), HasSubstr("no such file"));
}

// ---- macros ------------------------------------------------------------------------------

TEST(Dictionary, MacrosExpandScalarsScopedKeysAndParents) {
  const Dictionary dict = Dictionary::fromString(R"(
rhoWater 1000;
gravity (0 -9.81);
sizes { small 0.01; large 0.1; }
water
{
    rho     $rhoWater;          // found in the parent
    h       $sizes/small;       // scoped
    local   2;
    inner
    {
        up      $../local;      // the parent of inner
        top     $/rhoWater;     // the top level
        braces  ${local};
    }
}
points ($gravity (1 1));
value $sizes/large 3;
)");
  const Dictionary& water = dict.subDict("water");
  EXPECT_EQ(water.get<int>("rho"), 1000);
  EXPECT_DOUBLE_EQ(water.get<double>("h"), 0.01);
  EXPECT_EQ(water.subDict("inner").get<int>("up"), 2);
  EXPECT_EQ(water.subDict("inner").get<int>("top"), 1000);
  EXPECT_EQ(water.subDict("inner").get<int>("braces"), 2);
  const auto points = dict.get<std::vector<pfem::Vector>>("points");
  ASSERT_EQ(points.size(), 2u);
  EXPECT_DOUBLE_EQ(points[0].y(), -9.81);
  EXPECT_EQ(dict.entry("value").items().size(), 2u);
  // Expanded items point at the macro, where the user wrote them.
  EXPECT_EQ(water.entry("rho").items().front().where.line, 7);
}

TEST(Dictionary, MacroNamingASubDictionaryMergesOrCopies) {
  const Dictionary dict = Dictionary::fromString(R"(
defaults { transportModel Newtonian; rho 1; mu 1e-3; }
water { $defaults; rho 1000; }
mud   { rho 1800; $defaults }
copy  $defaults;
)");
  const Dictionary& water = dict.subDict("water");
  EXPECT_EQ(water.get<std::string>("transportModel"), "Newtonian");
  EXPECT_EQ(water.get<int>("rho"), 1000);  // defined after the macro: wins
  EXPECT_DOUBLE_EQ(water.get<double>("mu"), 1e-3);
  EXPECT_EQ(water.entry("mu").keyPath(), "water/mu");
  EXPECT_EQ(dict.subDict("mud").get<int>("rho"), 1);  // the macro came later: it wins
  EXPECT_EQ(dict.subDict("copy").entry("rho").keyPath(), "copy/rho");
  EXPECT_EQ(dict.subDict("defaults").get<int>("rho"), 1);  // the source is untouched
}

TEST(Dictionary, UndefinedMacroIsAnErrorWithTheNearestKey) {
  const InputError error = parseError("viscosity 1;\nwater\n{\n    mu   $viscosty;\n}\n");
  expectAt(error, "testDict", 4, 10, "water/mu");
  EXPECT_THAT(error.what(), HasSubstr("undefined macro '$viscosty'"));
  EXPECT_THAT(error.what(), HasSubstr("did you mean 'viscosity'?"));
  // Macros see only what is defined above them, as in OpenFOAM.
  EXPECT_THAT(parseError("a $b;\nb 1;\n").what(), HasSubstr("undefined macro '$b'"));
  // Scoped look-ups name the missing part.
  const InputError scoped = parseError("sizes { small 1; }\nh $sizes/big;\n");
  expectAt(scoped, "testDict", 2, 3, "h");
  EXPECT_THAT(scoped.what(), HasSubstr("no key 'big' in 'sizes'"));
  EXPECT_THAT(parseError("a $../b;\n").what(), HasSubstr("no dictionary above the top level"));
}

TEST(Dictionary, MacroOfTheWrongKindIsRefused) {
  EXPECT_THAT(parseError("a 1;\nb { $a; }\n").what(), HasSubstr("must name a sub-dictionary"));
  EXPECT_THAT(parseError("d { x 1; }\nb 1 $d;\n").what(),
              HasSubstr("names a sub-dictionary, which can only be a whole value"));
  EXPECT_THAT(parseError("d { x 1; }\nb ($d);\n").what(), HasSubstr("cannot be a list element"));
}

// ---- regex keys --------------------------------------------------------------------------

TEST(Dictionary, QuotedRegexKeysMatchButExactKeysWin) {
  // The delimiter keeps the )" of "(water|mud)" from ending the raw string.
  const Dictionary dict = Dictionary::fromString(R"dict(
"(water|mud)" { rho 1000; }
mud { rho 1800; }
"w.*" { rho 1; }
"plain" 5;
)dict");
  EXPECT_TRUE(dict.found("water"));
  EXPECT_EQ(dict.subDict("water").get<int>("rho"), 1);   // the last pattern defined wins
  EXPECT_EQ(dict.subDict("mud").get<int>("rho"), 1800);  // exact beats the pattern
  EXPECT_FALSE(dict.found("sand"));
  EXPECT_FALSE(dict.found("xwater"));    // a pattern matches the whole key
  EXPECT_EQ(dict.get<int>("plain"), 5);  // no metacharacters: an exact key
  EXPECT_EQ(dict.keys(), (std::vector<std::string>{"mud", "plain"}));
  EXPECT_NO_THROW(dict.checkKeys({"water", "mud", "plain"}));
  EXPECT_THAT(inputErrorOf([&] { dict.checkKeys({"plain"}); }).what(),
              HasSubstr("the pattern \"(water|mud)\" matches none of the valid keys"));
}

TEST(Dictionary, InvalidRegexKeyIsAnError) {
  const InputError error = parseError("\"(water\" 1;\n");
  expectAt(error, "testDict", 1, 1, "(water");
  EXPECT_THAT(error.what(), HasSubstr("invalid regular expression"));
}

// ---- dimensioned entries -----------------------------------------------------------------

TEST(Dictionary, DimensionedEntriesAreCheckedAgainstTheExpectedDimensions) {
  const Dictionary dict = Dictionary::fromString(R"(
mu      [1 -1 -1 0 0 0 0] 1e-3;
nu      nu [0 2 -1 0 0 0 0] 1e-6;
rho     [1 -3 0 0 0] 1000;
plain   2.5;
wrong   [1 -3 0 0 0 0 0] 1;
)",
                                                 "transportProperties");
  using namespace pfem::dimensions;
  EXPECT_DOUBLE_EQ(dict.getDimensioned("mu", dynamicViscosity), 1e-3);
  EXPECT_DOUBLE_EQ(dict.getDimensioned("nu", pfem::Dimensions(0, 2, -1)), 1e-6);
  EXPECT_DOUBLE_EQ(dict.getDimensioned("rho", density), 1000.0);
  EXPECT_DOUBLE_EQ(dict.getDimensioned("plain", pressure), 2.5);
  EXPECT_DOUBLE_EQ(dict.getDimensionedOrDefault("absent", pressure, 7.0), 7.0);
  EXPECT_DOUBLE_EQ(dict.getDimensionedOrDefault("mu", dynamicViscosity, 7.0), 1e-3);
  const InputError error = inputErrorOf([&] { dict.getDimensioned("wrong", dynamicViscosity); });
  expectAt(error, "transportProperties", 6, 9, "wrong");
  EXPECT_THAT(error.what(), HasSubstr("found [1 -3 0 0 0 0 0] (kg m^-3)"));
  EXPECT_THAT(error.what(), HasSubstr("expected [1 -1 -1 0 0 0 0] (kg m^-1 s^-1)"));
  // A plain look-up does not silently drop a dimension set.
  EXPECT_THAT(inputErrorOf([&] { dict.get<double>("mu"); }).what(),
              HasSubstr("this key takes no dimension set"));
  EXPECT_EQ(pfem::dimensions::dynamicViscosity.str(), "[1 -1 -1 0 0 0 0]");
}

TEST(Dictionary, MalformedDimensionSets) {
  const InputError fractional = parseError("mu [1 -1 0.5 0 0 0 0] 1;\n");
  expectAt(fractional, "testDict", 1, 10, "mu");
  EXPECT_THAT(fractional.what(), HasSubstr("'0.5' is not a small integer"));
  const InputError tooFew = parseError("mu [1 -1 -1] 1;\n");
  expectAt(tooFew, "testDict", 1, 4, "mu");
  EXPECT_THAT(tooFew.what(), HasSubstr("expected 7 dimension exponents, found 3"));
  EXPECT_THAT(parseError("mu [kg m] 1;\n").what(),
              HasSubstr("expected a dimension exponent (an integer), found word 'kg'"));
  const InputError unclosed = parseError("mu [1 -1 -1 0 0 0 0;\n");
  expectAt(unclosed, "testDict", 1, 20, "mu");
  EXPECT_THAT(unclosed.what(), HasSubstr("expected ']' to close the dimension set"));
}

// ---- typed look-ups and key checks -------------------------------------------------------

TEST(Dictionary, MissingKeyNamesTheNearestPresentKey) {
  const Dictionary dict =
      Dictionary::fromString("startTime 0;\nendTime 1;\nwriteIntervl 0.1;\n", "controlDict");
  const InputError error = inputErrorOf([&] { dict.get<double>("writeInterval"); });
  expectAt(error, "controlDict", 3, 1, "writeInterval");  // points at the misspelling
  EXPECT_THAT(error.what(), HasSubstr("missing required key 'writeInterval'"));
  EXPECT_THAT(error.what(), HasSubstr("did you mean 'writeInterval'?"));
  const InputError plain = inputErrorOf([&] { dict.get<double>("deltaT"); });
  EXPECT_EQ(plain.keyPath(), "deltaT");
  EXPECT_THAT(plain.what(), HasSubstr("controlDict: error: in 'deltaT': missing required key"));
  const Dictionary nested = Dictionary::fromString("water { rho 1; }\n", "transportProperties");
  const InputError inSub = inputErrorOf([&] { nested.subDict("water").get<double>("mu"); });
  expectAt(inSub, "transportProperties", 1, 1, "water/mu");
}

TEST(Dictionary, CheckKeysRefusesUnknownKeysWithASuggestion) {
  const Dictionary dict = Dictionary::fromString(
      "FoamFile { version 2; }\nendTime 1;\n  writeIntervl 2;\n", "controlDict");
  const InputError error = inputErrorOf([&] {
    dict.checkKeys({"endTime", "writeInterval", "deltaT"});
  });
  expectAt(error, "controlDict", 3, 3, "writeIntervl");
  EXPECT_THAT(error.what(), HasSubstr("unknown key 'writeIntervl'; did you mean 'writeInterval'?"));
  const InputError far = inputErrorOf([&] { dict.checkKeys({"endTime", "deltaT"}); });
  EXPECT_THAT(far.what(), HasSubstr("valid keys are: endTime, deltaT"));
  EXPECT_NO_THROW(dict.checkKeys({"endTime", "writeIntervl"}));
}

TEST(Dictionary, NearestKeyIsCaseInsensitiveAndRefusesDistantWords) {
  EXPECT_EQ(pfem::nearestKey("endtime", {"startTime", "endTime"}), "endTime");
  EXPECT_EQ(pfem::nearestKey("detlaT", {"deltaT", "maxDeltaT"}), "deltaT");  // transposition
  EXPECT_EQ(pfem::nearestKey("rho", {"phi", "mu"}), "");
  EXPECT_EQ(pfem::nearestKey("anything", {}), "");
}

TEST(Dictionary, ValueAndDictionaryKindsAreChecked) {
  const Dictionary dict = Dictionary::fromString("value 1;\nsub { a 1; }\nnone;\n", "d");
  const InputError notDict = inputErrorOf([&] { dict.subDict("value"); });
  expectAt(notDict, "d", 1, 1, "value");
  EXPECT_THAT(notDict.what(), HasSubstr("expected a sub-dictionary { ... }, found the value '1'"));
  EXPECT_THAT(inputErrorOf([&] { dict.findDict("value"); }).what(),
              HasSubstr("expected a sub-dictionary"));
  EXPECT_THAT(inputErrorOf([&] { dict.get<double>("sub"); }).what(),
              HasSubstr("expected a value, found a sub-dictionary"));
  EXPECT_THAT(inputErrorOf([&] { dict.get<double>("none"); }).what(), HasSubstr("has no value"));
  EXPECT_THAT(inputErrorOf([&] { dict.error("value", "custom problem"); }).what(),
              HasSubstr("d:1:1: error: in 'value': custom problem"));
}

TEST(Dictionary, ParsedDictionaryOutlivesMovesAndCopies) {
  // Macros are expanded while parsing, so nothing refers back to the original object.
  auto make = [] {
    Dictionary local = Dictionary::fromString("a 1;\nsub { b $a; deeper { c $../b; } }\n");
    return local;
  };
  Dictionary moved = make();
  Dictionary copied = moved;
  moved = Dictionary();
  EXPECT_TRUE(moved.keys().empty());
  EXPECT_EQ(copied.subDict("sub").subDict("deeper").get<int>("c"), 1);
}

// ---- malformed input ---------------------------------------------------------------------

TEST(Dictionary, MissingSemicolonIsReportedWhereItBelongs) {
  const InputError beforeBrace = parseError("water\n{\n    rho 1000\n}\n", "transportProperties");
  expectAt(beforeBrace, "transportProperties", 3, 13, "water/rho");
  EXPECT_THAT(beforeBrace.what(), HasSubstr("missing ';'"));
  EXPECT_THAT(beforeBrace.what(), HasSubstr("found '}' at line 4, column 1"));
  const InputError atEnd = parseError("a 1;\nendTime 2");
  expectAt(atEnd, "testDict", 2, 10, "endTime");
  EXPECT_THAT(atEnd.what(), HasSubstr("found end of file"));
  const InputError beforeSubDict = parseError("deltaT 0.1\nwater { rho 1; }\n");
  expectAt(beforeSubDict, "testDict", 1, 11, "deltaT");
  EXPECT_THAT(beforeSubDict.what(), HasSubstr("found '{'"));
  // `startTime 0` newline `endTime 1;` is one value; the typed look-up points it out.
  const Dictionary merged = Dictionary::fromString("startTime 0\nendTime 1;\n");
  const InputError joined = inputErrorOf([&] { merged.get<double>("startTime"); });
  EXPECT_THAT(joined.what(), HasSubstr("found 3 items '0 endTime 1'"));
  EXPECT_THAT(joined.what(), HasSubstr("is the ';' missing at the end of line 1?"));
}

TEST(Dictionary, UnclosedSubDictionaryIsReportedAtItsBrace) {
  const InputError error = parseError("a 1;\nwater\n{\n    rho 1;\n", "transportProperties");
  expectAt(error, "transportProperties", 3, 1, "water");
  EXPECT_THAT(error.what(), HasSubstr("not closed: found end of file, expected '}'"));
}

TEST(Dictionary, ExtraClosingBraceIsReported) {
  const InputError error = parseError("water\n{\n    rho 1;\n}\n}\n", "transportProperties");
  expectAt(error, "transportProperties", 5, 1, "");
  EXPECT_THAT(error.what(), HasSubstr("unexpected '}': no sub-dictionary is open"));
  // A brace too many inside an included file is that file's error.
  TempDir dir;
  dir.write("inc", "x 1;\n}\n");
  const fs::path main = dir.write("main", "sub { #include \"inc\" }\n");
  const InputError included = inputErrorOf([&] { Dictionary::fromFile(main); });
  expectAt(included, (dir.path() / "inc").string(), 2, 1, "sub");
}

TEST(Dictionary, UnbalancedParenthesesAreReported) {
  const InputError unclosed = parseError("points\n(\n    (0 0)\n    (1 0)\n", "blockPfemMeshDict");
  expectAt(unclosed, "blockPfemMeshDict", 2, 1, "points");
  EXPECT_THAT(unclosed.what(), HasSubstr("not closed: found end of file, expected ')'"));
  const InputError semicolon = parseError("points ((0 0) (1 0);\n");
  expectAt(semicolon, "testDict", 1, 20, "points");
  EXPECT_THAT(semicolon.what(), HasSubstr("expected ')' to close the list opened at line 1, "
                                          "column 8, found ';'"));
  const InputError extra = parseError("points (0 0));\n");
  expectAt(extra, "testDict", 1, 13, "points");
  EXPECT_THAT(extra.what(), HasSubstr("unexpected ')'"));
}

TEST(Dictionary, UnterminatedCommentIsReportedWhereItOpens) {
  const InputError error = parseError("a 1;\nb 2; /* never\nclosed\n", "controlDict");
  expectAt(error, "controlDict", 2, 6, "");
  EXPECT_THAT(error.what(), HasSubstr("unterminated comment"));
  const InputError inSub = parseError("water\n{\n  rho 1; /* open\n}\n", "t");
  expectAt(inSub, "t", 3, 10, "water");
}

TEST(Dictionary, UnterminatedStringIsReportedWhereItOpens) {
  const InputError error =
      parseError("water\n{\n    model \"Newtonian;\n    rho 1;\n}\n", "transportProperties");
  expectAt(error, "transportProperties", 3, 11, "water/model");
  EXPECT_THAT(error.what(), HasSubstr("unterminated string"));
}

TEST(Dictionary, BadNumbersAreReportedWithTheKey) {
  const InputError dots = parseError("water\n{\n    rho 1.2.3;\n}\n", "transportProperties");
  expectAt(dots, "transportProperties", 3, 9, "water/rho");
  EXPECT_THAT(dots.what(), HasSubstr("bad number '1.2.3'"));
  EXPECT_THAT(dots.what(), HasSubstr("expected a number such as"));
  const InputError exponent = parseError("deltaT 1e;\n");
  expectAt(exponent, "testDict", 1, 8, "deltaT");
  EXPECT_THAT(exponent.what(), HasSubstr("bad number '1e'"));
  const InputError inList = parseError("p (1 2x 3);\n");
  expectAt(inList, "testDict", 1, 6, "p");
  EXPECT_THAT(parseError("x 1e999;\n").what(), HasSubstr("bad number '1e999'"));
}

TEST(Dictionary, WrongCountInCountedList) {
  const InputError error = parseError("sub\n{\n    values 3(1 2);\n}\n");
  expectAt(error, "testDict", 3, 12, "sub/values");
  EXPECT_THAT(error.what(), HasSubstr("the list declares 3 items but has 2"));
}

TEST(Dictionary, UnsupportedDirectivesAreRefused) {
  for (const std::string directive :
       {"calc", "codeStream", "includeEtc", "includeFunc", "inputMode", "remove", "madeUp"}) {
    const InputError error = parseError("a 1;\nsub\n{\n  #" + directive + " \"x\"\n}\n");
    expectAt(error, "testDict", 4, 3, "sub");
    EXPECT_THAT(error.what(), HasSubstr("directive '#" + directive + "' is not supported"));
    EXPECT_THAT(error.what(), HasSubstr("only #include \"file\" and #includeIfPresent"));
  }
  const InputError inValue = parseError("a #calc \"1 + 2\";\n");
  expectAt(inValue, "testDict", 1, 3, "a");
  EXPECT_THAT(inValue.what(), HasSubstr("'#calc' is not supported"));
  EXPECT_THAT(parseError("code #{ int x; #};\n").what(), HasSubstr("'#{' code blocks"));
}

TEST(Dictionary, OtherStructuralErrors) {
  EXPECT_THAT(parseError("(1 2);\n").what(), HasSubstr("expected a key"));
  EXPECT_THAT(parseError("12 3;\n").what(), HasSubstr("expected a key (a word, or a quoted "
                                                      "pattern), found number '12'"));
  EXPECT_THAT(parseError("walls ( { a 1; } );\n").what(),
              HasSubstr("sub-dictionaries inside lists are not supported"));
  EXPECT_THAT(parseError("x $;\n").what(), HasSubstr("expected a name after '$'"));
}

// ---- #eval -------------------------------------------------------------------------------

namespace {

double evaluated(const std::string& expression, const std::string& before = "") {
  return Dictionary::fromString(before + "x #eval{" + expression + "};\n").get<double>("x");
}

}  // namespace

TEST(DictionaryEval, ArithmeticWithPrecedenceAndAssociativity) {
  EXPECT_DOUBLE_EQ(evaluated("1 + 2*3"), 7.0);
  EXPECT_DOUBLE_EQ(evaluated("(1 + 2)*3"), 9.0);
  EXPECT_DOUBLE_EQ(evaluated("8 - 3 - 2"), 3.0);  // left to right
  EXPECT_DOUBLE_EQ(evaluated("8 / 4 / 2"), 1.0);
  EXPECT_DOUBLE_EQ(evaluated("2^3^2"), 512.0);  // right to left: 2^(3^2)
  EXPECT_DOUBLE_EQ(evaluated("-2^2"), -4.0);    // ^ binds tighter than the sign
  EXPECT_DOUBLE_EQ(evaluated("2^-1"), 0.5);
  EXPECT_DOUBLE_EQ(evaluated("2*-3"), -6.0);
  EXPECT_DOUBLE_EQ(evaluated("--3"), 3.0);
  EXPECT_DOUBLE_EQ(evaluated("+.5e1"), 5.0);
  EXPECT_DOUBLE_EQ(evaluated("1.5E-3 * 1e3"), 1.5);
  EXPECT_DOUBLE_EQ(evaluated("\n  1 +\n  2\n"), 3.0);  // white space and lines anywhere
}

TEST(DictionaryEval, FunctionsAsOpenFoamNamesThem) {
  const double pi = 3.14159265358979323846;
  EXPECT_DOUBLE_EQ(evaluated("pi()"), pi);
  EXPECT_DOUBLE_EQ(evaluated("degToRad(180)"), pi);
  EXPECT_DOUBLE_EQ(evaluated("radToDeg(pi())"), 180.0);
  EXPECT_DOUBLE_EQ(evaluated("90*degToRad()"), pi / 2);  // the factor alone, as OpenFOAM's
  EXPECT_DOUBLE_EQ(evaluated("radToDeg()"), 180.0 / pi);
  EXPECT_NEAR(evaluated("sin(degToRad(30))"), 0.5, 1e-15);
  EXPECT_NEAR(evaluated("cos(pi()/3)"), 0.5, 1e-15);
  EXPECT_NEAR(evaluated("tan(pi()/4)"), 1.0, 1e-15);
  EXPECT_NEAR(evaluated("radToDeg(asin(0.5))"), 30.0, 1e-12);
  EXPECT_NEAR(evaluated("radToDeg(acos(0.5))"), 60.0, 1e-12);
  EXPECT_NEAR(evaluated("radToDeg(atan(1))"), 45.0, 1e-12);
  EXPECT_NEAR(evaluated("radToDeg(atan2(1, -1))"), 135.0, 1e-12);
  EXPECT_DOUBLE_EQ(evaluated("sqrt(2)^2"), 2.0000000000000004);
  EXPECT_DOUBLE_EQ(evaluated("pow(2, 10)"), 1024.0);
  EXPECT_DOUBLE_EQ(evaluated("exp(log(3))"), 3.0000000000000004);
  EXPECT_DOUBLE_EQ(evaluated("log10(1000)"), 3.0);
  EXPECT_DOUBLE_EQ(evaluated("abs(-2) + mag(-3) + sqr(2)"), 9.0);
  EXPECT_DOUBLE_EQ(evaluated("min(3, -1, 2) + max(3, 7)"), 6.0);
  EXPECT_DOUBLE_EQ(evaluated("hypot(3, 4)"), 5.0);
  EXPECT_DOUBLE_EQ(evaluated("floor(2.5) + ceil(2.5) + round(2.5)"), 8.0);
  EXPECT_DOUBLE_EQ(evaluated("cosh(0) + sinh(0) + tanh(0)"), 1.0);
}

TEST(DictionaryEval, MacrosAreExpandedWithTheirScope) {
  EXPECT_DOUBLE_EQ(evaluated("$a * 2", "a 1.5;\n"), 3.0);
  EXPECT_DOUBLE_EQ(evaluated("$length/2", "length 3;\n"), 1.5);  // '/' before a digit divides
  EXPECT_DOUBLE_EQ(evaluated("${a}/$b", "a 3; b 4;\n"), 0.75);
  EXPECT_DOUBLE_EQ(evaluated("$sub/h + 1", "sub { h 2; }\n"), 3.0);  // a scoped name
  const Dictionary d = Dictionary::fromString(
      "theta 30;\nflume { top #eval{ 2*sin(degToRad($theta)) }; back #eval{ -$top }; "
      "up #eval{ $../theta + 1 }; }\n");
  EXPECT_NEAR(d.subDict("flume").get<double>("top"), 1.0, 1e-15);
  EXPECT_NEAR(d.subDict("flume").get<double>("back"), -1.0, 1e-15);
  EXPECT_DOUBLE_EQ(d.subDict("flume").get<double>("up"), 31.0);
  // An evaluated value is a macro like any other.
  EXPECT_DOUBLE_EQ(evaluated("$b + 1", "a 2;\nb #eval{ $a^2 };\n"), 5.0);
}

TEST(DictionaryEval, QuotedFormInListsAndIntegers) {
  const Dictionary d = Dictionary::fromString(
      "theta 60;\n"
      "normal (#eval \"cos(degToRad($theta))\" #eval{ -sin(degToRad($theta)) });\n"
      "n #eval{ 2*3 };\nhalf #eval{ 3/2 };\n");
  const pfem::Vector normal = d.get<pfem::Vector>("normal");
  EXPECT_NEAR(normal.x(), 0.5, 1e-15);
  EXPECT_NEAR(normal.y(), -std::sqrt(3.0) / 2, 1e-15);
  EXPECT_EQ(d.get<int>("n"), 6);  // an integral result reads as an integer
  EXPECT_THROW(d.get<int>("half"), InputError);
  EXPECT_DOUBLE_EQ(d.get<double>("half"), 1.5);
  // The value reads back exactly: the text is the shortest round-trip form.
  EXPECT_EQ(Dictionary::fromString("x #eval{ 0.1 + 0.2 };").get<double>("x"), 0.1 + 0.2);
}

TEST(DictionaryEval, ErrorsNameTheFileTheLineAndWhatWasExpected) {
  const InputError unknown = parseError("a 1;\nx #eval{ 2 * sine(1) };\n");
  expectAt(unknown, "testDict", 2, 14, "x");
  EXPECT_THAT(unknown.what(), HasSubstr("unknown function or name 'sine'; did you mean 'sin'?"));
  const InputError missing = parseError("x #eval{ (1 + 2 };\n");
  expectAt(missing, "testDict", 1, 17, "x");
  EXPECT_THAT(missing.what(), HasSubstr("expected ')' to close the '(' at line 1, column 10"));
  const InputError trailing = parseError("x #eval{ 1 2 };\n");
  expectAt(trailing, "testDict", 1, 12, "x");
  EXPECT_THAT(trailing.what(), HasSubstr("unexpected '2' after a complete expression"));
  const InputError operand = parseError("x #eval{\n  1 + * 2 };\n");
  expectAt(operand, "testDict", 2, 7, "x");
  EXPECT_THAT(operand.what(), HasSubstr("expected a number, a $macro, a function"));
  EXPECT_THAT(parseError("x #eval{ };\n").what(), HasSubstr("an empty expression"));
  EXPECT_THAT(parseError("x #eval{ 2e };\n").what(), HasSubstr("bad number '2e'"));
  EXPECT_THAT(parseError("x #eval{ pi };\n").what(), HasSubstr("(write pi())"));
  EXPECT_THAT(parseError("x #eval{ atan2(1) };\n").what(),
              HasSubstr("'atan2' takes 2 arguments, found 1"));
  EXPECT_THAT(parseError("x #eval{ sin(1, 2) };\n").what(),
              HasSubstr("'sin' takes 1 argument, found 2"));
  EXPECT_THAT(parseError("x #eval{ min(1) };\n").what(),
              HasSubstr("'min' takes at least 2 arguments, found 1"));
  EXPECT_THAT(parseError("x #eval{ 1 + 2;\n").what(), HasSubstr("is not closed"));
  EXPECT_THAT(parseError("x #eval 1 + 2;\n").what(), HasSubstr("expected '{' or '\"' after"));
  EXPECT_THAT(parseError("x #eval \"1 + 2;\n").what(), HasSubstr("unterminated string"));
  const InputError topLevel = parseError("#eval{ 1 };\n");
  EXPECT_THAT(topLevel.what(), HasSubstr("'#eval' gives a value, not entries"));
  const InputError semicolon = parseError("x #eval{ 1 }\nsub { a 1; }\n");
  expectAt(semicolon, "testDict", 1, 13, "x");
  EXPECT_THAT(semicolon.what(), HasSubstr("missing ';'"));
}

TEST(DictionaryEval, DivisionByZeroAndNonFiniteResultsAreRefused) {
  const InputError zero = parseError("a 0;\nx #eval{ 1 / ($a * 2) };\n");
  expectAt(zero, "testDict", 2, 14, "x");
  EXPECT_THAT(zero.what(), HasSubstr("division by zero"));
  const InputError root = parseError("x #eval{ sqrt(-1) };\n");
  expectAt(root, "testDict", 1, 10, "x");
  EXPECT_THAT(root.what(), HasSubstr("sqrt(-1) is not a finite number (not a number)"));
  EXPECT_THAT(parseError("x #eval{ log(0) };\n").what(),
              HasSubstr("log(0) is not a finite number (infinite)"));
  EXPECT_THAT(parseError("x #eval{ asin(2) };\n").what(), HasSubstr("asin(2) is not a finite"));
  EXPECT_THAT(parseError("x #eval{ 1e300 * 1e300 };\n").what(),
              HasSubstr("the product is not a finite number (infinite)"));
  EXPECT_THAT(parseError("x #eval{ 10^400 };\n").what(), HasSubstr("the power 10^400"));
  EXPECT_THAT(parseError("x #eval{ exp(1000) - 1 };\n").what(),
              HasSubstr("exp(1000) is not a finite"));
}

TEST(DictionaryEval, MacroErrors) {
  const InputError undefined = parseError("theta 30;\nx #eval{ sin($thetaa) };\n");
  expectAt(undefined, "testDict", 2, 14, "x");
  EXPECT_THAT(undefined.what(), HasSubstr("undefined macro '$thetaa'"));
  EXPECT_THAT(undefined.what(), HasSubstr("did you mean 'theta'?"));
  EXPECT_THAT(parseError("p (1 2);\nx #eval{ $p };\n").what(),
              HasSubstr("macro '$p' in #eval must name one number, but 'p' is '(1 2)'"));
  EXPECT_THAT(parseError("s { a 1; }\nx #eval{ $s };\n").what(),
              HasSubstr("but 's' is a sub-dictionary"));
  EXPECT_THAT(parseError("w word;\nx #eval{ $w };\n").what(), HasSubstr("but 'w' is 'word'"));
  EXPECT_THAT(parseError("x #eval{ $ };\n").what(), HasSubstr("expected a name after '$'"));
  EXPECT_THAT(parseError("x #eval{ ${a };\n").what(), HasSubstr("is not closed"));
}

TEST(DictionaryEval, HostileExpressionsAreRefusedCheaply) {
  // Deep nesting is refused before it costs stack.
  EXPECT_THAT(
      parseError("x #eval{ " + std::string(5000, '(') + "1" + std::string(5000, ')') + " };\n")
          .what(),
      HasSubstr("longer than"));
  EXPECT_THAT(
      parseError("x #eval{ " + std::string(200, '(') + "1" + std::string(200, ')') + " };\n")
          .what(),
      HasSubstr("nests more than 100 levels"));
  EXPECT_THAT(parseError("x #eval{ " + std::string(300, '-') + "1 };\n").what(),
              HasSubstr("nests more than 100 levels"));
  EXPECT_THAT(parseError("x #eval{ 1 \x01 };\n").what(), HasSubstr("a control character"));
}
