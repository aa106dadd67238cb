#pragma once
// Test support: copy a tutorial case into a fresh temporary folder, edit its
// dictionaries, run the built applications on it and read what they wrote.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace pfem::test {

namespace fs = std::filesystem;

struct RunResult {
  int exitStatus = -1;
  std::string output;  // stdout and stderr together
};

class CaseRunner {
 public:
  // Copies tutorials/<tutorial> (without results) to a new temporary folder.
  explicit CaseRunner(const std::string& tutorial, const std::string& tag = "") {
    const fs::path source = fs::path(PFEM_SOURCE_DIR) / "tutorials" / tutorial;
    dir_ =
        fs::temp_directory_path() / ("pfemTest-" + tutorial + tag + "-" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    for (const char* part : {"system", "constant"})
      fs::copy(source / part, dir_ / part, fs::copy_options::recursive);
    for (const auto& e : fs::directory_iterator(source))
      if (e.is_regular_file()) fs::copy_file(e.path(), dir_ / e.path().filename());
  }
  ~CaseRunner() {
    if (!::testing::Test::HasFailure()) fs::remove_all(dir_);
  }
  CaseRunner(const CaseRunner&) = delete;
  CaseRunner& operator=(const CaseRunner&) = delete;

  const fs::path& dir() const { return dir_; }

  // Replaces the value of the first `key value;` entry that starts a line of a dictionary
  // (by text, so the rest of the file stays as the tutorial has it; comments never match).
  void setEntry(const std::string& file, const std::string& key, const std::string& value) {
    std::string text = read(dir_ / file);
    std::size_t at = 0;
    for (;;) {
      at = text.find(key, at);
      if (at == std::string::npos) FAIL() << "no key '" << key << "' in " << file;
      std::size_t lineStart = text.rfind('\n', at == 0 ? 0 : at - 1);
      lineStart = lineStart == std::string::npos ? 0 : lineStart + 1;
      bool startsLine = true;
      for (std::size_t k = lineStart; k < at; ++k)
        if (!std::isspace((unsigned char)text[k])) startsLine = false;
      const bool startsWord = at == 0 || startsLine;
      const bool endsWord =
          at + key.size() < text.size() && std::isspace((unsigned char)text[at + key.size()]);
      if (startsWord && endsWord) break;
      at += key.size();
    }
    const std::size_t end = text.find(';', at);
    text.replace(at, end - at, key + " " + value);
    write(dir_ / file, text);
  }

  RunResult run(const std::string& application, const std::string& arguments = "") const {
    const fs::path log = dir_ / ("test-log." + application);
    const std::string command = std::string(PFEM_BIN_DIR) + "/" + application + " -case " +
                                dir_.string() + " " + arguments + " > " + log.string() + " 2>&1";
    const int status = std::system(command.c_str());
    RunResult r;
    r.exitStatus = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.output = read(log);
    return r;
  }

  static std::string read(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  static void write(const fs::path& file, const std::string& text) {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out << text;
  }

  // Column k of a table.
  static std::vector<double> column(const std::vector<std::vector<double>>& rows, std::size_t k) {
    std::vector<double> values;
    for (const auto& row : rows) values.push_back(row.at(k));
    return values;
  }
  // The largest |value| in column k of a table (0 for none).
  static double maxAbs(const std::vector<std::vector<double>>& rows, std::size_t k) {
    double largest = 0;
    for (const auto& row : rows) largest = std::max(largest, std::abs(row.at(k)));
    return largest;
  }

  // Columns of a postProcessing .dat file ('#' lines skipped).
  static std::vector<std::vector<double>> table(const fs::path& file) {
    std::ifstream in(file);
    std::vector<std::vector<double>> rows;
    std::string line;
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == '#') continue;
      std::istringstream s(line);
      std::vector<double> row;
      std::string word;  // strtod, not >>: the files hold -inf and nan where a value is none
      while (s >> word) row.push_back(std::strtod(word.c_str(), nullptr));
      rows.push_back(row);
    }
    return rows;
  }

 private:
  fs::path dir_;
};

}  // namespace pfem::test
