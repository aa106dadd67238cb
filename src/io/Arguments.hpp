#pragma once
// Command line shared by every application: -case DIR (default: the current folder),
// -help, -version, plus the options an application adds. OpenFOAM-style single-dash
// long options are accepted (and --double-dash ones).
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace pfem {

class Arguments {
 public:
  // `synopsis`: one line saying what the application does, for -help.
  Arguments(std::string application, std::string synopsis);

  void addFlag(const std::string& name, const std::string& help);
  void addOption(const std::string& name, const std::string& valueName, const std::string& help);
  // An option that may be given several times (-patch a -patch b).
  void addRepeatableOption(const std::string& name, const std::string& valueName,
                           const std::string& help);

  // Parses argv. On -help or -version prints and exits 0; on a bad command line prints
  // the error and the usage to stderr and exits 1.
  void parse(int argc, char** argv);

  const std::filesystem::path& caseDir() const { return caseDir_; }
  bool flag(const std::string& name) const;
  bool has(const std::string& option) const;
  std::string option(const std::string& option) const;                // "" if absent
  std::vector<std::string> options(const std::string& option) const;  // every value given
  const std::string& application() const { return application_; }

 private:
  struct Spec {
    std::string name, valueName, help;
    bool takesValue;
    bool repeatable = false;
  };
  std::string application_, synopsis_;
  std::vector<Spec> specs_;
  std::vector<std::pair<std::string, std::string>> given_;
  std::filesystem::path caseDir_ = ".";
};

// Runs body(); prints an InputError or other std::exception as "<app>: <what>" to stderr
// and returns 1; returns body()'s value otherwise. Every main uses it.
int runApplication(const std::string& application, const std::function<int()>& body);

}  // namespace pfem
