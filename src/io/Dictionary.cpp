#include "io/Dictionary.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <regex>
#include <sstream>
#include <system_error>
#include <type_traits>
#include <utility>

#include "io/DictionaryExpression.hpp"
#include "io/DictionaryTokenizer.hpp"

namespace pfem {

using dictionary_detail::SyntaxError;
using dictionary_detail::Token;
using dictionary_detail::Tokenizer;

namespace {

std::string joinPath(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "/" + key;
}

// A quoted key is a pattern only when it has regex metacharacters; "water" is exact.
bool hasRegexMetacharacters(const std::string& key) {
  return key.find_first_of(".^$*+?()[]{}|\\") != std::string::npos;
}

}  // namespace

struct CompiledPattern {
  std::regex regex;
  double states = 0;  // automatonStates(): what matching costs per character of a key
};

namespace {

// libstdc++'s default (depth-first) matcher recurses once per character matched and
// backtracks exponentially on patterns such as "(a|a)*b"; its breadth-first matcher,
// chosen by the __polynomial flag, takes time (key length) x (pattern size) and stack in
// the pattern size only. It refuses back-references (\1), which no key needs.
std::shared_ptr<const CompiledPattern> compilePattern(const std::string& pattern, double states) {
#ifdef __GLIBCXX__
  constexpr auto flags = std::regex::ECMAScript | std::regex_constants::__polynomial;
#else
  constexpr auto flags = std::regex::ECMAScript;
#endif
  return std::make_shared<const CompiledPattern>(
      CompiledPattern{std::regex(pattern, flags), states});
}

// An upper bound, up to a constant factor, of the automaton's size for `pattern`: one per
// character, and a counted repetition {n,m} copies what it repeats max(n, m) times, so
// that "(a*){1000}" is large although short.
double automatonStates(const std::string& pattern) {
  struct Group {
    double size = 0, last = 0;  // the whole group; its last atom (what a quantifier repeats)
  };
  std::vector<Group> groups(1);
  const std::size_t n = pattern.size();
  for (std::size_t i = 0; i < n; ++i) {
    const char c = pattern[i];
    if (c == '(') {
      groups.emplace_back();
      continue;
    }
    if (c == ')' && groups.size() > 1) {
      const double inner = groups.back().size + 2;
      groups.pop_back();
      groups.back().size += inner;
      groups.back().last = inner;
      continue;
    }
    Group& group = groups.back();
    if (c == '*' || c == '+' || c == '?' || c == '|') {
      group.size += 2;
      continue;
    }
    if (c == '{') {
      double count = 0, number = 0;
      std::size_t j = i + 1;
      while (j < n && (std::isdigit(static_cast<unsigned char>(pattern[j])) || pattern[j] == ',')) {
        if (pattern[j] == ',') {
          count = std::max(count, number);
          number = 0;
        } else {
          number = number * 10 + (pattern[j] - '0');
        }
        ++j;
      }
      if (j < n && pattern[j] == '}' && j > i + 1) {
        count = std::max(count, number);
        group.size += group.last * count;
        group.last *= count + 1;
        i = j;
        continue;
      }
    }
    if (c == '\\') {
      ++i;
    } else if (c == '[') {  // a bracket expression is one state
      std::size_t j = i + 1;
      if (j < n && pattern[j] == '^') ++j;
      if (j < n && pattern[j] == ']') ++j;
      while (j < n && pattern[j] != ']') j += pattern[j] == '\\' ? 2 : 1;
      i = j;
    }
    group.size += 1;
    group.last = 1;
  }
  double total = 0;
  for (const Group& group : groups) total += group.size;
  return total;
}

// A key longer than any key may be (DictionaryLimits::keyLength) matches no pattern.
bool patternMatches(const CompiledPattern& pattern, const std::string& key) {
  return key.size() <= DictionaryLimits::keyLength && std::regex_match(key, pattern.regex);
}

std::string itemText(const ValueItem& item) {
  switch (item.kind) {
    case ValueItem::Kind::string:
      return "\"" + item.text + "\"";
    case ValueItem::Kind::list: {
      std::string text = "(";
      for (std::size_t i = 0; i < item.items.size(); ++i)
        text.append(i ? " " : "").append(itemText(item.items[i]));
      return text + ")";
    }
    default:
      return item.text;
  }
}

// The value as written, shortened for messages.
std::string itemsText(const std::vector<ValueItem>& items) {
  std::string text;
  for (std::size_t i = 0; i < items.size(); ++i)
    text.append(i ? " " : "").append(itemText(items[i]));
  constexpr std::size_t longest = 60;
  if (text.size() > longest) text = text.substr(0, longest - 3) + "...";
  return text;
}

std::string describe(const ValueItem& item) {
  static const char* const kindNames[] = {"word", "string", "number", "dimension set", "list"};
  std::string text = itemText(item);
  if (text.size() > 60) text = text.substr(0, 57) + "...";
  return std::string(kindNames[static_cast<int>(item.kind)]) + " '" + text + "'";
}

// "kg m^-1 s^-1" for [1 -1 -1 0 0 0 0], so that a mismatch reads as units too.
std::string unitsText(const Dimensions& dimensions) {
  static const char* const units[] = {"kg", "m", "s", "K", "mol", "A", "cd"};
  std::string text;
  for (int i = 0; i < 7; ++i) {
    const int exponent = dimensions.exponents[i];
    if (exponent == 0) continue;
    if (!text.empty()) text += ' ';
    text += units[i];
    if (exponent != 1) text += "^" + std::to_string(exponent);
  }
  return text.empty() ? "dimensionless" : text;
}

Dimensions dimensionsOf(const ValueItem& item) {
  Dimensions result;
  for (int i = 0; i < 7; ++i) result.exponents[i] = static_cast<int>(item.items[i].number);
  return result;
}

// ---- typed conversions -------------------------------------------------------------

[[noreturn]] void fail(const Entry& entry, const SourceLocation& where,
                       const std::string& message) {
  throw InputError(where, entry.keyPath(), message);
}

// The one item of the value; anything else is an error naming what was found.
const ValueItem& singleItem(const Entry& entry, const std::string& expected) {
  const std::vector<ValueItem>& items = entry.items();
  if (items.empty()) fail(entry, entry.where(), "the entry has no value: expected " + expected);
  if (items.front().kind == ValueItem::Kind::dimensions)
    fail(entry, items.front().where,
         "expected " + expected + ", found the dimensioned value '" + itemsText(items) +
             "' (this key takes no dimension set)");
  if (items.size() > 1) {
    std::string message = "expected " + expected + ", found " + std::to_string(items.size()) +
                          " items '" + itemsText(items) + "'";
    // `startTime 0` + newline + `endTime 1;` reads as one three-item value.
    if (items[1].where.file == items[0].where.file && items[1].where.line > items[0].where.line)
      message +=
          " (is the ';' missing at the end of line " + std::to_string(items[0].where.line) + "?)";
    fail(entry, items.front().where, message);
  }
  return items.front();
}

double toDouble(const Entry& entry, const ValueItem& item, const std::string& context) {
  if (item.kind != ValueItem::Kind::number)
    fail(entry, item.where, context + "expected a number, found " + describe(item));
  return item.number;
}

std::int64_t toInteger(const Entry& entry, const ValueItem& item, const std::string& context,
                       std::int64_t lowest, std::int64_t highest) {
  if (item.kind != ValueItem::Kind::number)
    fail(entry, item.where, context + "expected an integer, found " + describe(item));
  std::int64_t value = 0;
  bool inRange = true;
  if (item.isInteger) {
    const char* first = item.text.data() + (item.text[0] == '+' ? 1 : 0);
    const char* last = item.text.data() + item.text.size();
    const auto [end, errc] = std::from_chars(first, last, value);
    inRange = errc == std::errc() && end == last;
  } else {
    // 2.0 or 1e3 are integers written as reals; 1.5 is not.
    if (item.number != std::floor(item.number))
      fail(entry, item.where, context + "expected an integer, found '" + item.text + "'");
    inRange = std::abs(item.number) < 9.2e18;
    if (inRange) value = static_cast<std::int64_t>(item.number);
  }
  if (!inRange || value < lowest || value > highest)
    fail(entry, item.where,
         context + "the integer '" + item.text + "' is out of range [" + std::to_string(lowest) +
             ", " + std::to_string(highest) + "]");
  return value;
}

bool toBool(const Entry& entry, const ValueItem& item, const std::string& context) {
  if (item.kind == ValueItem::Kind::word) {
    const std::string& w = item.text;
    if (w == "true" || w == "yes" || w == "on") return true;
    if (w == "false" || w == "no" || w == "off") return false;
  }
  fail(entry, item.where,
       context + "expected a boolean (true/false, yes/no, on/off), found " + describe(item));
}

std::string toString(const Entry& entry, const ValueItem& item, const std::string& context) {
  if (item.kind != ValueItem::Kind::word && item.kind != ValueItem::Kind::string)
    fail(entry, item.where,
         context + "expected a word or a quoted string, found " + describe(item));
  return item.text;
}

Vector toVector(const Entry& entry, const ValueItem& item, const std::string& context) {
  const std::string expected = dim == 2 ? "a vector (x y)" : "a vector (x y z)";
  const std::size_t size = item.items.size();
  // In 2D an OpenFOAM-style (x y 0) is accepted: its z must really be zero.
  const bool openFoamStyle2d = dim == 2 && size == 3;
  if (item.kind != ValueItem::Kind::list || (size != dim && !openFoamStyle2d))
    fail(entry, item.where, context + "expected " + expected + ", found " + describe(item));
  Vector v;
  for (int i = 0; i < dim; ++i)
    v[i] = toDouble(entry, item.items[i], context + "vector component: ");
  if (openFoamStyle2d && toDouble(entry, item.items[2], context + "vector component: ") != 0.0)
    fail(entry, item.where,
         context + "the code is 2D: the z component of " + describe(item) + " must be 0");
  return v;
}

const ValueItem& listItem(const Entry& entry, const std::string& expected) {
  const ValueItem& item = singleItem(entry, expected);
  if (item.kind != ValueItem::Kind::list)
    fail(entry, item.where, "expected " + expected + ", found " + describe(item));
  return item;
}

std::string elementContext(std::size_t index) {
  return "element " + std::to_string(index + 1) + " of the list: ";
}

template <class Element, class Convert>
std::vector<Element> convertList(const ValueItem& list, Convert convert) {
  std::vector<Element> result;
  result.reserve(list.items.size());
  for (std::size_t i = 0; i < list.items.size(); ++i)
    result.push_back(convert(list.items[i], elementContext(i)));
  return result;
}

// Edit distance with adjacent transpositions (optimal string alignment), on lower case.
std::size_t editDistance(const std::string& a, const std::string& b) {
  std::string x(a), y(b);
  for (char& c : x) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (char& c : y) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  const std::size_t n = x.size(), m = y.size();
  std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= n; ++i)
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = x[i - 1] == y[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && x[i - 1] == y[j - 2] && x[i - 2] == y[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[n][m];
}

}  // namespace

std::string joined(const std::vector<std::string>& words, const std::string& separator) {
  std::string text;
  for (std::size_t i = 0; i < words.size(); ++i) text.append(i ? separator : "").append(words[i]);
  return text;
}

std::string nearestKey(const std::string& key, const std::vector<std::string>& candidates) {
  // Close enough: a third of the key's letters wrong, at least one, at most three.
  const std::size_t allowed = std::max<std::size_t>(1, std::min<std::size_t>(3, key.size() / 3));
  std::string best;
  std::size_t bestDistance = allowed + 1;
  for (const std::string& candidate : candidates) {
    if (candidate == key) continue;
    // The edit distance is at least the difference in length: long keys cost nothing.
    const std::size_t lengthDifference = candidate.size() > key.size()
                                             ? candidate.size() - key.size()
                                             : key.size() - candidate.size();
    if (lengthDifference >= bestDistance) continue;
    const std::size_t distance = editDistance(key, candidate);
    if (distance < bestDistance) {
      bestDistance = distance;
      best = candidate;
    }
  }
  return best;
}

// ---- Entry ---------------------------------------------------------------------------

const Dictionary& Entry::dict() const {
  if (!dict_)
    error("expected a sub-dictionary { ... }, found the value '" + itemsText(items_) + "'");
  return *dict_;
}

const std::vector<ValueItem>& Entry::items() const {
  if (dict_) error("expected a value, found a sub-dictionary { ... }");
  return items_;
}

void Entry::error(const std::string& message) const { throw InputError(where_, keyPath_, message); }

template <class T>
T Entry::as() const {
  if constexpr (std::is_same_v<T, double>) {
    return toDouble(*this, singleItem(*this, "a number"), "");
  } else if constexpr (std::is_same_v<T, int>) {
    return static_cast<int>(toInteger(*this, singleItem(*this, "an integer"), "",
                                      std::numeric_limits<int>::min(),
                                      std::numeric_limits<int>::max()));
  } else if constexpr (std::is_same_v<T, std::int64_t>) {
    return toInteger(*this, singleItem(*this, "an integer"), "",
                     std::numeric_limits<std::int64_t>::min(),
                     std::numeric_limits<std::int64_t>::max());
  } else if constexpr (std::is_same_v<T, bool>) {
    return toBool(*this, singleItem(*this, "a boolean (true/false, yes/no, on/off)"), "");
  } else if constexpr (std::is_same_v<T, std::string>) {
    return toString(*this, singleItem(*this, "a word or a quoted string"), "");
  } else if constexpr (std::is_same_v<T, Vector>) {
    return toVector(*this, singleItem(*this, dim == 2 ? "a vector (x y)" : "a vector (x y z)"), "");
  } else if constexpr (std::is_same_v<T, std::vector<double>>) {
    return convertList<double>(listItem(*this, "a list of numbers ( ... )"),
                               [this](const ValueItem& item, const std::string& context) {
                                 return toDouble(*this, item, context);
                               });
  } else if constexpr (std::is_same_v<T, std::vector<int>>) {
    return convertList<int>(
        listItem(*this, "a list of integers ( ... )"),
        [this](const ValueItem& item, const std::string& context) {
          return static_cast<int>(toInteger(*this, item, context, std::numeric_limits<int>::min(),
                                            std::numeric_limits<int>::max()));
        });
  } else if constexpr (std::is_same_v<T, std::vector<std::string>>) {
    return convertList<std::string>(listItem(*this, "a list of words ( ... )"),
                                    [this](const ValueItem& item, const std::string& context) {
                                      return toString(*this, item, context);
                                    });
  } else if constexpr (std::is_same_v<T, std::vector<Vector>>) {
    return convertList<Vector>(listItem(*this, "a list of vectors ( ... )"),
                               [this](const ValueItem& item, const std::string& context) {
                                 return toVector(*this, item, context);
                               });
  } else if constexpr (std::is_same_v<T, std::vector<std::vector<double>>>) {
    return convertList<std::vector<double>>(
        listItem(*this, "a table ((...) (...) ...)"),
        [this](const ValueItem& row, const std::string& context) {
          if (row.kind != ValueItem::Kind::list)
            fail(*this, row.where, context + "expected a row ( ... ), found " + describe(row));
          return convertList<double>(
              row, [this, &context](const ValueItem& item, const std::string& inner) {
                return toDouble(*this, item, context + inner);
              });
        });
  } else {
    static_assert(!sizeof(T), "Entry::as: unsupported type");
  }
}

template double Entry::as<double>() const;
template int Entry::as<int>() const;
template std::int64_t Entry::as<std::int64_t>() const;
template bool Entry::as<bool>() const;
template std::string Entry::as<std::string>() const;
template Vector Entry::as<Vector>() const;
template std::vector<double> Entry::as<std::vector<double>>() const;
template std::vector<int> Entry::as<std::vector<int>>() const;
template std::vector<std::string> Entry::as<std::vector<std::string>>() const;
template std::vector<Vector> Entry::as<std::vector<Vector>>() const;
template std::vector<std::vector<double>> Entry::as<std::vector<std::vector<double>>>() const;

// ---- parser --------------------------------------------------------------------------

// Builds a Dictionary from tokens. Macros are expanded here, against the dictionaries
// being read (the scope stack), which is why a parsed Dictionary needs no parent links.
class DictionaryParser {
 public:
  static Dictionary parse(std::string text, const std::string& fileName,
                          const std::filesystem::path* file) {
    DictionaryParser parser;
    if (file) {
      std::error_code ignored;
      parser.includeChain_.push_back(std::filesystem::weakly_canonical(*file, ignored));
      parser.includeChainNames_.push_back(fileName);
    }
    Dictionary root;
    root.where_ = SourceLocation{fileName, 0, 0};
    parser.scopes_.push_back(&root);
    if (text.size() > DictionaryLimits::fileBytes)
      throw InputError(root.where_, "",
                       "the dictionary is larger than " +
                           std::to_string(DictionaryLimits::fileBytes >> 20) +
                           " MB, the reader's limit");
    parser.bytesRead_ = text.size();
    Tokenizer tokenizer(std::move(text), fileName);
    parser.parseBody(tokenizer, root, nullptr, false);
    return root;
  }

 private:
  std::vector<Dictionary*> scopes_;                  // innermost last
  std::vector<std::filesystem::path> includeChain_;  // canonical paths being read
  std::vector<std::string> includeChainNames_;       // the same, as named
  std::string errorKeyPath_;                         // named by errors right now
  SourceLocation lastEnd_;                           // just after the last token read
  int depth_ = 0;                                    // sub-dictionaries and lists open
  int includeDepth_ = 0;                             // #include files open
  std::size_t valueItems_ = 0;                       // values and entries made so far
  std::uintmax_t bytesRead_ = 0;                     // the file and its includes
  double patternWork_ = 0;                           // see findForMacro

  // One more level of nesting at `where` (a '{' or '('); the caller calls leave().
  void enter(const SourceLocation& where) {
    if (depth_ >= DictionaryLimits::nestingDepth)
      fail(where, "nested more than " + std::to_string(DictionaryLimits::nestingDepth) +
                      " levels deep (sub-dictionaries and lists together), the reader's limit");
    ++depth_;
  }
  void leave() { --depth_; }

  // Checks that `levels` more levels below the current one stay within the limit (for
  // what a macro copies in).
  void checkDepthBelow(int levels, const SourceLocation& where, const std::string& what) {
    if (depth_ + levels > DictionaryLimits::nestingDepth)
      fail(where, what + " would nest " + std::to_string(depth_ + levels) +
                      " levels deep (sub-dictionaries and lists together); the reader's limit is " +
                      std::to_string(DictionaryLimits::nestingDepth));
  }

  // Accounts for `count` more values or entries, before they are made.
  void charge(double count, const SourceLocation& where, const std::string& what) {
    if (count > static_cast<double>(DictionaryLimits::valueItems - valueItems_))
      fail(where, what + " would make the dictionary hold more than " +
                      std::to_string(DictionaryLimits::valueItems) +
                      " values and entries, the reader's limit");
    valueItems_ += static_cast<std::size_t>(count);
  }

  // Levels of lists in an item (0 for a number, word or string); bounded by the limit.
  static int depthOf(const ValueItem& item) {
    int deepest = 0;
    for (const ValueItem& inner : item.items) deepest = std::max(deepest, depthOf(inner));
    return item.kind == ValueItem::Kind::list ? deepest + 1 : 0;
  }
  static int depthOf(const Dictionary& dict) {
    int deepest = 0;
    for (const Entry& entry : dict.entries_) {
      if (entry.dict_) deepest = std::max(deepest, depthOf(*entry.dict_) + 1);
      for (const ValueItem& item : entry.items_) deepest = std::max(deepest, depthOf(item));
    }
    return deepest;
  }
  static std::size_t sizeOf(const ValueItem& item) {
    std::size_t size = 1;
    for (const ValueItem& inner : item.items) size += sizeOf(inner);
    return size;
  }
  static std::size_t sizeOf(const Dictionary& dict) {
    std::size_t size = 0;
    for (const Entry& entry : dict.entries_) {
      size += 1 + (entry.dict_ ? sizeOf(*entry.dict_) : 0);
      for (const ValueItem& item : entry.items_) size += sizeOf(item);
    }
    return size;
  }

  [[noreturn]] void fail(const SourceLocation& where, const std::string& message) const {
    throw InputError(where, errorKeyPath_, message);
  }

  const Token& peek(Tokenizer& tokenizer) {
    try {
      return tokenizer.peek();
    } catch (const SyntaxError& error) {
      fail(error.where, error.message);
    }
  }

  Token next(Tokenizer& tokenizer) {
    try {
      Token token = tokenizer.next();
      if (token.kind != Token::Kind::end) lastEnd_ = token.end;
      return token;
    } catch (const SyntaxError& error) {
      fail(error.where, error.message);
    }
  }

  // The body of a dictionary up to its '}' (openBrace given) or the end of the file.
  void parseBody(Tokenizer& tokenizer, Dictionary& dict, const Token* openBrace,
                 bool dropFoamFileHeader) {
    while (true) {
      errorKeyPath_ = dict.keyPath_;
      const Token& token = peek(tokenizer);
      if (token.kind == Token::Kind::end) {
        if (openBrace)
          fail(openBrace->where,
               "the sub-dictionary '{' opened here is not closed: found end "
               "of file, expected '}'");
        return;
      }
      if (token.is('}')) {
        if (!openBrace) fail(token.where, "unexpected '}': no sub-dictionary is open here");
        next(tokenizer);
        return;
      }
      if (token.is(';')) {  // `name { ... };` and stray semicolons, as OpenFOAM allows
        next(tokenizer);
        continue;
      }
      if (token.kind == Token::Kind::directive) {
        const Token directive = next(tokenizer);
        if (directive.text == "include" || directive.text == "includeIfPresent")
          include(tokenizer, dict, directive);
        else if (directive.text == "eval")
          fail(directive.where,
               "'#eval' gives a value, not entries: write it after a key, as in "
               "'length #eval{ 2*$a };'");
        else
          refuseDirective(directive);
        continue;
      }
      if (token.kind == Token::Kind::macro) {
        const Token macro = next(tokenizer);
        mergeMacro(dict, macro);
        if (peek(tokenizer).is(';')) next(tokenizer);
        continue;
      }
      if (token.kind == Token::Kind::word || token.kind == Token::Kind::string) {
        Token key = next(tokenizer);
        parseEntry(tokenizer, dict, key, dropFoamFileHeader);
        continue;
      }
      fail(token.where, "expected a key (a word, or a quoted pattern), found " + token.describe());
    }
  }

  void parseEntry(Tokenizer& tokenizer, Dictionary& dict, const Token& key,
                  bool dropFoamFileHeader) {
    if (key.text.size() > DictionaryLimits::keyLength)
      fail(key.where, "a key of " + std::to_string(key.text.size()) +
                          " characters: keys may have at most " +
                          std::to_string(DictionaryLimits::keyLength));
    Entry entry;
    entry.key_ = key.text;
    entry.keyPath_ = joinPath(dict.keyPath_, key.text);
    entry.where_ = key.where;
    entry.regexKey_ = key.kind == Token::Kind::string && hasRegexMetacharacters(key.text);
    errorKeyPath_ = entry.keyPath_;
    charge(1, key.where, "this entry");
    if (entry.regexKey_) {
      const double states = automatonStates(key.text);
      if (states > DictionaryLimits::patternStates)
        fail(key.where, "the pattern \"" + key.text +
                            "\" is too complex: its counted repetitions "
                            "({n}) make it about " +
                            std::to_string(static_cast<long long>(std::min(states, 1e18))) +
                            " states, the reader's limit is " +
                            std::to_string(static_cast<int>(DictionaryLimits::patternStates)));
      try {
        entry.pattern_ = compilePattern(key.text, states);
      } catch (const std::regex_error& error) {
        fail(key.where, "invalid regular expression \"" + key.text + "\" as a key: " +
                            (error.code() == std::regex_constants::error_backref
                                 ? std::string("back-references such as \\1 are not supported")
                                 : std::string(error.what())));
      }
    }
    if (peek(tokenizer).is('{')) {
      const Token open = next(tokenizer);
      enter(open.where);
      auto sub = std::make_shared<Dictionary>();
      sub->keyPath_ = entry.keyPath_;
      sub->where_ = key.where;
      scopes_.push_back(sub.get());
      parseBody(tokenizer, *sub, &open, false);
      scopes_.pop_back();
      leave();
      entry.dict_ = std::move(sub);
    } else {
      parseValue(tokenizer, entry);
    }
    // An included file's own header says nothing about the including dictionary.
    if (dropFoamFileHeader && entry.key_ == "FoamFile" && entry.dict_) return;
    addEntry(dict, std::move(entry));
  }

  // `value ... ;` into entry.items_ (or entry.dict_ for `key $subDictionary;`).
  void parseValue(Tokenizer& tokenizer, Entry& entry) {
    // Where the value ended before its last item: in `deltaT 0.1` newline `water { ... }`
    // the ';' belongs after 0.1, not after `water`.
    SourceLocation endBeforeLastItem = lastEnd_;
    while (true) {
      const Token& token = peek(tokenizer);
      if (token.is(';')) {
        next(tokenizer);
        return;
      }
      if (token.kind == Token::Kind::end || token.is('}') || token.is('{')) {
        const bool lastIsSubDictionaryName = token.is('{') && !entry.items_.empty() &&
                                             entry.items_.back().kind == ValueItem::Kind::word;
        fail(lastIsSubDictionaryName ? endBeforeLastItem : lastEnd_,
             "missing ';': expected ';' at the end of the entry, found " + token.describe() +
                 (token.kind == Token::Kind::end
                      ? std::string()
                      : " at line " + std::to_string(token.where.line) + ", column " +
                            std::to_string(token.where.column)) +
                 (lastIsSubDictionaryName
                      ? " (is '" + entry.items_.back().text + "' a sub-dictionary name?)"
                      : std::string()));
      }
      endBeforeLastItem = lastEnd_;
      if (token.kind == Token::Kind::macro) {
        const Token macro = next(tokenizer);
        const Entry& source = resolveMacro(macro);
        if (source.isDict()) {
          if (entry.items_.empty() && peek(tokenizer).is(';')) {
            next(tokenizer);
            checkDepthBelow(depthOf(*source.dict_) + 1, macro.where, "'$" + macro.text + "'");
            charge(static_cast<double>(sizeOf(*source.dict_)), macro.where,
                   "'$" + macro.text + "'");
            entry.dict_ = clone(*source.dict_, entry.keyPath_, entry.where_);
            return;
          }
          fail(macro.where, "macro '$" + macro.text +
                                "' names a sub-dictionary, which can only be a whole value "
                                "('key $" +
                                macro.text + ";')");
        }
        splice(source, macro, entry.items_);
        continue;
      }
      entry.items_.push_back(parseItem(tokenizer, next(tokenizer)));
    }
  }

  ValueItem parseItem(Tokenizer& tokenizer, const Token& token) {
    charge(1, token.where, "this value");
    ValueItem item;
    item.where = token.where;
    item.text = token.text;
    switch (token.kind) {
      case Token::Kind::word:
        item.kind = ValueItem::Kind::word;
        return item;
      case Token::Kind::string:
        item.kind = ValueItem::Kind::string;
        return item;
      case Token::Kind::number:
        if (token.isInteger && token.number >= 0) {
          if (peek(tokenizer).is('(')) {
            const Token open = next(tokenizer);
            return parseList(tokenizer, open, &token);
          }
          if (peek(tokenizer).is('{')) return parseUniformList(tokenizer, token);
        }
        item.kind = ValueItem::Kind::number;
        item.number = token.number;
        item.isInteger = token.isInteger;
        return item;
      case Token::Kind::punctuation:
        if (token.is('(')) return parseList(tokenizer, token, nullptr);
        if (token.is('[')) return parseDimensions(tokenizer, token);
        if (token.is(')') || token.is(']'))
          fail(token.where, "unexpected '" + token.text + "' with no matching opening bracket");
        break;
      case Token::Kind::directive:
        if (token.text == "eval") return evaluate(tokenizer, token);
        refuseDirective(token);
      default:
        break;
    }
    fail(token.where, "unexpected " + token.describe());
  }

  // `#eval{ expression }` or `#eval "expression"`: one number (io/DictionaryExpression.hpp).
  ValueItem evaluate(Tokenizer& tokenizer, const Token& directive) {
    Tokenizer::RawText raw;
    try {
      raw = tokenizer.expressionText(directive);
    } catch (const SyntaxError& error) {
      fail(error.where, error.message);
    }
    lastEnd_ = raw.end;
    // A macro inside names an entry as `$name` does elsewhere, and must be one number.
    const dictionary_detail::MacroValue macro = [this](const std::string& name,
                                                       const SourceLocation& where) {
      Token token;
      token.kind = Token::Kind::macro;
      token.text = name;
      token.where = where;
      const Entry& source = resolveMacro(token);
      const bool oneNumber = !source.isDict() && source.items_.size() == 1 &&
                             source.items_[0].kind == ValueItem::Kind::number;
      if (!oneNumber)
        fail(where, "macro '$" + name + "' in #eval must name one number, but '" + source.keyPath_ +
                        "' is " +
                        (source.isDict() ? std::string("a sub-dictionary")
                                         : "'" + itemsText(source.items_) + "'"));
      return source.items_[0].number;
    };
    ValueItem item;
    item.kind = ValueItem::Kind::number;
    item.where = directive.where;
    try {
      item.number = dictionary_detail::evaluateExpression(raw.text, raw.start, macro);
    } catch (const dictionary_detail::ExpressionError& error) {
      fail(error.where, "in #eval: " + error.message);
    }
    item.text = dictionary_detail::formatNumber(item.number);
    // 2*3 reads as the integer 6 where an integer is wanted; 0.5*3 does not.
    item.isInteger = item.number == std::floor(item.number) && std::abs(item.number) < 9.0e15 &&
                     item.text.find_first_of(".eE") == std::string::npos;
    return item;
  }

  // `( ... )` or `N( ... )`; `count` is the N token.
  ValueItem parseList(Tokenizer& tokenizer, const Token& open, const Token* count) {
    enter(open.where);
    ValueItem list;
    list.kind = ValueItem::Kind::list;
    list.where = count ? count->where : open.where;
    const std::string opened =
        "line " + std::to_string(open.where.line) + ", column " + std::to_string(open.where.column);
    while (true) {
      const Token& token = peek(tokenizer);
      if (token.is(')')) {
        next(tokenizer);
        break;
      }
      if (token.kind == Token::Kind::end)
        fail(open.where, "the list '(' opened here is not closed: found end of file, expected ')'");
      if (token.is(';') || token.is('}') || token.is(']'))
        fail(token.where,
             "expected ')' to close the list opened at " + opened + ", found " + token.describe());
      if (token.is('{'))
        fail(token.where,
             "sub-dictionaries inside lists are not supported: give each one a "
             "name in a sub-dictionary instead");
      if (token.kind == Token::Kind::macro) {
        const Token macro = next(tokenizer);
        const Entry& source = resolveMacro(macro);
        if (source.isDict())
          fail(macro.where, "macro '$" + macro.text +
                                "' names a sub-dictionary, which cannot be a list element");
        splice(source, macro, list.items);
        continue;
      }
      list.items.push_back(parseItem(tokenizer, next(tokenizer)));
    }
    leave();
    if (count && static_cast<double>(list.items.size()) != count->number)
      fail(count->where, "the list declares " + count->text + " items but has " +
                             std::to_string(list.items.size()));
    return list;
  }

  // OpenFOAM's uniform list `N{value}`: N copies of one value.
  ValueItem parseUniformList(Tokenizer& tokenizer, const Token& count) {
    const Token open = next(tokenizer);
    enter(open.where);
    // The count alone refuses 10000000{...} before its value is read.
    charge(count.number, count.where, "the uniform list " + count.text + "{...}");
    const Token valueToken = next(tokenizer);
    if (valueToken.kind == Token::Kind::end || valueToken.is('}') || valueToken.is(';'))
      fail(valueToken.where, "expected the value of the uniform list " + count.text +
                                 "{value}, found " + valueToken.describe());
    const ValueItem value = parseItem(tokenizer, valueToken);
    // Each copy of a list value costs its items too (the count was charged above).
    charge(count.number * static_cast<double>(sizeOf(value) - 1), count.where,
           "the uniform list " + count.text + "{...}");
    const Token close = next(tokenizer);
    if (!close.is('}'))
      fail(close.where, "expected '}' to close the uniform list " + count.text +
                            "{value} opened at line " + std::to_string(open.where.line) +
                            ", found " + close.describe());
    ValueItem list;
    list.kind = ValueItem::Kind::list;
    list.where = count.where;
    list.items.assign(static_cast<std::size_t>(count.number), value);
    leave();
    return list;
  }

  ValueItem parseDimensions(Tokenizer& tokenizer, const Token& open) {
    ValueItem dims;
    dims.kind = ValueItem::Kind::dimensions;
    dims.where = open.where;
    const std::string layout = "a dimension set is [kg m s K mol A cd], e.g. [1 -1 -1 0 0 0 0]";
    while (true) {
      const Token token = next(tokenizer);
      if (token.is(']')) break;
      if (token.kind == Token::Kind::end)
        fail(open.where,
             "the dimension set '[' opened here is not closed: found end of file, "
             "expected ']'");
      if (token.kind == Token::Kind::punctuation)
        fail(token.where, "expected ']' to close the dimension set opened at line " +
                              std::to_string(open.where.line) + ", column " +
                              std::to_string(open.where.column) + ", found " + token.describe());
      if (token.kind != Token::Kind::number)
        fail(token.where, "expected a dimension exponent (an integer), found " + token.describe() +
                              "; " + layout);
      if (token.number != std::floor(token.number) || std::abs(token.number) > 1000)
        fail(token.where, "the dimension exponent '" + token.text + "' is not a small integer");
      if (dims.items.size() == 7) fail(token.where, "more than 7 dimension exponents; " + layout);
      ValueItem exponent;
      exponent.kind = ValueItem::Kind::number;
      exponent.text = token.text;
      exponent.number = token.number;
      exponent.isInteger = true;
      exponent.where = token.where;
      dims.items.push_back(exponent);
    }
    // OpenFOAM also accepts the five-exponent form [kg m s K mol]; current and luminous
    // intensity are then 0.
    if (dims.items.size() == 5) {
      ValueItem zero;
      zero.kind = ValueItem::Kind::number;
      zero.text = "0";
      zero.isInteger = true;
      zero.where = open.where;
      dims.items.resize(7, zero);
    }
    if (dims.items.size() != 7)
      fail(open.where, "expected 7 dimension exponents, found " +
                           std::to_string(dims.items.size()) + "; " + layout);
    dims.text = dimensionsOf(dims).str();
    return dims;
  }

  // The entry a macro names: `$name` (this dictionary, then its parents), `$sub/key`,
  // `$../key` (the parent), `$/key` (the top level).
  const Entry& resolveMacro(const Token& macro) {
    const std::string& name = macro.text;
    std::vector<std::string> parts;
    std::size_t start = 0;
    while (start <= name.size()) {
      const std::size_t slash = std::min(name.find('/', start), name.size());
      parts.push_back(name.substr(start, slash - start));
      start = slash + 1;
    }
    std::size_t scope = scopes_.size() - 1;
    bool searchParents = true;
    std::size_t part = 0;
    if (name.front() == '/') {
      scope = 0;
      searchParents = false;
      part = 1;
    }
    while (part < parts.size() && (parts[part] == ".." || parts[part] == ".")) {
      if (parts[part] == "..") {
        if (scope == 0)
          fail(macro.where,
               "undefined macro '$" + name + "': there is no dictionary above the top level");
        --scope;
      }
      searchParents = false;
      ++part;
    }
    if (part >= parts.size() || parts[part].empty())
      fail(macro.where, "macro '$" + name + "' names no key");
    for (const std::string& key : parts)
      if (key.size() > DictionaryLimits::keyLength)
        fail(macro.where, "macro '$" + name + "' names a key of " + std::to_string(key.size()) +
                              " characters: keys may have at most " +
                              std::to_string(DictionaryLimits::keyLength));
    const Entry* found = nullptr;
    for (std::size_t i = scope + 1; i-- > 0;) {
      found = findForMacro(*scopes_[i], parts[part], macro);
      if (found || !searchParents) break;
    }
    if (!found) {
      std::vector<std::string> visible;
      for (std::size_t i = 0; i <= scope; ++i)
        if (searchParents || i == scope)
          for (const std::string& key : scopes_[i]->keys()) visible.push_back(key);
      const std::string where = scopes_[scope]->keyPath_.empty()
                                    ? std::string("the top level")
                                    : "'" + scopes_[scope]->keyPath_ + "'";
      undefinedMacro(macro,
                     "no key '" + parts[part] + "' in " + where +
                         (searchParents ? " or the dictionaries above it" : ""),
                     parts[part], visible);
    }
    for (++part; part < parts.size(); ++part) {
      if (parts[part].empty() || parts[part] == ".") continue;
      if (!found->isDict())
        undefinedMacro(macro, "'" + found->keyPath_ + "' is not a sub-dictionary", "", {});
      const Entry* child = findForMacro(*found->dict_, parts[part], macro);
      if (!child)
        undefinedMacro(macro, "no key '" + parts[part] + "' in '" + found->keyPath_ + "'",
                       parts[part], found->dict_->keys());
      found = child;
    }
    return *found;
  }

  // dict.findEntry(key), counting what matching `key` against the patterns costs: many
  // long macro names against large patterns would take minutes.
  const Entry* findForMacro(const Dictionary& dict, const std::string& key, const Token& macro) {
    if (const auto exact = dict.exactKeyIndex_.find(key); exact != dict.exactKeyIndex_.end())
      return &dict.entries_[exact->second];
    for (const std::size_t position : dict.patternKeyPositions_)
      patternWork_ += dict.entries_[position].pattern_->states * static_cast<double>(key.size());
    if (patternWork_ > DictionaryLimits::patternWork)
      fail(macro.where, "the macros so far have matched " +
                            std::to_string(static_cast<long long>(patternWork_)) +
                            " pattern states x key characters, the reader's limit is " +
                            std::to_string(static_cast<long long>(DictionaryLimits::patternWork)) +
                            " (fewer or shorter macros, or simpler pattern keys)");
    return dict.findEntry(key);
  }

  [[noreturn]] void undefinedMacro(const Token& macro, const std::string& reason,
                                   const std::string& missing,
                                   const std::vector<std::string>& candidates) {
    std::string message = "undefined macro '$" + macro.text + "': " + reason;
    const std::string near = missing.empty() ? std::string() : nearestKey(missing, candidates);
    if (!near.empty()) message += "; did you mean '" + near + "'?";
    fail(macro.where, message);
  }

  // A value macro's items, placed where the macro is written (errors point at the use).
  void splice(const Entry& source, const Token& macro, std::vector<ValueItem>& into) {
    int deepest = 0;
    std::size_t size = 0;
    for (const ValueItem& item : source.items_) {
      deepest = std::max(deepest, depthOf(item));
      size += sizeOf(item);
    }
    checkDepthBelow(deepest, macro.where, "'$" + macro.text + "'");
    charge(static_cast<double>(size), macro.where, "'$" + macro.text + "'");
    for (ValueItem item : source.items_) {
      relocate(item, macro.where);
      into.push_back(std::move(item));
    }
  }

  static void relocate(ValueItem& item, const SourceLocation& where) {
    item.where = where;
    for (ValueItem& inner : item.items) relocate(inner, where);
  }

  // `$name;` alone in a dictionary: the entries of sub-dictionary `name` are merged in.
  void mergeMacro(Dictionary& dict, const Token& macro) {
    const Entry& source = resolveMacro(macro);
    if (!source.isDict())
      fail(macro.where, "'$" + macro.text +
                            "' alone in a dictionary must name a sub-dictionary "
                            "to merge, but '" +
                            source.keyPath_ + "' is a value (write 'key $" + macro.text +
                            ";' to copy a value)");
    checkDepthBelow(depthOf(*source.dict_), macro.where, "'$" + macro.text + "'");
    charge(static_cast<double>(sizeOf(*source.dict_)), macro.where, "'$" + macro.text + "'");
    const std::shared_ptr<Dictionary> copy = clone(*source.dict_, dict.keyPath_, dict.where_);
    for (Entry& entry : copy->entries_) addEntry(dict, std::move(entry));
  }

  // A deep copy with key paths rewritten for its new place.
  static std::shared_ptr<Dictionary> clone(const Dictionary& source, const std::string& keyPath,
                                           const SourceLocation& where) {
    auto copy = std::make_shared<Dictionary>();
    copy->keyPath_ = keyPath;
    copy->where_ = where;
    for (const Entry& entry : source.entries_) {
      Entry duplicate = entry;
      duplicate.keyPath_ = joinPath(keyPath, entry.key_);
      if (entry.dict_)
        duplicate.dict_ = clone(*entry.dict_, duplicate.keyPath_, entry.dict_->where_);
      appendEntry(*copy, std::move(duplicate));
    }
    return copy;
  }

  // Appends an entry whose key `dict` does not hold yet, keeping its key indexes.
  static void appendEntry(Dictionary& dict, Entry entry) {
    if (entry.regexKey_)
      dict.patternKeyPositions_.push_back(dict.entries_.size());
    else
      dict.exactKeyIndex_.emplace(entry.key_, dict.entries_.size());
    dict.entries_.push_back(std::move(entry));
  }

  // OpenFOAM's default `#inputMode merge`: a value replaces an earlier one of the same
  // key in place, a sub-dictionary merges into an earlier sub-dictionary.
  void addEntry(Dictionary& dict, Entry entry) {
    Entry* existing = nullptr;
    if (entry.regexKey_) {
      for (const std::size_t position : dict.patternKeyPositions_)
        if (dict.entries_[position].key_ == entry.key_) existing = &dict.entries_[position];
    } else if (const auto found = dict.exactKeyIndex_.find(entry.key_);
               found != dict.exactKeyIndex_.end()) {
      existing = &dict.entries_[found->second];
    }
    if (existing) {
      if (existing->dict_ && entry.dict_) {
        for (Entry& inner : entry.dict_->entries_) addEntry(*existing->dict_, std::move(inner));
      } else {
        *existing = std::move(entry);
      }
      return;
    }
    // Every lookup of a missing key tries each pattern.
    if (entry.regexKey_ &&
        dict.patternKeyPositions_.size() >= DictionaryLimits::patternKeysPerDictionary)
      throw InputError(entry.where_, entry.keyPath_,
                       "more than " + std::to_string(DictionaryLimits::patternKeysPerDictionary) +
                           " pattern keys in one dictionary, the reader's limit");
    appendEntry(dict, std::move(entry));
  }

  void include(Tokenizer& tokenizer, Dictionary& dict, const Token& directive) {
    namespace fs = std::filesystem;
    const bool optional = directive.text == "includeIfPresent";
    const Token name = next(tokenizer);
    if (name.kind != Token::Kind::string)
      fail(name.where,
           "expected a quoted file name after '#" + directive.text + "', found " + name.describe());
    fs::path target = name.text;
    if (target.is_relative()) target = fs::path(tokenizer.fileName()).parent_path() / target;
    target = target.lexically_normal();
    std::error_code error;
    if (!fs::is_regular_file(target, error)) {
      if (optional) return;
      fail(directive.where, "cannot open the included file \"" + name.text + "\" (looked for '" +
                                target.string() + "')");
    }
    const fs::path canonical = fs::weakly_canonical(target, error);
    if (std::find(includeChain_.begin(), includeChain_.end(), canonical) != includeChain_.end()) {
      std::string chain;
      for (const std::string& file : includeChainNames_) chain += file + " -> ";
      fail(directive.where, "include cycle: " + chain + target.string());
    }
    if (includeDepth_ >= DictionaryLimits::includeDepth)
      fail(directive.where, "#include nested more than " +
                                std::to_string(DictionaryLimits::includeDepth) +
                                " files deep, the reader's limit (this one would include '" +
                                target.string() + "')");
    const std::uintmax_t size = fs::file_size(target, error);
    if (error || size > DictionaryLimits::fileBytes - bytesRead_)
      fail(directive.where, "the included file '" + target.string() +
                                "' would make the dictionary and its includes larger than " +
                                std::to_string(DictionaryLimits::fileBytes >> 20) +
                                " MB, the reader's limit");
    bytesRead_ += size;
    std::ifstream in(target, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    if (!in) fail(directive.where, "cannot read the included file '" + target.string() + "'");
    includeChain_.push_back(canonical);
    includeChainNames_.push_back(target.string());
    Tokenizer included(text.str(), target.string());
    ++includeDepth_;
    parseBody(included, dict, nullptr, true);
    --includeDepth_;
    includeChain_.pop_back();
    includeChainNames_.pop_back();
  }

  [[noreturn]] void refuseDirective(const Token& directive) const {
    const std::string& name = directive.text;
    std::string why;
    if (name == "{")
      why = "'#{' code blocks are not supported";
    else if (name == "calc" || name == "codeStream")
      why = "directive '#" + name +
            "' is not supported (pfemFoam never compiles code from a dictionary; for "
            "arithmetic use #eval{ expression })";
    else if (name == "includeEtc" || name == "includeFunc")
      why = "directive '#" + name + "' is not supported (use #include \"file\" with a path)";
    else
      why = "directive '#" + name + "' is not supported";
    fail(directive.where,
         why +
             "; pfemFoam supports only #include \"file\" and #includeIfPresent \"file\", "
             "between entries, and #eval{ expression } as a value");
  }
};

// ---- Dictionary ------------------------------------------------------------------------

Dictionary::Dictionary() = default;

Dictionary Dictionary::fromFile(const std::filesystem::path& file) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(file, error))
    throw InputError(
        SourceLocation{file.string()}, "",
        "cannot open the dictionary file '" + file.string() + "'" +
            (std::filesystem::exists(file, error) ? " (not a regular file)" : " (no such file)"));
  if (const std::uintmax_t size = std::filesystem::file_size(file, error);
      !error && size > DictionaryLimits::fileBytes)
    throw InputError(SourceLocation{file.string()}, "",
                     "the dictionary file '" + file.string() + "' is larger than " +
                         std::to_string(DictionaryLimits::fileBytes >> 20) +
                         " MB, the reader's limit");
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in)
    throw InputError(SourceLocation{file.string()}, "",
                     "cannot read the dictionary file '" + file.string() + "'");
  return DictionaryParser::parse(text.str(), file.string(), &file);
}

Dictionary Dictionary::fromString(std::string_view text, const std::string& fileName) {
  return DictionaryParser::parse(std::string(text), fileName, nullptr);
}

const Entry* Dictionary::findEntry(const std::string& key) const {
  if (const auto exact = exactKeyIndex_.find(key); exact != exactKeyIndex_.end())
    return &entries_[exact->second];
  // The last pattern defined wins, as in OpenFOAM.
  for (auto it = patternKeyPositions_.rbegin(); it != patternKeyPositions_.rend(); ++it)
    if (patternMatches(*entries_[*it].pattern_, key)) return &entries_[*it];
  return nullptr;
}

bool Dictionary::found(const std::string& key) const { return findEntry(key) != nullptr; }

bool Dictionary::isDict(const std::string& key) const {
  const Entry* entry = findEntry(key);
  return entry && entry->isDict();
}

const Entry& Dictionary::entry(const std::string& key) const {
  if (const Entry* found = findEntry(key)) return *found;
  const std::string message = "missing required key '" + key + "'";
  const std::string near = nearestKey(key, keys());
  if (!near.empty())
    throw InputError(findEntry(near)->where(), joinPath(keyPath_, key),
                     message + "; found '" + near + "' here: did you mean '" + key + "'?");
  throw InputError(where_, joinPath(keyPath_, key),
                   message + (keyPath_.empty() ? std::string(" at the top level")
                                               : " in sub-dictionary '" + keyPath_ + "'"));
}

const Dictionary& Dictionary::subDict(const std::string& key) const { return entry(key).dict(); }

const Dictionary* Dictionary::findDict(const std::string& key) const {
  const Entry* entry = findEntry(key);
  return entry ? &entry->dict() : nullptr;
}

std::vector<std::string> Dictionary::keys() const {
  std::vector<std::string> result;
  for (const Entry& entry : entries_)
    if (!entry.regexKey_ && entry.key_ != "FoamFile") result.push_back(entry.key_);
  return result;
}

double Dictionary::getDimensioned(const std::string& key, const Dimensions& expected) const {
  const Entry& dimensioned = entry(key);
  const std::vector<ValueItem>& items = dimensioned.items();
  std::size_t i = 0;
  // OpenFOAM's older form repeats the name: `nu nu [0 2 -1 0 0 0 0] 1e-06;`.
  if (items.size() == 3 && items[0].kind == ValueItem::Kind::word &&
      items[0].text == dimensioned.key())
    i = 1;
  if (i < items.size() && items[i].kind == ValueItem::Kind::dimensions) {
    const Dimensions found = dimensionsOf(items[i]);
    if (!(found == expected))
      throw InputError(items[i].where, dimensioned.keyPath(),
                       "wrong dimensions: found " + found.str() + " (" + unitsText(found) +
                           "), expected " + expected.str() + " (" + unitsText(expected) + ")");
    ++i;
  }
  if (items.size() != i + 1 || items[i].kind != ValueItem::Kind::number)
    throw InputError(
        items.empty() ? dimensioned.where() : items.front().where, dimensioned.keyPath(),
        "expected '" + expected.str() + " value' or a number, found '" + itemsText(items) + "'");
  return items[i].number;
}

double Dictionary::getDimensionedOrDefault(const std::string& key, const Dimensions& expected,
                                           double fallback) const {
  return found(key) ? getDimensioned(key, expected) : fallback;
}

void Dictionary::checkKeys(const std::vector<std::string>& allowed) const {
  for (const Entry& entry : entries_) {
    if (entry.key_ == "FoamFile") continue;
    if (entry.regexKey_) {
      const bool matchesSome = std::any_of(allowed.begin(), allowed.end(), [&](const auto& key) {
        return patternMatches(*entry.pattern_, key);
      });
      if (!matchesSome)
        entry.error("the pattern \"" + entry.key_ +
                    "\" matches none of the valid keys: " + joined(allowed));
      continue;
    }
    if (std::find(allowed.begin(), allowed.end(), entry.key_) != allowed.end()) continue;
    const std::string near = nearestKey(entry.key_, allowed);
    entry.error(
        "unknown key '" + entry.key_ + "'" +
        (near.empty() ? "; valid keys are: " + joined(allowed) : "; did you mean '" + near + "'?"));
  }
}

void Dictionary::error(const std::string& key, const std::string& message) const {
  if (const Entry* found = findEntry(key)) found->error(message);
  throw InputError(where_, joinPath(keyPath_, key), message);
}

}  // namespace pfem
