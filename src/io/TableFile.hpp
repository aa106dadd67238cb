#pragma once
// A plain table of numbers in a file: one row a line, the columns separated by blanks,
// '#' starts a comment (to the end of the line), blank lines are skipped. For the data a
// dictionary points at, such as a ground-acceleration record (`file "accel.dat";`).
// Every problem is an InputError at the file's line: a word that is not a number, a value
// that is not finite (nan, inf, 1e400), a row with the wrong number of columns, a file
// that is missing, unreadable or larger than a dictionary may be, more than maxRows rows.
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace pfem {

struct TableFile {
  // More rows than a record needs (an hour at 500 Hz), far below the memory of a machine.
  static constexpr std::size_t maxRows = 2'000'000;

  std::filesystem::path file;
  std::size_t columns = 0;
  std::vector<double> values;  // row after row, each of `columns` finite numbers
  std::vector<int> lines;      // the file's line of each row (1-based)

  std::size_t rows() const { return lines.size(); }
  double operator()(std::size_t row, std::size_t column) const {
    return values[row * columns + column];
  }
};

// columnNames: what the columns are, for the messages ("t ax ay"); their count is the
// number of columns each row must have.
TableFile readTableFile(const std::filesystem::path& file,
                        const std::vector<std::string>& columnNames);

}  // namespace pfem
