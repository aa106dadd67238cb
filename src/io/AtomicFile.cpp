#include "io/AtomicFile.hpp"

#include <unistd.h>

#include <fstream>
#include <stdexcept>

namespace pfem {

void writeFileAtomically(const std::filesystem::path& file, const std::string& contents) {
  namespace fs = std::filesystem;
  if (file.has_parent_path()) fs::create_directories(file.parent_path());
  // (Appending instead of chaining operator+ avoids a false -Wrestrict in g++ 12.)
  std::string name = ".";
  name += file.filename().string();
  name += ".tmp-";
  name += std::to_string(getpid());
  const fs::path temporary = file.parent_path() / name;
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << contents;
    out.flush();
    if (!out) throw std::runtime_error("cannot write " + temporary.string());
  }
  fs::rename(temporary, file);
}

}  // namespace pfem
