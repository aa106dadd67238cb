#include "core/InputError.hpp"

namespace pfem {

std::string SourceLocation::str() const {
  std::string s = file.empty() ? std::string("<input>") : file;
  if (line > 0) s += ":" + std::to_string(line);
  if (line > 0 && column > 0) s += ":" + std::to_string(column);
  return s;
}

namespace {

// Control characters from the input (a file name, a key, a value) are shown as \xNN, never
// sent raw to the terminal; line breaks and tabs of the message itself are kept.
std::string printable(const std::string& text) {
  static const char* const hex = "0123456789abcdef";
  std::string result;
  result.reserve(text.size());
  for (const char c : text) {
    const auto code = static_cast<unsigned char>(c);
    if ((code < 0x20 && c != '\n' && c != '\t') || code == 0x7f)
      result.append("\\x").append(1, hex[code >> 4]).append(1, hex[code & 0xf]);
    else
      result += c;
  }
  return result;
}

std::string format(const SourceLocation& where, const std::string& keyPath,
                   const std::string& message) {
  std::string s = where.str() + ": error: ";
  if (!keyPath.empty()) s += "in '" + keyPath + "': ";
  return printable(s + message);
}

}  // namespace

InputError::InputError(SourceLocation where, std::string keyPath, const std::string& message)
    : std::runtime_error(format(where, keyPath, message)),
      where_(std::move(where)),
      keyPath_(std::move(keyPath)) {}

InputError::InputError(const std::string& message)
    : std::runtime_error(printable("error: " + message)) {}

}  // namespace pfem
