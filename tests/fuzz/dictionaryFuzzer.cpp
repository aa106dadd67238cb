// dictionaryFuzzer: mutates the tutorials' dictionaries (tutorials/*/system/*,
// tutorials/*/constant/*) and feeds each mutant to the dictionary reader and to the
// reader of that file (ControlDict, PfemSolutionControls, StepSettings,
// TransportProperties, readGravity, Scene), in-process. Every input must either be read
// or be refused with an InputError that names a file of the case and holds no raw
// control character.
// Anything else is a finding: another exception type, a crash (a signal, or a sanitizer
// report), or an input running longer than --timeout seconds.
//
// Input k is made from (--seed, k) alone, so a finding is replayed with --replay k. The
// inputs run in a forked child that the parent restarts after a crash or a hang, so a
// run goes on past its findings; each finding's input is saved under --findings.
// See tests/fuzz/README.md.
#include <signal.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <new>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <typeinfo>
#include <vector>

#include "core/CaseState.hpp"
#include "core/InputError.hpp"
#include "fem/GroundMotion.hpp"
#include "geometry/Scene.hpp"
#include "io/Dictionary.hpp"
#include "io/Gravity.hpp"
#include "io/Time.hpp"
#include "materials/TransportProperties.hpp"
#include "post/FunctionObject.hpp"
#include "solve/PfemSolutionControls.hpp"
#include "solve/StepSettings.hpp"

namespace fs = std::filesystem;
using namespace pfem;

namespace {

struct Options {
  std::uint64_t seed = 1;
  long inputs = 1000;  // 0: until --minutes run out
  double minutes = 0;  // 0: no time limit
  double timeout = 10;
  long replay = -1;
  long memoryMb = 2048;
  bool place = false;  // also placeNodes (the particles) for blockPfemMeshDict
  bool verbose = false;
  fs::path corpus = fs::path(PFEM_SOURCE_DIR) / "tutorials";
  fs::path findings = "fuzzFindings";
};

// One dictionary of the corpus, copied into a scratch case so that #include finds its
// neighbours.
struct SeedFile {
  std::string name;  // tutorial/system/controlDict
  fs::path scratchPath;
  std::string text;
  std::vector<std::string> materialNames;  // of its tutorial
};

// Shared with the child: where it is, and what it found that it could report itself.
struct Progress {
  std::atomic<long> current{-1};
  std::atomic<long> started{0};   // steady-clock ms when `current` began
  std::atomic<long> finished{0};  // inputs done (read or refused or found)
  std::atomic<long> read{0};
  std::atomic<long> refused{0};
  std::atomic<long> exceptions{0};
  std::atomic<long> rawMessages{0};
  std::atomic<long> unnamedFiles{0};
};

long nowMs() {
  return std::chrono::duration_cast<std::chrono::milliseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

// ---- mutations ---------------------------------------------------------------------------

const std::vector<std::string> interestingTokens = {"{",
                                                    "}",
                                                    "(",
                                                    ")",
                                                    ";",
                                                    "\"",
                                                    "$",
                                                    "#",
                                                    "[",
                                                    "]",
                                                    "/*",
                                                    "//",
                                                    "\\",
                                                    "\n",
                                                    " ",
                                                    "\x1b",
                                                    "\x01",
                                                    std::string(1, '\0'),
                                                    "\xff",
                                                    "#include \"controlDict\"",
                                                    "#include \"missing\"",
                                                    "#includeIfPresent \"g\"",
                                                    "#include \"../constant/g\"",
                                                    "#calc \"1+1\"",
                                                    "#{",
                                                    "$../",
                                                    "${",
                                                    "$FoamFile",
                                                    "$/",
                                                    "\"(a|b)*\" 1;",
                                                    "\"[\" 1;",
                                                    "\"(a)\\1\" 1;",
                                                    "\"water.*\" { rho 1; }",
                                                    "10000000{(1 2)}",
                                                    "3(1 2)",
                                                    "2{0}",
                                                    "0()",
                                                    "(0 0 1)",
                                                    "((0 0) (1 1))",
                                                    "[0 1 -2 0 0 0 0]",
                                                    "[1 -1 -1 0 0]",
                                                    "nan",
                                                    "inf",
                                                    "-inf",
                                                    "1e308",
                                                    "-1e308",
                                                    "1e-300",
                                                    "1e999",
                                                    "0",
                                                    "-1",
                                                    "-0",
                                                    "2147483648",
                                                    "-2147483649",
                                                    "9223372036854775808",
                                                    "1e100",
                                                    "-1e100",
                                                    "0.5",
                                                    "yes",
                                                    "no",
                                                    "none",
                                                    "FoamFile",
                                                    "0x10",
                                                    "1.5e",
                                                    "+",
                                                    "-",
                                                    ".",
                                                    "..",
                                                    "e5",
                                                    "a/b"};

const std::vector<std::string> interestingNumbers = {"0",
                                                     "-0",
                                                     "1",
                                                     "-1",
                                                     "2",
                                                     "1e-300",
                                                     "-1e-300",
                                                     "1e-7",
                                                     "1e7",
                                                     "1e100",
                                                     "-1e100",
                                                     "1e154",
                                                     "1e308",
                                                     "-1e308",
                                                     "1e309",
                                                     "nan",
                                                     "inf",
                                                     "2147483647",
                                                     "2147483648",
                                                     "-2147483649",
                                                     "9223372036854775807",
                                                     "9223372036854775808",
                                                     "18446744073709551616",
                                                     "0.000000001",
                                                     "123456789012345678901234567890"};

class Mutator {
 public:
  Mutator(const std::vector<SeedFile>& seeds, std::mt19937_64& random)
      : seeds_(seeds), random_(random) {
    for (const SeedFile& seed : seeds) {
      for (const std::string& word : wordsOf(seed.text)) words_.push_back(word);
      std::istringstream lines(seed.text);
      for (std::string line; std::getline(lines, line);)
        if (const auto value = valueOf(line); value.second > value.first)
          values_.push_back(line.substr(value.first, value.second - value.first));
    }
  }

  std::string mutate(std::string text) {
    const int count =
        1 + static_cast<int>(pick(4)) + (pick(8) == 0 ? static_cast<int>(pick(12)) : 0);
    for (int k = 0; k < count; ++k) mutateOnce(text);
    return text;
  }

 private:
  std::size_t pick(std::size_t n) {
    return n == 0 ? 0 : std::uniform_int_distribution<std::size_t>(0, n - 1)(random_);
  }
  std::size_t position(const std::string& text) { return pick(text.size() + 1); }
  template <class T>
  const T& oneOf(const std::vector<T>& list) {
    return list[pick(list.size())];
  }

  static bool isWordCharacter(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '-' ||
           c == '+';
  }
  static std::vector<std::string> wordsOf(const std::string& text) {
    std::vector<std::string> words;
    std::string word;
    for (const char c : text + " ") {
      if (isWordCharacter(c)) {
        word += c;
      } else if (!word.empty()) {
        words.push_back(word);
        word.clear();
      }
    }
    return words;
  }

  // [begin, end) of the token (run of word characters) around a random position.
  std::pair<std::size_t, std::size_t> tokenAt(const std::string& text, bool number) {
    for (int attempt = 0; attempt < 20 && !text.empty(); ++attempt) {
      std::size_t at = pick(text.size());
      if (!isWordCharacter(text[at])) continue;
      std::size_t begin = at, end = at;
      while (begin > 0 && isWordCharacter(text[begin - 1])) --begin;
      while (end < text.size() && isWordCharacter(text[end])) ++end;
      const bool isNumber = std::isdigit(static_cast<unsigned char>(text[begin])) ||
                            (text[begin] == '-' && begin + 1 < end);
      if (isNumber == number) return {begin, end};
    }
    return {0, 0};
  }

  // [begin, end) of the value of a one-line `key value;` entry, or an empty range.
  static std::pair<std::size_t, std::size_t> valueOf(const std::string& line) {
    const std::size_t key = line.find_first_not_of(" \t");
    if (key == std::string::npos || !std::isalpha(static_cast<unsigned char>(line[key])))
      return {0, 0};
    const std::size_t space = line.find_first_of(" \t", key);
    const std::size_t end = line.find(';', key);
    if (space == std::string::npos || end == std::string::npos || end < space) return {0, 0};
    const std::size_t begin = line.find_first_not_of(" \t", space);
    return begin < end ? std::pair{begin, end} : std::pair<std::size_t, std::size_t>{0, 0};
  }

  // A line (with its newline) of `text`, from a random position.
  std::string lineOf(const std::string& text) {
    if (text.empty()) return "";
    std::size_t at = pick(text.size());
    std::size_t begin = text.rfind('\n', at);
    begin = begin == std::string::npos ? 0 : begin + 1;
    std::size_t end = text.find('\n', at);
    end = end == std::string::npos ? text.size() : end + 1;
    return text.substr(begin, end - begin);
  }

  void mutateOnce(std::string& text) {
    switch (pick(14)) {
      case 0:  // a byte changed to any byte
        if (!text.empty()) text[pick(text.size())] = static_cast<char>(pick(256));
        break;
      case 1:
      case 2:
        text.insert(position(text), oneOf(interestingTokens));
        break;
      case 3: {  // a number replaced
        const auto [begin, end] = tokenAt(text, true);
        if (end > begin) text.replace(begin, end - begin, oneOf(interestingNumbers));
        break;
      }
      case 4: {  // a word replaced by another word of the corpus
        const auto [begin, end] = tokenAt(text, false);
        if (end > begin && !words_.empty()) text.replace(begin, end - begin, oneOf(words_));
        break;
      }
      case 5: {  // a range deleted
        const std::size_t at = position(text);
        text.erase(at, 1 + pick(pick(2) ? 8 : 200));
        break;
      }
      case 6: {  // a range copied elsewhere
        const std::size_t at = position(text);
        const std::string chunk = text.substr(at, 1 + pick(64));
        text.insert(position(text), chunk);
        break;
      }
      case 7: {  // a short piece repeated many times: nesting, length and size attacks
        static const std::vector<std::string> pieces = {"{", "(",  "a { ", "( ", "1{",     "[",
                                                        "x", "\"", "$a",   "0 ", "(1 2) ", "a 1; "};
        const std::string& piece = oneOf(pieces);
        const std::size_t times = 1 + pick(pick(2) ? 50 : 20000);
        std::string repeated;
        for (std::size_t k = 0; k < times; ++k) repeated += piece;
        text.insert(position(text), repeated);
        break;
      }
      case 8:  // a line of another dictionary
        text.insert(position(text), lineOf(oneOf(seeds_).text));
        break;
      case 9:  // the rest cut off
        text.resize(position(text));
        break;
      case 12: {  // the value of an entry replaced by the value of another: wrong types
        if (text.empty() || values_.empty()) break;
        const std::size_t at = pick(text.size());
        std::size_t begin = text.rfind('\n', at);
        begin = begin == std::string::npos ? 0 : begin + 1;
        const std::size_t end = std::min(text.find('\n', at), text.size());
        const auto value = valueOf(text.substr(begin, end - begin));
        if (value.second > value.first)
          text.replace(begin + value.first, value.second - value.first, oneOf(values_));
        break;
      }
      case 13:  // a macro naming a word of the corpus
        if (!words_.empty())
          text.insert(position(text), (pick(2) ? " $" : " $../") + oneOf(words_));
        break;
      case 10: {  // a line duplicated: later keys replace and merge
        const std::string line = lineOf(text);
        text.insert(position(text), line);
        break;
      }
      default: {  // a line deleted
        const std::string line = lineOf(text);
        if (const std::size_t at = text.find(line); at != std::string::npos && !line.empty())
          text.erase(at, line.size());
        break;
      }
    }
  }

  const std::vector<SeedFile>& seeds_;
  std::mt19937_64& random_;
  std::vector<std::string> words_;
  std::vector<std::string> values_;  // of the corpus' one-line entries
};

// ---- the readers -------------------------------------------------------------------------

// Reads `text` as the dictionary `seed` is, with the reader of that file.
void readAs(const SeedFile& seed, const std::string& text, const Options& options) {
  const Dictionary dict = Dictionary::fromString(text, seed.scratchPath.string());
  const std::string file = seed.scratchPath.filename().string();
  if (file == "controlDict") {
    const ControlDict control = ControlDict::read(dict);
    FunctionContext context;
    context.caseDir = seed.scratchPath.parent_path().parent_path();
    context.startTimeName = "0";
    context.materialNames = seed.materialNames;
    makeFunctionObjects(control.functions, context);  // built, never flushed: writes nothing
  } else if (file == "pfemSolution") {
    PfemSolutionControls::read(dict);
    StepSettings::read(dict);
  } else if (file == "transportProperties") {
    TransportProperties::read(dict);
  } else if (file == "g") {
    readGravity(dict);
  } else if (file == "groundMotion") {  // in the corpus once a tutorial shakes
    GroundMotion::read(dict);
  } else if (file == "blockPfemMeshDict") {
    const Scene scene = Scene::read(dict, seed.materialNames);
    scene.checkArrangement();
    if (options.place) {
      CaseState state;
      placeNodes(scene, seed.materialNames, state);
    }
  }
}

bool hasRawControlCharacter(const std::string& message) {
  return std::any_of(message.begin(), message.end(), [](char c) {
    const auto code = static_cast<unsigned char>(c);
    return (code < 0x20 && c != '\n' && c != '\t') || code == 0x7f;
  });
}

// ---- the run -----------------------------------------------------------------------------

struct Input {
  const SeedFile* seed;
  std::string text;
};

Input makeInput(const std::vector<SeedFile>& seeds, std::uint64_t seed, long index) {
  std::seed_seq sequence{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                         static_cast<std::uint32_t>(index),
                         static_cast<std::uint32_t>(static_cast<std::uint64_t>(index) >> 32)};
  std::mt19937_64 random(sequence);
  const SeedFile& file =
      seeds[std::uniform_int_distribution<std::size_t>(0, seeds.size() - 1)(random)];
  Mutator mutator(seeds, random);
  return {&file, mutator.mutate(file.text)};
}

void saveFinding(const Options& options, const std::string& kind, long index, const Input& input,
                 const std::string& what) {
  fs::create_directories(options.findings);
  const std::string stem = kind + "-" + std::to_string(index);
  std::ofstream(options.findings / (stem + ".input"), std::ios::binary) << input.text;
  std::ofstream(options.findings / (stem + ".txt"))
      << "seed " << options.seed << " input " << index << " (--replay " << index << ")\n"
      << "read as " << input.seed->name << "\n"
      << kind << ": " << what << "\n";
  std::cout << "finding " << stem << " (" << input.seed->name << "): " << what.substr(0, 300)
            << std::endl;
}

// Runs one input; returns false for a finding (saved).
bool runInput(const std::vector<SeedFile>& seeds, const Options& options, long index,
              Progress& progress) {
  const Input input = makeInput(seeds, options.seed, index);
  try {
    readAs(*input.seed, input.text, options);
    ++progress.read;
    return true;
  } catch (const InputError& error) {
    if (options.verbose) std::cout << index << ": " << error.what() << "\n";
    if (hasRawControlCharacter(error.what())) {
      ++progress.rawMessages;
      saveFinding(options, "rawMessage", index, input, error.what());
      return false;
    }
    // The user must be told which file to change (an include names its own file).
    const std::string what = error.what();
    if (what.find(input.seed->scratchPath.parent_path().parent_path().string()) ==
        std::string::npos) {
      ++progress.unnamedFiles;
      saveFinding(options, "unnamedFile", index, input, what);
      return false;
    }
    ++progress.refused;
    return true;
  } catch (const std::exception& error) {
    ++progress.exceptions;
    saveFinding(options, "exception", index, input,
                std::string(typeid(error).name()) + ": " + error.what());
  } catch (...) {
    ++progress.exceptions;
    saveFinding(options, "exception", index, input, "an exception of unknown type");
  }
  return false;
}

std::vector<SeedFile> loadCorpus(const Options& options, const fs::path& scratch) {
  std::vector<SeedFile> seeds;
  std::vector<fs::path> tutorials;
  for (const auto& entry : fs::directory_iterator(options.corpus))
    if (fs::is_directory(entry.path() / "system")) tutorials.push_back(entry.path());
  std::sort(tutorials.begin(), tutorials.end());
  for (const fs::path& tutorial : tutorials) {
    std::vector<std::string> materials;
    try {
      materials =
          TransportProperties::read(Dictionary::fromFile(tutorial / "constant/transportProperties"))
              .names();
    } catch (const InputError&) {
    }
    for (const char* part : {"system", "constant"}) {
      std::vector<fs::path> files;
      for (const auto& entry : fs::directory_iterator(tutorial / part))
        if (entry.is_regular_file()) files.push_back(entry.path());
      std::sort(files.begin(), files.end());
      for (const fs::path& file : files) {
        SeedFile seed;
        seed.name = tutorial.filename().string() + "/" + part + "/" + file.filename().string();
        seed.scratchPath = scratch / seed.name;
        std::ifstream in(file, std::ios::binary);
        std::ostringstream text;
        text << in.rdbuf();
        seed.text = text.str();
        seed.materialNames = materials;
        fs::create_directories(seed.scratchPath.parent_path());
        std::ofstream(seed.scratchPath, std::ios::binary) << seed.text;
        seeds.push_back(std::move(seed));
      }
    }
  }
  if (seeds.empty()) throw std::runtime_error("no dictionaries under " + options.corpus.string());
  return seeds;
}

// The child: inputs [first, last) until the deadline; exits 0 when done.
[[noreturn]] void runChild(const std::vector<SeedFile>& seeds, const Options& options, long first,
                           long last, long deadlineMs, Progress& progress) {
#ifndef __SANITIZE_ADDRESS__  // AddressSanitizer reserves far more address space
  const rlim_t bytes = static_cast<rlim_t>(options.memoryMb) << 20;
  const rlimit limit{bytes, bytes};
  setrlimit(RLIMIT_AS, &limit);
#endif
  for (long index = first; index < last && (deadlineMs == 0 || nowMs() < deadlineMs); ++index) {
    progress.started = nowMs();
    progress.current = index;
    runInput(seeds, options, index, progress);
    ++progress.finished;
  }
  std::cout.flush();
  std::_Exit(0);
}

void usage() {
  std::cout << "usage: dictionaryFuzzer [--seed N] [--inputs N] [--minutes M] [--timeout S]\n"
               "                        [--corpus DIR] [--findings DIR] [--memory-mb N]\n"
               "                        [--place] [--replay K] [--verbose]\n"
               "  --inputs 0 runs until --minutes run out; exit status 1 if anything was found\n";
}

Options parseOptions(int argc, char** argv) {
  Options options;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::runtime_error(arg + " needs a value");
      return argv[++i];
    };
    if (arg == "--seed")
      options.seed = std::stoull(value());
    else if (arg == "--inputs")
      options.inputs = std::stol(value());
    else if (arg == "--minutes")
      options.minutes = std::stod(value());
    else if (arg == "--timeout")
      options.timeout = std::stod(value());
    else if (arg == "--corpus")
      options.corpus = value();
    else if (arg == "--findings")
      options.findings = value();
    else if (arg == "--memory-mb")
      options.memoryMb = std::stol(value());
    else if (arg == "--replay")
      options.replay = std::stol(value());
    else if (arg == "--place")
      options.place = true;
    else if (arg == "--verbose")
      options.verbose = true;
    else if (arg == "--help" || arg == "-help")
      usage(), std::exit(0);
    else
      throw std::runtime_error("unknown option " + arg);
  }
  if (options.inputs == 0 && options.minutes <= 0)
    throw std::runtime_error("--inputs 0 needs --minutes");
  return options;
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  try {
    options = parseOptions(argc, argv);
  } catch (const std::exception& error) {
    std::cerr << "dictionaryFuzzer: " << error.what() << "\n";
    usage();
    return 2;
  }
  const fs::path scratch = fs::temp_directory_path() / ("pfemFuzz-" + std::to_string(::getpid()));
  const std::vector<SeedFile> seeds = loadCorpus(options, scratch);

  void* shared =
      mmap(nullptr, sizeof(Progress), PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
  if (shared == MAP_FAILED) return 2;
  Progress& progress = *new (shared) Progress;

  if (options.replay >= 0) {  // in this process, for a debugger
    const Input input = makeInput(seeds, options.seed, options.replay);
    std::cout << "input " << options.replay << " read as " << input.seed->name << ":\n"
              << input.text.substr(0, 4000) << (input.text.size() > 4000 ? "\n[...]\n" : "\n")
              << std::flush;
    options.verbose = true;
    const bool clean = runInput(seeds, options, options.replay, progress);
    fs::remove_all(scratch);
    return clean ? 0 : 1;
  }

  const long startMs = nowMs();
  const long deadlineMs =
      options.minutes > 0 ? startMs + static_cast<long>(options.minutes * 60000) : 0;
  const long last = options.inputs > 0 ? options.inputs : std::numeric_limits<long>::max();
  const long timeoutMs = static_cast<long>(options.timeout * 1000);
  long next = 0, crashes = 0, hangs = 0;
  std::cout << "dictionaryFuzzer: " << seeds.size() << " dictionaries from " << options.corpus
            << ", seed " << options.seed << std::endl;
  while (next < last && (deadlineMs == 0 || nowMs() < deadlineMs)) {
    progress.current = -1;
    std::cout.flush();
    const pid_t child = fork();
    if (child == 0) runChild(seeds, options, next, last, deadlineMs, progress);
    int status = 0;
    bool hung = false;
    while (waitpid(child, &status, WNOHANG) == 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      if (progress.current >= 0 && nowMs() - progress.started > timeoutMs) {
        kill(child, SIGKILL);
        waitpid(child, &status, 0);
        hung = true;
        break;
      }
    }
    if (!hung && WIFEXITED(status) && WEXITSTATUS(status) == 0) break;  // all done
    const long index = progress.current;
    if (index < 0) {
      std::cerr << "dictionaryFuzzer: the child failed before its first input\n";
      return 2;
    }
    const Input input = makeInput(seeds, options.seed, index);
    if (hung) {
      ++hangs;
      saveFinding(options, "hang", index, input,
                  "still running after " + std::to_string(options.timeout) + " s");
    } else {
      ++crashes;
      saveFinding(options, "crash", index, input,
                  WIFSIGNALED(status)
                      ? "killed by signal " + std::to_string(WTERMSIG(status))
                      : "exited with status " + std::to_string(WEXITSTATUS(status)));
    }
    progress.finished = progress.finished + 1;
    next = index + 1;
  }
  // The readers write nothing: the scratch case must hold only the corpus copies.
  long writtenFiles = -static_cast<long>(seeds.size());
  for (const auto& entry : fs::recursive_directory_iterator(scratch))
    if (!entry.is_directory()) ++writtenFiles;
  if (writtenFiles != 0)
    std::cout << "finding: " << writtenFiles << " files appeared in the scratch case " << scratch
              << std::endl;
  fs::remove_all(scratch);

  const long findings = crashes + hangs + progress.exceptions + progress.rawMessages +
                        progress.unnamedFiles + (writtenFiles != 0);
  std::cout << "inputs " << progress.finished << " in " << (nowMs() - startMs) / 1000.0
            << " s: read " << progress.read << ", refused (InputError) " << progress.refused
            << "; findings " << findings << " (crashes " << crashes << ", hangs " << hangs
            << ", other exceptions " << progress.exceptions << ", raw control characters "
            << progress.rawMessages << ", errors naming no file " << progress.unnamedFiles << ")"
            << std::endl;
  return findings == 0 ? 0 : 1;
}
