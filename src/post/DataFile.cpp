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
  // Formatted once: flush() rewrites the whole file at every write time of a long run.
  char buffer[32];
  for (std::size_t k = 0; k < row.size(); ++k) {
    std::snprintf(buffer, sizeof buffer, k ? " %.10g" : "%.10g", row[k]);
    text_ += buffer;
  }
  text_ += '\n';
}

void DataFile::flush() const {
  std::string header;
  for (const std::string& c : comments_) header += "# " + c + "\n";
  header += "#";
  for (const std::string& c : columns_) header += " " + c;
  header += "\n";
  writeFileAtomically(file_, header + text_);
}

std::filesystem::path postProcessingFile(const std::filesystem::path& caseDir,
                                         const std::string& function,
                                         const std::string& startTimeName,
                                         const std::string& fileName) {
  return caseDir / "postProcessing" / function / startTimeName / fileName;
}

}  // namespace pfem
