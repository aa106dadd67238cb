#include "io/TableFile.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <system_error>

#include "core/InputError.hpp"
#include "io/Dictionary.hpp"

namespace pfem {

namespace {

[[noreturn]] void fail(const std::filesystem::path& file, int line, int column,
                       const std::string& message) {
  throw InputError(SourceLocation{file.string(), line, column}, "", message);
}

// What a word looks like in a message: at most 40 characters, no control characters.
std::string shown(const std::string& word) {
  std::string text;
  for (const char c : word.substr(0, 40)) {
    const auto u = static_cast<unsigned char>(c);
    text += u < 0x20 || u == 0x7f ? '?' : c;
  }
  return word.size() > 40 ? text + "..." : text;
}

}  // namespace

TableFile readTableFile(const std::filesystem::path& file,
                        const std::vector<std::string>& columnNames) {
  std::error_code ec;
  const bool isFile = std::filesystem::is_regular_file(file, ec);
  if (!isFile)
    throw InputError(SourceLocation{file.string(), 0, 0}, "",
                     std::filesystem::exists(file, ec) ? "not a regular file" : "no such file");
  const std::uintmax_t bytes = std::filesystem::file_size(file, ec);
  if (ec || bytes > DictionaryLimits::fileBytes)
    throw InputError(SourceLocation{file.string(), 0, 0}, "",
                     ec ? "cannot read its size: " + ec.message()
                        : "the file has " + std::to_string(bytes) + " bytes, more than the " +
                              std::to_string(DictionaryLimits::fileBytes) +
                              " a data file may have");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(SourceLocation{file.string(), 0, 0}, "", "cannot open the file");

  const std::size_t columns = columnNames.size();
  const std::string header = joined(columnNames, " ");
  TableFile table;
  table.file = file;
  table.columns = columns;
  std::string text;
  std::vector<double> row;
  int line = 0;
  while (std::getline(in, text)) {
    ++line;
    if (const std::size_t hash = text.find('#'); hash != std::string::npos) text.resize(hash);
    row.clear();
    std::size_t count = 0;  // numbers on the line (only the first `columns` are kept)
    std::size_t at = 0;
    for (;;) {
      while (at < text.size() && (text[at] == ' ' || text[at] == '\t' || text[at] == '\r')) ++at;
      if (at == text.size()) break;
      std::size_t end = at;
      while (end < text.size() && text[end] != ' ' && text[end] != '\t' && text[end] != '\r') ++end;
      const std::string word = text.substr(at, end - at);
      const int column = static_cast<int>(at) + 1;
      // std::from_chars does not take a leading '+'.
      const bool plus = word[0] == '+' && word.size() > 1 && word[1] != '-';
      const char* first = word.data() + (plus ? 1 : 0);
      double value = 0.0;
      const auto [stop, errc] = std::from_chars(first, word.data() + word.size(), value);
      if (errc == std::errc::result_out_of_range)
        fail(file, line, column, "the number '" + shown(word) + "' is out of range");
      if (errc != std::errc() || stop != word.data() + word.size())
        fail(file, line, column,
             "expected a number, found '" + shown(word) + "' (rows are: " + header + ")");
      if (!std::isfinite(value))
        fail(file, line, column, "the value '" + shown(word) + "' is not a finite number");
      if (++count <= columns) row.push_back(value);
      at = end;
    }
    if (count == 0) continue;
    if (count != columns)
      fail(file, line, 1,
           "expected " + std::to_string(columns) + " columns (" + header + "), found " +
               std::to_string(count));
    if (table.rows() == TableFile::maxRows)
      fail(file, line, 1,
           "more than " + std::to_string(TableFile::maxRows) + " rows, the most a table may have");
    table.values.insert(table.values.end(), row.begin(), row.end());
    table.lines.push_back(line);
  }
  if (in.bad()) throw InputError(SourceLocation{file.string(), line, 0}, "", "read error");
  return table;
}

}  // namespace pfem
