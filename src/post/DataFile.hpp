#pragma once
// A post-processing table, postProcessing/<function>/<startTime>/<name>.dat: whitespace
// columns under a '#' header, as OpenFOAM's function objects write them. Rows are kept in
// memory and the file is rewritten atomically on flush(), so a killed run leaves a
// complete file as of its last write time.
#include <filesystem>
#include <string>
#include <vector>

namespace pfem {

class DataFile {
 public:
  DataFile(std::filesystem::path file, std::vector<std::string> columns,
           std::vector<std::string> comments = {});
  void append(const std::vector<double>& row);
  void flush() const;
  const std::filesystem::path& path() const { return file_; }
  const std::vector<std::vector<double>>& rows() const { return rows_; }

 private:
  std::filesystem::path file_;
  std::vector<std::string> columns_, comments_;
  std::vector<std::vector<double>> rows_;
  std::string text_;  // rows_ as written
};

// postProcessing/<function>/<startTimeName>/<fileName>
std::filesystem::path postProcessingFile(const std::filesystem::path& caseDir,
                                         const std::string& function,
                                         const std::string& startTimeName,
                                         const std::string& fileName);

}  // namespace pfem
