#include "io/Arguments.hpp"

#include <algorithm>
#include <boost/program_options.hpp>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <stdexcept>

#include "core/InputError.hpp"

namespace pfem {

namespace program_options = boost::program_options;

Arguments::Arguments(std::string application, std::string synopsis)
    : application_(std::move(application)), synopsis_(std::move(synopsis)) {
  specs_.push_back({"case", "dir", "the case folder (default: the current folder)", true});
}

void Arguments::addFlag(const std::string& name, const std::string& help) {
  if (name == "help" || name == "version" ||
      std::any_of(specs_.begin(), specs_.end(), [&](const Spec& s) { return s.name == name; }))
    throw std::logic_error("Arguments: option '-" + name + "' is defined twice");
  specs_.push_back({name, "", help, false});
}

void Arguments::addOption(const std::string& name, const std::string& valueName,
                          const std::string& help) {
  addFlag(name, help);
  specs_.back().valueName = valueName;
  specs_.back().takesValue = true;
}

void Arguments::addRepeatableOption(const std::string& name, const std::string& valueName,
                                    const std::string& help) {
  addOption(name, valueName, help);
  specs_.back().repeatable = true;
}

void Arguments::parse(int argc, char** argv) {
  std::vector<Spec> shown = specs_;
  shown.push_back({"help", "", "print this help and exit", false});
  shown.push_back({"version", "", "print the version and exit", false});

  std::string usage = "Usage: " + application_ + " [OPTIONS]\n" + synopsis_ + "\n\nOptions:\n";
  std::size_t width = 0;
  for (const Spec& spec : shown)
    width = std::max(width, spec.name.size() + (spec.takesValue ? spec.valueName.size() + 3 : 0));
  for (const Spec& spec : shown) {
    std::string name = "-" + spec.name + (spec.takesValue ? " <" + spec.valueName + ">" : "");
    name.resize(width + 3, ' ');
    usage += "  " + name + spec.help + "\n";
  }
  usage += "(Options take one dash, as in OpenFOAM, or two.)\n";

  program_options::options_description description;
  for (const Spec& spec : shown) {
    if (spec.repeatable)
      description.add_options()(spec.name.c_str(),
                                program_options::value<std::vector<std::string>>()->composing(),
                                spec.help.c_str());
    else if (spec.takesValue)
      description.add_options()(spec.name.c_str(), program_options::value<std::string>(),
                                spec.help.c_str());
    else
      description.add_options()(spec.name.c_str(), spec.help.c_str());
  }
  program_options::variables_map values;
  try {
    // OpenFOAM spells long options with one dash (-case); allow_long_disguise takes those,
    // and no short options are defined, so "-case" can never be read as "-c ase".
    namespace style = program_options::command_line_style;
    const program_options::parsed_options parsedOptions =
        program_options::command_line_parser(argc, argv)
            .options(description)
            .style(style::allow_long | style::allow_long_disguise | style::long_allow_next |
                   style::long_allow_adjacent)
            .run();
    // Without short options a mistyped "-cas" comes back as a positional word; no
    // application takes positional arguments, so both are errors.
    for (const program_options::option& given : parsedOptions.options) {
      if (given.position_key < 0) continue;
      const std::string word = given.original_tokens.empty() ? "" : given.original_tokens.front();
      throw std::invalid_argument(!word.empty() && word.front() == '-'
                                      ? "unrecognised option '" + word + "'"
                                      : "unexpected argument '" + word + "'");
    }
    program_options::store(parsedOptions, values);
    program_options::notify(values);
    if (values.count("case") && values["case"].as<std::string>().empty())
      throw std::invalid_argument("the option '-case' needs a folder, found an empty string");
  } catch (const std::exception& error) {
    std::cerr << application_ << ": " << error.what() << "\n\n" << usage;
    std::exit(1);
  }
  if (values.count("help")) {
    std::cout << usage;
    std::exit(0);
  }
  if (values.count("version")) {
    std::cout << application_ << " pfemFoam " << PFEM_VERSION << "\n";
    std::exit(0);
  }
  given_.clear();
  for (const Spec& spec : specs_) {
    if (!values.count(spec.name)) continue;
    if (spec.repeatable)
      for (const std::string& value : values[spec.name].as<std::vector<std::string>>())
        given_.emplace_back(spec.name, value);
    else
      given_.emplace_back(spec.name, spec.takesValue ? values[spec.name].as<std::string>() : "");
  }
  caseDir_ = values.count("case") ? std::filesystem::path(values["case"].as<std::string>())
                                  : std::filesystem::path(".");
}

bool Arguments::flag(const std::string& name) const { return has(name); }

bool Arguments::has(const std::string& option) const {
  return std::any_of(given_.begin(), given_.end(),
                     [&](const auto& given) { return given.first == option; });
}

std::string Arguments::option(const std::string& option) const {
  for (const auto& [name, value] : given_)
    if (name == option) return value;
  return "";
}

std::vector<std::string> Arguments::options(const std::string& option) const {
  std::vector<std::string> values;
  for (const auto& [name, value] : given_)
    if (name == option) values.push_back(value);
  return values;
}

int runApplication(const std::string& application, const std::function<int()>& body) {
  // Line by line, also into a file: the log of a killed run ends where the run did.
  std::setvbuf(stdout, nullptr, _IOLBF, BUFSIZ);
  try {
    return body();
  } catch (const InputError& error) {
    std::cout.flush();
    std::cerr << application << ": " << error.what() << std::endl;
  } catch (const std::exception& error) {
    std::cout.flush();
    std::cerr << application << ": " << error.what() << std::endl;
  }
  return 1;
}

}  // namespace pfem
