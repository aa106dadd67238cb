#pragma once
// Reader for OpenFOAM-syntax dictionaries (system/controlDict, constant/..., ...).
//
// Syntax: optional `FoamFile { ... }` header (kept out of keys()); `key value;` with
// one or more tokens; sub-dictionaries `name { ... }`; lists `( ... )` and `N( ... )`
// (N checked); vectors `(x y)`; words, "quoted strings", numbers, booleans
// (yes/no/on/off/true/false); `//` and `/* */` comments; `#include "file"` (relative
// to the including file) and `#includeIfPresent "file"`; `$name`, `$sub/key` and
// `$../key` expansion (scoped like OpenFOAM: the current dictionary, then its parents);
// quoted regex keys `"(water|mud)" { ... }` (exact keys win over regex keys, the last
// regex defined wins); dimensioned entries `mu [1 -1 -1 0 0 0 0] 1e-3;`; OpenFOAM's
// `#eval{ expression }` and `#eval "expression"` as a value, one number computed from
// numbers and $macros (io/DictionaryExpression.hpp). Other directives (`#calc`,
// `#codeStream`, ...) are refused with an InputError.
//
// As in OpenFOAM (default `#inputMode merge`): a later `key value;` replaces an earlier
// one in place; a later `name { ... }` merges into an earlier sub-dictionary `name`; a
// `$name;` line inside a dictionary merges the sub-dictionary `name` into it
// (`water { $defaults; rho 1; }`), and `key $name;` makes `key` a copy of it. Macros are
// expanded while parsing (they see only what was defined above them), so a parsed
// Dictionary holds no references to its parents and can be copied and moved freely.
//
// Every error is an InputError naming file, line, column, the key path ("water/rho"),
// what was found and what was expected. A missing or unknown key gets the nearest
// valid one: "did you mean 'writeInterval'?".
//
// Hostile input is refused before it costs much memory, time or stack: the limits in
// DictionaryLimits (far beyond what a case needs) each give an InputError naming the
// limit, and control characters outside comments are refused (never echoed raw).
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "core/InputError.hpp"
#include "core/Vector.hpp"
#include "io/Dimensions.hpp"

namespace pfem {

// What one dictionary file (with its includes) may hold.
struct DictionaryLimits {
  // Sub-dictionaries and lists together, counted from the top level (which is 0):
  // the reader, copies and destructors recurse once per level.
  static constexpr int nestingDepth = 100;
  static constexpr int includeDepth = 64;           // files open at once through #include
  static constexpr std::size_t tokenLength = 4096;  // a word, string, number or macro name
  static constexpr std::size_t keyLength = 256;     // a key, a pattern key, a macro's key
  static constexpr int patternKeysPerDictionary = 64;
  // States of a pattern key's automaton (about one per character; a counted
  // repetition {n} copies what it repeats n times): matching a key costs its length times
  // this.
  static constexpr double patternStates = 512;
  // What the macros of one file may spend matching their names against pattern keys, in
  // states x characters (about 2 s).
  static constexpr double patternWork = 1e8;
  // Values (each number, word, string and list counts one) and entries, after macros and
  // uniform lists N{value} are expanded: about 200 MB at most.
  static constexpr std::size_t valueItems = 1'000'000;
  static constexpr std::uintmax_t fileBytes = 64u << 20;  // a file and its includes together
};

// One item of a value: a word, a quoted string, a number, a dimension set `[...]`, or a
// parenthesized list of items.
struct ValueItem {
  enum class Kind { word, string, number, dimensions, list };
  Kind kind = Kind::word;
  std::string text;              // word or string contents; number as written
  double number = 0.0;           // for numbers
  bool isInteger = false;        // number written without '.', 'e' or 'E'
  std::vector<ValueItem> items;  // for lists (and the 7 numbers of a dimension set)
  SourceLocation where;
};

class Dictionary;
struct CompiledPattern;  // a pattern key's regular expression, compiled once

// A `key value;` entry or a `key { ... }` sub-dictionary.
class Entry {
 public:
  const std::string& key() const { return key_; }
  const std::string& keyPath() const { return keyPath_; }  // "water/rho"
  const SourceLocation& where() const { return where_; }
  bool isDict() const { return dict_ != nullptr; }
  const Dictionary& dict() const;               // InputError if not a dictionary
  const std::vector<ValueItem>& items() const;  // InputError if a dictionary

  // Typed conversion; InputError (with location and what was found) when the entry
  // does not have that form. Supported T: double, int, std::int64_t, bool, std::string
  // (a word or a quoted string), Vector (a list of `dim` numbers; in 2D an OpenFOAM-style
  // `(x y 0)` is accepted, a non-zero z refused), std::vector<double>,
  // std::vector<int>, std::vector<std::string>, std::vector<Vector>,
  // std::vector<std::vector<double>> (a table). A leading dimension set is refused here:
  // read dimensioned scalars with Dictionary::getDimensioned.
  template <class T>
  T as() const;

  [[noreturn]] void error(const std::string& message) const;  // InputError at this entry

 private:
  friend class Dictionary;
  friend class DictionaryParser;
  std::string key_, keyPath_;
  SourceLocation where_;
  bool regexKey_ = false;
  std::shared_ptr<const CompiledPattern> pattern_;  // for regex keys
  std::vector<ValueItem> items_;
  std::shared_ptr<Dictionary> dict_;
};

class Dictionary {
 public:
  Dictionary();
  static Dictionary fromFile(const std::filesystem::path& file);  // InputError if unreadable
  static Dictionary fromString(std::string_view text, const std::string& fileName = "<string>");

  const std::string& keyPath() const { return keyPath_; }  // "" for the top level
  const SourceLocation& where() const { return where_; }
  const std::string& fileName() const { return where_.file; }

  bool found(const std::string& key) const;  // exact key or regex match
  bool isDict(const std::string& key) const;
  const Entry* findEntry(const std::string& key) const;  // nullptr if absent
  const Entry& entry(const std::string& key) const;      // InputError (did you mean) if absent
  const Dictionary& subDict(const std::string& key) const;
  const Dictionary* findDict(const std::string& key) const;  // nullptr if absent
  std::vector<std::string> keys() const;  // exact keys in file order (FoamFile excluded)

  template <class T>
  T get(const std::string& key) const {
    return entry(key).as<T>();
  }
  template <class T>
  T getOrDefault(const std::string& key, const T& fallback) const {
    const Entry* e = findEntry(key);
    return e ? e->as<T>() : fallback;
  }

  // `key [dims] value;` or `key value;`. When the entry carries dimensions they must equal
  // `expected` (InputError naming both otherwise).
  double getDimensioned(const std::string& key, const Dimensions& expected) const;
  double getDimensionedOrDefault(const std::string& key, const Dimensions& expected,
                                 double fallback) const;

  // Unknown keys are errors in the dictionaries we define: throws InputError at the first
  // key not in `allowed` (FoamFile excepted), with "did you mean '<nearest>'?".
  void checkKeys(const std::vector<std::string>& allowed) const;

  // InputError at the entry `key` (or at this dictionary when absent).
  [[noreturn]] void error(const std::string& key, const std::string& message) const;

 private:
  friend class Entry;
  friend class DictionaryParser;
  std::string keyPath_;
  SourceLocation where_;
  std::vector<Entry> entries_;  // in file order; a later duplicate key replaces the earlier
  // Exact keys -> position in entries_: a file of many keys is read in linear time.
  std::unordered_map<std::string, std::size_t> exactKeyIndex_;
  std::vector<std::size_t> patternKeyPositions_;  // in entries_, in file order
};

// The valid key closest to `key` by edit distance, or "" if none is reasonably close.
std::string nearestKey(const std::string& key, const std::vector<std::string>& candidates);

// The words separated by `separator`: "a, b, c" (for messages that list names).
std::string joined(const std::vector<std::string>& words, const std::string& separator = ", ");

}  // namespace pfem
