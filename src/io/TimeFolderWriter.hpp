#pragma once
// Writes a case's time folders and its .pvd on a second thread, so that the solver steps on
// while VTK builds, compresses and writes the grid: on a small case the writes are a large
// share of the run, and the machine has a second core (benchmarks/damBreak has the split).
//
// One write is in flight at a time: write() first waits for the one before, so the folders
// and the .pvd appear in time order and at most one copy of the state is held. Each folder is
// still written atomically (writeTimeFolder), so a killed run leaves only complete folders.
// The error of a background write is rethrown by the next write() or by finish(); the
// destructor waits for the write in flight and prints an error nobody collected.
#include <exception>
#include <filesystem>
#include <string>
#include <thread>

#include "core/CaseState.hpp"

namespace pfem {

class TimeFolderWriter {
 public:
  explicit TimeFolderWriter(std::filesystem::path caseDir);
  ~TimeFolderWriter();
  TimeFolderWriter(const TimeFolderWriter&) = delete;
  TimeFolderWriter& operator=(const TimeFolderWriter&) = delete;

  // Starts writing <case>/<timeName>/ from `state` (a copy: the caller's state goes on
  // changing), then the .pvd. See writeTimeFolder for `overwrite`.
  void write(const std::string& timeName, CaseState state, bool overwrite);

  // Waits for the write in flight; rethrows its error.
  void finish();

  // The writing thread's busy time so far (finished writes).
  double writingSeconds() const { return writingSeconds_; }

 private:
  void join();

  std::filesystem::path caseDir_;
  std::thread thread_;
  std::exception_ptr error_;
  double writingSeconds_ = 0.0;    // the finished writes, summed by join()
  double lastWriteSeconds_ = 0.0;  // set by the thread, read after it is joined
};

}  // namespace pfem
