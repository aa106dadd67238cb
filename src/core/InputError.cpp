#include "core/InputError.hpp"

namespace pfem {

std::string SourceLocation::str() const {
  std::string s = file.empty() ? std::string("<input>") : file;
  if (line > 0) s += ":" + std::to_string(line);
  if (line > 0 && column > 0) s += ":" + std::to_string(column);
  return s;
}

namespace {
std::string format(const SourceLocation& where, const std::string& keyPath,
                   const std::string& message) {
  std::string s = where.str() + ": error: ";
  if (!keyPath.empty()) s += "in '" + keyPath + "': ";
  return s + message;
}
}  // namespace

InputError::InputError(SourceLocation where, std::string keyPath, const std::string& message)
    : std::runtime_error(format(where, keyPath, message)),
      where_(std::move(where)),
      keyPath_(std::move(keyPath)) {}

InputError::InputError(const std::string& message) : std::runtime_error("error: " + message) {}

}  // namespace pfem
