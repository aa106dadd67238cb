#include "io/TimeFolderWriter.hpp"

#include <chrono>
#include <cstdio>
#include <utility>

#include "io/CaseFiles.hpp"

namespace pfem {

TimeFolderWriter::TimeFolderWriter(std::filesystem::path caseDir) : caseDir_(std::move(caseDir)) {}

TimeFolderWriter::~TimeFolderWriter() {
  join();
  if (error_) {
    try {
      std::rethrow_exception(error_);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "pfemFoam: a background write failed: %s\n", e.what());
    } catch (...) {
      std::fprintf(stderr, "pfemFoam: a background write failed\n");
    }
  }
}

void TimeFolderWriter::join() {
  if (!thread_.joinable()) return;
  thread_.join();
  writingSeconds_ += lastWriteSeconds_;
  lastWriteSeconds_ = 0.0;
}

void TimeFolderWriter::finish() {
  join();
  if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
}

void TimeFolderWriter::write(const std::string& timeName, CaseState state, bool overwrite) {
  finish();
  thread_ = std::thread([this, timeName, state = std::move(state), overwrite] {
    const auto start = std::chrono::steady_clock::now();
    try {
      writeTimeFolder(caseDir_, timeName, state, overwrite);
      writePvd(caseDir_);
    } catch (...) {
      error_ = std::current_exception();
    }
    lastWriteSeconds_ =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  });
}

}  // namespace pfem
