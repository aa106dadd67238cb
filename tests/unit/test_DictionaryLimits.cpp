// Hostile dictionaries (issue 12, rows 1-3, 8, 9): input built to exhaust the stack,
// the memory or the time of the reader gets an InputError naming the file, the line and
// the limit, instead of a crash or gigabytes. Each input is built here, a little past
// its limit (the limits are what make larger inputs equivalent).
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "io/Dictionary.hpp"

namespace fs = std::filesystem;
using pfem::Dictionary;
using pfem::DictionaryLimits;
using pfem::InputError;
using testing::HasSubstr;
using testing::Not;

namespace {

InputError parseError(const std::string& text, const std::string& fileName = "hostileDict") {
  try {
    Dictionary::fromString(text, fileName);
  } catch (const InputError& error) {
    return error;
  }
  throw std::runtime_error("expected an InputError, none was thrown");
}

std::string repeat(const std::string& text, std::size_t times) {
  std::string result;
  result.reserve(text.size() * times);
  for (std::size_t i = 0; i < times; ++i) result += text;
  return result;
}

const std::string depthLimit = std::to_string(DictionaryLimits::nestingDepth);

}  // namespace

// ---- row 1: nesting ----------------------------------------------------------------------

TEST(DictionaryLimits, SubDictionariesTenThousandDeepAreRefusedAtTheLimit) {
  const InputError error = parseError("a\n" + repeat("{ b ", 10000) + repeat("}", 10000));
  EXPECT_EQ(error.where().file, "hostileDict");
  EXPECT_EQ(error.where().line, 2);
  EXPECT_THAT(error.what(), HasSubstr("nested more than " + depthLimit + " levels deep"));
}

TEST(DictionaryLimits, NestingUpToTheLimitIsRead) {
  const std::size_t levels = DictionaryLimits::nestingDepth;
  const Dictionary dict = Dictionary::fromString(
      "a " + repeat("{ a ", levels - 1) + "{ x 1; }" + repeat("}", levels - 1) + "\nlist " +
      repeat("(", levels) + "1" + repeat(")", levels) + ";");
  const Dictionary* inner = &dict;
  for (std::size_t i = 0; i < levels; ++i) inner = &inner->subDict("a");
  EXPECT_EQ(inner->get<int>("x"), 1);
  EXPECT_TRUE(dict.found("list"));
}

TEST(DictionaryLimits, ListsTenThousandDeepAreRefused) {
  const InputError error = parseError("x 1;\na " + repeat("(", 10000) + repeat(")", 10000) + ";");
  EXPECT_EQ(error.where().line, 2);
  EXPECT_EQ(error.keyPath(), "a");
  EXPECT_THAT(error.what(), HasSubstr("nested more than " + depthLimit));
}

TEST(DictionaryLimits, UniformListsNestedTenThousandDeepAreRefused) {
  const InputError error = parseError("a " + repeat("1{", 10000) + "0" + repeat("}", 10000) + ";");
  EXPECT_THAT(error.what(), HasSubstr("nested more than " + depthLimit));
}

TEST(DictionaryLimits, MacrosCannotBuildNestingBeyondTheLimit) {
  // Each line wraps the one before in one more list (or sub-dictionary): no single line
  // is deep, but the copies would be.
  std::string lists = "l0 1;\n", dicts = "d0 { x 1; }\n";
  for (int i = 1; i <= 2 * DictionaryLimits::nestingDepth; ++i) {
    lists += "l" + std::to_string(i) + " ($l" + std::to_string(i - 1) + ");\n";
    dicts += "d" + std::to_string(i) + " { x $d" + std::to_string(i - 1) + "; }\n";
  }
  const InputError listError = parseError(lists);
  EXPECT_EQ(listError.where().line, DictionaryLimits::nestingDepth + 2);
  EXPECT_THAT(listError.what(), HasSubstr("reader's limit is " + depthLimit));
  const InputError dictError = parseError(dicts);
  EXPECT_THAT(dictError.what(), HasSubstr("reader's limit is " + depthLimit));
  // Merging `$name;` into a sub-dictionary counts its depth as well.
  std::string merges = "m0 { x 1; }\n";
  for (int i = 1; i <= DictionaryLimits::nestingDepth; ++i)
    merges += "m" + std::to_string(i) + " { y { $m" + std::to_string(i - 1) + "; } }\n";
  EXPECT_THAT(parseError(merges).what(), HasSubstr("reader's limit is " + depthLimit));
}

// ---- row 8: size -------------------------------------------------------------------------

TEST(DictionaryLimits, TenMillionUniformListIsRefusedBeforeItsValueIsRead) {
  const InputError error = parseError("x 1;\npoints 10000000{(1 2)};");
  EXPECT_EQ(error.where().line, 2);
  EXPECT_EQ(error.keyPath(), "points");
  EXPECT_THAT(error.what(), HasSubstr("10000000{...}"));
  EXPECT_THAT(error.what(), HasSubstr(std::to_string(DictionaryLimits::valueItems)));
  // Under the limit by count but not once each copy's items are counted.
  EXPECT_THAT(parseError("points 400000{(1 2)};").what(), HasSubstr("reader's limit"));
  EXPECT_EQ(
      Dictionary::fromString("points 1000{(1 2)};").get<std::vector<pfem::Vector>>("points").size(),
      1000u);
}

TEST(DictionaryLimits, MacroCopiesThatMultiplyAreRefused) {
  // Each line holds ten copies of the one before: 10^7 values by line 7.
  std::string text = "a0 (1 2 3 4 5 6 7 8 9 10);\n";
  for (int i = 1; i <= 7; ++i) {
    text += "a" + std::to_string(i) + " (";
    for (int k = 0; k < 10; ++k) text += " $a" + std::to_string(i - 1);
    text += ");\n";
  }
  const InputError error = parseError(text);
  EXPECT_THAT(error.what(), HasSubstr("values and entries, the reader's limit"));
  EXPECT_GE(error.where().line, 6);
}

TEST(DictionaryLimits, TenMegabyteKeyIsRefusedAtItsStart) {
  const std::string longKey(10'000'000, 'k');
  const InputError error = parseError("a 1;\n" + longKey + " 1;");
  EXPECT_EQ(error.where().line, 2);
  EXPECT_EQ(error.where().column, 1);
  EXPECT_THAT(error.what(),
              HasSubstr(std::to_string(DictionaryLimits::tokenLength) + " characters"));
  EXPECT_LT(std::string(error.what()).size(), 1000u);
  // Just over the key limit (and under the token limit): the key limit names itself.
  const InputError keyError = parseError(std::string(DictionaryLimits::keyLength + 1, 'k') + " 1;");
  EXPECT_THAT(keyError.what(),
              HasSubstr("keys may have at most " + std::to_string(DictionaryLimits::keyLength)));
}

TEST(DictionaryLimits, TenMegabyteMacroNameIsRefused) {
  const std::string longName(10'000'000, 'm');
  EXPECT_THAT(parseError("a $" + longName + ";").what(), HasSubstr("macro name longer than"));
  EXPECT_THAT(parseError("a ${" + longName + "};").what(), HasSubstr("macro name longer than"));
  EXPECT_THAT(parseError("a $" + std::string(DictionaryLimits::keyLength + 1, 'm') + ";").what(),
              HasSubstr("keys may have at most"));
}

TEST(DictionaryLimits, TenMegabyteStringValueIsRefused) {
  const InputError error = parseError("a \"" + std::string(10'000'000, 's') + "\";");
  EXPECT_THAT(error.what(), HasSubstr("a string longer than"));
}

TEST(DictionaryLimits, DimensionSetWithManyExponentsIsRefusedAtTheEighth) {
  const InputError error = parseError("mu [" + repeat("0 ", 100000) + "] 1;");
  EXPECT_EQ(error.where().column, 19);  // the eighth exponent
  EXPECT_THAT(error.what(), HasSubstr("more than 7 dimension exponents"));
}

TEST(DictionaryLimits, ManyDistinctKeysAreReadAndFound) {
  // Linear in the number of keys (a key index, not a scan per entry).
  std::string text;
  for (int i = 0; i < 100000; ++i)
    text += "k" + std::to_string(i) + " " + std::to_string(i) + ";\n";
  text += "k5 -5;\n";
  const Dictionary dict = Dictionary::fromString(text);
  EXPECT_EQ(dict.keys().size(), 100000u);
  EXPECT_EQ(dict.get<int>("k99999"), 99999);
  EXPECT_EQ(dict.get<int>("k5"), -5);
  EXPECT_EQ(dict.keys()[5], "k5");  // a later duplicate replaces the earlier in place
}

// ---- row 2: regex keys -------------------------------------------------------------------

TEST(DictionaryLimits, RegexKeyMatchesLongKeysWithoutRecursion) {
  const Dictionary dict = Dictionary::fromString("\"(a|b|c)*\" 1;\n\"(x|x)*y\" 2;");
  const std::string longest(DictionaryLimits::keyLength, 'b');
  EXPECT_TRUE(dict.found(longest));
  // "(x|x)*y" backtracks exponentially in a depth-first matcher.
  EXPECT_FALSE(dict.found(std::string(DictionaryLimits::keyLength, 'x')));
  // Longer than any key can be: no match, and no work.
  EXPECT_FALSE(dict.found(std::string(100'000, 'a')));
  // A macro is a lookup too.
  const Dictionary withMacro = Dictionary::fromString("\"(a|b|c)*\" 1;\nx $" + longest + ";");
  EXPECT_EQ(withMacro.get<int>("x"), 1);
}

TEST(DictionaryLimits, HundredThousandCharacterQuotedKeyIsRefused) {
  const InputError error = parseError("x 1;\n\"" + repeat("(a|b)", 20000) + "\" 1;");
  EXPECT_EQ(error.where().line, 2);
  EXPECT_THAT(error.what(), HasSubstr("reader's limit"));
  // Long enough to matter to a recursive regex compiler, short enough to be a token.
  const InputError patternError = parseError("\"" + repeat("(a|b)", 60) + "\" 1;");
  EXPECT_THAT(patternError.what(), HasSubstr("keys may have at most"));
}

TEST(DictionaryLimits, PatternsThatCountedRepetitionsMakeHugeAreRefused) {
  // Short, but each {n} copies what it repeats: matching would cost the copies times the
  // key's length, at every lookup.
  for (const char* pattern : {"(a*){1000}", "((a|b){40}){40}", "a{99999999999999999999}"}) {
    const InputError error = parseError("x 1;\n\"" + std::string(pattern) + "\" 1;");
    EXPECT_EQ(error.where().line, 2) << error.what();
    EXPECT_THAT(error.what(), HasSubstr("is too complex")) << pattern;
  }
  // What keys need is far from the limit.
  const Dictionary dict =
      Dictionary::fromString("\"inlet_[0-9]{1,3}\" 1;\n\"(water|mud|sand)(_[a-z]+)?\" 2;\n\"" +
                             repeat("(a|b)", 50) + "\" 3;");
  EXPECT_EQ(dict.get<int>("inlet_12"), 1);
  EXPECT_EQ(dict.get<int>("mud_wet"), 2);
  EXPECT_EQ(dict.get<int>(repeat("ab", 25)), 3);
}

TEST(DictionaryLimits, ManyLongMacrosMatchedAgainstLargePatternsAreRefused) {
  // Each macro is tried against the sub-dictionary's pattern (~500 states) before the
  // top level's key: it is counted as 250 characters x 500 states, and 800 of them pass
  // the limit. (The pattern fails at the first character, so that the test is quick.)
  const std::string name(250, 'a');
  std::string text = name + " 1;\nsub\n{\n\"b(a*){100}\" 2;\n";
  for (int i = 0; i < 1000; ++i) text += "k" + std::to_string(i) + " $" + name + ";\n";
  const InputError error = parseError(text + "}");
  EXPECT_GT(error.where().line, 700);
  EXPECT_LT(error.where().line, 900);
  EXPECT_THAT(error.what(), HasSubstr("pattern states x key characters, the reader's limit"));
  // A few macros against a few patterns are nowhere near it.
  const Dictionary dict = Dictionary::fromString("\"(water|mud).*\" 2;\na $waterRho;\nb $mud;");
  EXPECT_EQ(dict.get<int>("b"), 2);
}

TEST(DictionaryLimits, BackReferencesInPatternKeysAreRefused) {
  const InputError error = parseError("\"(a)\\1\" 1;");
  EXPECT_THAT(error.what(), HasSubstr("invalid regular expression"));
}

TEST(DictionaryLimits, PatternKeysPerDictionaryAreLimited) {
  std::string text = "water { ";
  for (int i = 0; i <= DictionaryLimits::patternKeysPerDictionary; ++i)
    text += "\"p" + std::to_string(i) + ".*\" 1; ";
  const InputError error = parseError(text + "}");
  EXPECT_EQ(error.keyPath(),
            "water/p" + std::to_string(DictionaryLimits::patternKeysPerDictionary) + ".*");
  EXPECT_THAT(error.what(), HasSubstr("pattern keys in one dictionary"));
}

// ---- row 3: include chains ---------------------------------------------------------------

TEST(DictionaryLimits, IncludeChainPastTheLimitIsRefused) {
  const fs::path dir =
      fs::temp_directory_path() / ("pfem_test_DictionaryLimits_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  // file0 includes file1, which includes file2, ...: 5000 behave as the limit + 2 do.
  const int files = DictionaryLimits::includeDepth + 2;
  for (int i = 0; i < files; ++i)
    std::ofstream(dir / ("file" + std::to_string(i)))
        << "a" << i << " 1;\n#include \"file" << i + 1 << "\"\n";
  std::ofstream(dir / ("file" + std::to_string(files))) << "last 1;\n";
  try {
    Dictionary::fromFile(dir / "file0");
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(error.where().file,
              (dir / ("file" + std::to_string(DictionaryLimits::includeDepth))).string());
    EXPECT_EQ(error.where().line, 2);
    EXPECT_THAT(error.what(), HasSubstr("#include nested more than " +
                                        std::to_string(DictionaryLimits::includeDepth)));
  }
  // Within the limit the whole chain is read.
  std::ofstream(dir / ("file" + std::to_string(DictionaryLimits::includeDepth - 1))) << "end 1;\n";
  EXPECT_TRUE(Dictionary::fromFile(dir / "file0").found("end"));

  // A file larger than the limit is refused before it is read (a sparse file: no disk).
  const fs::path huge = dir / "huge";
  std::ofstream(huge).close();
  fs::resize_file(huge, DictionaryLimits::fileBytes + 1);
  try {
    Dictionary::fromFile(huge);
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& error) {
    EXPECT_THAT(error.what(), HasSubstr("MB, the reader's limit"));
  }
  std::ofstream(dir / "includesHuge") << "#include \"huge\"\n";
  try {
    Dictionary::fromFile(dir / "includesHuge");
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(error.where().line, 1);
    EXPECT_THAT(error.what(), HasSubstr("MB, the reader's limit"));
  }
  fs::remove_all(dir);
}

// ---- row 9: control characters -----------------------------------------------------------

TEST(DictionaryLimits, ControlCharactersAreRefusedAndNeverEchoedRaw) {
  for (const std::string& text : {std::string("a 1;\nb red\x1b[31m;"),
                                  std::string("a 1;\nb \"x\x07y\";"), std::string("a 1;\nb 1\x01;"),
                                  std::string("a 1;\n$x\x7f;"), std::string("a 1;\nb\x08 1;")}) {
    const InputError error = parseError(text);
    const std::string what = error.what();
    EXPECT_EQ(error.where().line, 2) << what;
    EXPECT_THAT(what, HasSubstr("control character (code ")) << what;
    for (const char c : what)
      EXPECT_FALSE((static_cast<unsigned char>(c) < 0x20 && c != '\n' && c != '\t') || c == 0x7f)
          << what;
  }
  // Control characters in comments are harmless, and kept out of values.
  EXPECT_EQ(Dictionary::fromString("// \x1b[31m\na 1; /* \x07 */").get<int>("a"), 1);
}

TEST(DictionaryLimits, ControlCharactersInFileNamesAreEscapedInMessages) {
  const InputError error = parseError("a", "case\x1b]0;title\x07/controlDict");
  EXPECT_THAT(error.what(), HasSubstr("case\\x1b]0;title\\x07/controlDict"));
  EXPECT_THAT(error.what(), Not(HasSubstr("\x1b")));
}
