#include "io/RunProtection.hpp"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <vector>

#include "core/InputError.hpp"
#include "io/TimeNames.hpp"

namespace pfem {

std::vector<std::string> protectLaterResults(const std::filesystem::path& caseDir, double startTime,
                                             const std::string& startTimeName, bool overwrite,
                                             bool continuing) {
  namespace fs = std::filesystem;
  std::vector<fs::path> later, ofThisStart;
  // The start folder itself is never "later": its name is the time rounded to
  // timePrecision, which may exceed the exact time it holds (0.961178 for 0.9611776981,
  // the last good state a failed run writes).
  for (const TimeFolder& t : listTimeFolders(caseDir))
    if (t.path.filename() != startTimeName &&
        t.value > startTime + 1e-12 * std::max(1.0, std::abs(startTime)))
      later.push_back(t.path);
  const fs::path post = caseDir / "postProcessing";
  if (fs::is_directory(post))
    for (const auto& function : fs::directory_iterator(post))
      if (fs::exists(function.path() / startTimeName))
        ofThisStart.push_back(function.path() / startTimeName);
  std::vector<std::string> replaced;
  if (continuing && later.empty()) {
    for (const fs::path& p : ofThisStart) {
      replaced.push_back("replacing " + fs::relative(p, caseDir).string() +
                         ", left by a run from " + startTimeName + " that wrote no later folder");
      fs::remove_all(p);
    }
    return replaced;
  }
  later.insert(later.end(), ofThisStart.begin(), ofThisStart.end());
  if (later.empty()) return replaced;
  if (!overwrite) {
    std::string list;
    for (std::size_t k = 0; k < later.size() && k < 6; ++k)
      list.append(" ").append(fs::relative(later[k], caseDir).string());
    if (later.size() > 6) list += " ... (" + std::to_string(later.size()) + " in all)";
    throw InputError("results after the start time " + startTimeName + " exist:" + list +
                     "; run with -overwrite to replace them, or set startFrom latestTime");
  }
  for (const fs::path& p : later) fs::remove_all(p);
  return replaced;
}

namespace {

// The pid of a leftover's name `.<name>.<purpose>-<pid>`, or -1 when it is none.
long leftoverPid(const std::string& name, const std::string& purpose, std::string& base) {
  const std::string tag = "." + purpose + "-";
  const std::size_t at = name.rfind(tag);
  if (name.size() < 2 || name[0] != '.' || at == std::string::npos || at < 2) return -1;
  const std::string digits = name.substr(at + tag.size());
  if (digits.empty() || digits.size() > 10 ||
      digits.find_first_not_of("0123456789") != std::string::npos)
    return -1;
  base = name.substr(1, at - 1);
  return std::stol(digits);
}

bool processGone(long pid) { return ::kill(pid_t(pid), 0) == -1 && errno == ESRCH; }

}  // namespace

std::vector<std::string> cleanLeftoversOfKilledRuns(const std::filesystem::path& caseDir) {
  namespace fs = std::filesystem;
  std::vector<std::string> done;
  std::vector<fs::path> folders{caseDir};
  const fs::path post = caseDir / "postProcessing";
  if (fs::is_directory(post))
    for (const auto& function : fs::directory_iterator(post))
      if (function.is_directory())
        for (const auto& start : fs::directory_iterator(function.path()))
          if (start.is_directory()) folders.push_back(start.path());
  for (const fs::path& folder : folders) {
    std::vector<fs::path> entries;
    for (const auto& entry : fs::directory_iterator(folder)) entries.push_back(entry.path());
    for (const fs::path& entry : entries) {
      const std::string name = entry.filename().string();
      const std::string shown = fs::relative(entry, caseDir).string();
      std::string base;
      if (const long pid = leftoverPid(name, "tmp", base); pid > 0 && processGone(pid)) {
        fs::remove_all(entry);
        done.push_back("removed " + shown + ", a write of a killed run (pid " +
                       std::to_string(pid) + ")");
      } else if (const long old = leftoverPid(name, "old", base); old > 0 && processGone(old)) {
        const fs::path target = folder / base;
        if (fs::exists(target)) {
          fs::remove_all(entry);
          done.push_back("removed " + shown + ", replaced by " + base +
                         " before its run was killed");
        } else {
          fs::rename(entry, target);
          done.push_back("put " + shown + " back as " + base +
                         ": its run was killed while replacing it");
        }
      }
    }
  }
  return done;
}

namespace {

// Whether a file can be created in `folder`; the reason when not.
bool canCreateIn(const std::filesystem::path& folder, std::string& reason) {
  const std::filesystem::path probe =
      folder / (".pfemWriteCheck-" + std::to_string(static_cast<long>(::getpid())));
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (fd < 0) {
    reason = std::strerror(errno);
    return errno == EEXIST;  // a probe of an earlier run of this pid: the folder is writable
  }
  ::close(fd);
  ::unlink(probe.c_str());
  return true;
}

}  // namespace

void checkCaseWritable(const std::filesystem::path& caseDir) {
  std::vector<std::filesystem::path> folders{caseDir};
  std::error_code ec;
  const std::filesystem::path post = caseDir / "postProcessing";
  if (std::filesystem::is_directory(post, ec)) {
    folders.push_back(post);
    for (auto it = std::filesystem::recursive_directory_iterator(post, ec);
         !ec && it != std::filesystem::recursive_directory_iterator(); it.increment(ec)) {
      if (it.depth() >= 1) it.disable_recursion_pending();
      if (it->is_directory(ec) && !it->is_symlink(ec)) folders.push_back(it->path());
    }
  }
  for (const auto& folder : folders) {
    std::string reason;
    if (!canCreateIn(folder, reason))
      throw InputError("cannot write in " +
                       std::filesystem::absolute(folder).lexically_normal().string() + " (" +
                       reason +
                       "): the run writes its time folders, the .pvd and postProcessing/ in the "
                       "case folder; make it writable, or run a copy of the case");
  }
}

}  // namespace pfem
