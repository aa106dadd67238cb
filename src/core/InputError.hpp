#pragma once
// The one exception type for bad input: it says where (file, line, column), which key
// (a path such as "water/rho"), and what was wrong. Applications print what() and exit 1.
#include <stdexcept>
#include <string>

namespace pfem {

struct SourceLocation {
  std::string file;         // empty when not from a file
  int line = 0;             // 1-based; 0 when unknown
  int column = 0;           // 1-based; 0 when unknown
  std::string str() const;  // "file:line:col" (parts that are unknown are left out)
};

class InputError : public std::runtime_error {
 public:
  // what() = "<file>:<line>:<col>: error: [in '<keyPath>': ]<message>"
  InputError(SourceLocation where, std::string keyPath, const std::string& message);
  // An error that is not tied to a place in a file (e.g. a missing folder).
  explicit InputError(const std::string& message);

  const SourceLocation& where() const { return where_; }
  const std::string& keyPath() const { return keyPath_; }

 private:
  SourceLocation where_;
  std::string keyPath_;
};

}  // namespace pfem
