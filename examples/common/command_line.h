#pragma once
// The one command-line front end of every program, compiled once (command_line.cc is the only
// file that sees CLI11, whose templates otherwise cost every program seconds of compile time).
// The outcome is the same everywhere — --help prints the options and exits 0; a bad argument
// prints one line naming it on stderr and exits 2, before anything is written.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace CLI {
class App;
class Option;
}  // namespace CLI

namespace blocksim {

/// Checks of an option's text, run before it is converted; each names what it got.
namespace cli {

enum Rule {
  kFinite,    ///< a finite number
  kPositive,  ///< a finite number > 0
  kUnsigned,  ///< a whole number >= 0 without a sign (a plain conversion reads "-1" as 2^64 - 1)
};

/// "" when `text` is one finite number in C notation, else why not ("abc", "nan", "1e999").
std::string NotFinite(const std::string& text, double* value = nullptr);

/// "" when `text` passes `rule`, else why not.
std::string Violation(Rule rule, const std::string& text);

}  // namespace cli

class CommandLine {
 public:
  /// One option or positional argument, as declared; its setters chain.
  class Argument {
   public:
    Argument& ShowDefault();  ///< --help shows the value it starts with
    Argument& Check(cli::Rule rule);
    Argument& Required();
    Argument& List(char delimiter);  ///< a list option: "1,2,3" with ','
    Argument& Count(int n);          ///< exactly n values

   private:
    friend class CommandLine;
    explicit Argument(CLI::Option* option) : option_(option) {}
    CLI::Option* option_;
  };

  explicit CommandLine(const std::string& description);
  ~CommandLine();
  CommandLine(const CommandLine&) = delete;
  CommandLine& operator=(const CommandLine&) = delete;

  /// An option ("--name") or a positional argument ("name") read into `value`.
  Argument& Add(const std::string& name, std::string& value, const std::string& help);
  Argument& Add(const std::string& name, double& value, const std::string& help);
  Argument& Add(const std::string& name, int& value, const std::string& help);
  Argument& Add(const std::string& name, std::int64_t& value, const std::string& help);
  Argument& Add(const std::string& name, std::uint64_t& value, const std::string& help);
  Argument& Add(const std::string& name, std::vector<double>& value, const std::string& help);
  Argument& Add(const std::string& name, std::vector<std::string>& value, const std::string& help);
  /// A flag: `value` becomes true when it is given.
  Argument& AddFlag(const std::string& name, bool& value, const std::string& help);

  /// Whether `name` was given on the command line.
  bool Given(const std::string& name) const;

  /// Parses argv. Returns std::nullopt when the program should go on, otherwise the exit code
  /// to return from main (0 after --help, 2 after a bad argument).
  std::optional<int> Parse(int argc, char** argv);

 private:
  Argument& Keep(CLI::Option* option);

  std::unique_ptr<CLI::App> app_;
  std::vector<std::unique_ptr<Argument>> arguments_;
};

}  // namespace blocksim
