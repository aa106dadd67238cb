#include "post/DataFile.hpp"

#include <cstdio>
#include <stdexcept>

#include "io/AtomicFile.hpp"

namespace pfem {

DataFile::DataFile(std::filesystem::path file, std::vector<std::string> columns,
                   std::vector<std::string> comments)
    : file_(std::move(file)), columns_(std::move(columns)), comments_(std::move(comments)) {}

void DataFile::append(const std::vector<double>& row) {
  if (row.size() != columns_.size())
    throw std::logic_error("DataFile " + file_.string() + ": row of the wrong length");
  rows_.push_back(row);
}

void DataFile::flush() const {
  std::string text;
  for (const std::string& c : comments_) text += "# " + c + "\n";
  text += "#";
  for (const std::string& c : columns_) text += " " + c;
  text += "\n";
  char buffer[32];
  for (const auto& row : rows_) {
    for (std::size_t k = 0; k < row.size(); ++k) {
      std::snprintf(buffer, sizeof buffer, k ? " %.10g" : "%.10g", row[k]);
      text += buffer;
    }
    text += "\n";
  }
  writeFileAtomically(file_, text);
}

std::filesystem::path postProcessingFile(const std::filesystem::path& caseDir,
                                         const std::string& function,
                                         const std::string& startTimeName,
                                         const std::string& fileName) {
  return caseDir / "postProcessing" / function / startTimeName / fileName;
}

}  // namespace pfem
