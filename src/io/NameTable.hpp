#pragma once
// One run-time choice by name: a function object's type, a transport model, a linear or
// nonlinear solver, a controlDict word. The table holds the known names, each with what it
// selects (an enum value, a factory), and gives the one error for a name that is none of
// them: the entry's file, line and key, the valid names, and the nearest one
//   'frontPositon' is not a valid type; valid words are: frontPosition, centreOfMass
//   (did you mean 'frontPosition'?)
#include <string>
#include <utility>
#include <vector>

#include "io/Dictionary.hpp"

namespace pfem {

template <class Value>
class NameTable {
 public:
  // what: the key the name is given at, for the message ("type", "transportModel").
  NameTable(std::string what, std::vector<std::pair<std::string, Value>> entries)
      : what_(std::move(what)), entries_(std::move(entries)) {
    for (const auto& entry : entries_) names_.push_back(entry.first);
  }

  const std::vector<std::string>& names() const { return names_; }

  // What `name` selects, or nullptr.
  const Value* find(const std::string& name) const {
    for (const auto& entry : entries_)
      if (entry.first == name) return &entry.second;
    return nullptr;
  }

  // What `name`, the value of `entry`, selects; InputError at the entry when it is unknown.
  const Value& select(const Entry& entry, const std::string& name) const {
    if (const Value* value = find(name)) return *value;
    entry.error(unknownMessage(name));
  }

  // What the word at `key` of `dict` selects; InputError at the entry when it is unknown
  // or missing.
  const Value& select(const Dictionary& dict, const std::string& key) const {
    return select(dict.entry(key), dict.get<std::string>(key));
  }

  // The same, with the name `fallback` when `key` is absent.
  const Value& select(const Dictionary& dict, const std::string& key,
                      const std::string& fallback) const {
    const Entry* entry = dict.findEntry(key);
    return entry ? select(*entry, entry->as<std::string>()) : *find(fallback);
  }

  // "'<name>' is not a valid <what><why>; valid words are: ... (did you mean '...'?)".
  std::string unknownMessage(const std::string& name, const std::string& why = "") const {
    const std::string near = nearestKey(name, names_);
    return "'" + name + "' is not a valid " + what_ + why + "; " +
           (names_.size() == 1 ? "the only valid word is: " : "valid words are: ") +
           joined(names_) + (near.empty() ? "" : " (did you mean '" + near + "'?)");
  }

 private:
  std::string what_;
  std::vector<std::pair<std::string, Value>> entries_;
  std::vector<std::string> names_;
};

}  // namespace pfem
