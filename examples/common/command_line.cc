#include "examples/common/command_line.h"

#include <CLI/CLI.hpp>
#include <charconv>
#include <cmath>
#include <iostream>

namespace blocksim {
namespace cli {

std::string NotFinite(const std::string& text, double* value) {
  double v = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (error == std::errc::result_out_of_range)
    return "'" + text + "' is out of the range of doubles";
  if (error != std::errc() || end != text.data() + text.size())
    return "'" + text + "' is not a number";
  if (!std::isfinite(v)) return "'" + text + "' is not a finite number";
  if (value != nullptr) *value = v;
  return "";
}

std::string Violation(Rule rule, const std::string& text) {
  switch (rule) {
    case kFinite:
      return NotFinite(text);
    case kPositive: {
      double v = 0;
      if (std::string why = NotFinite(text, &v); !why.empty()) return why;
      return v > 0 ? std::string() : "'" + text + "' must be > 0";
    }
    case kUnsigned: {
      const bool digits =
          !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
      return digits ? std::string() : "'" + text + "' must be a whole number >= 0";
    }
  }
  return "unknown rule";
}

}  // namespace cli

CommandLine::Argument& CommandLine::Argument::ShowDefault() {
  option_->capture_default_str();
  return *this;
}

CommandLine::Argument& CommandLine::Argument::Check(cli::Rule rule) {
  static const char* const kNames[] = {"NUMBER", "POSITIVE", "UNSIGNED"};
  option_->check(CLI::Validator([rule](std::string& text) { return cli::Violation(rule, text); },
                                kNames[rule]));
  return *this;
}

CommandLine::Argument& CommandLine::Argument::Required() {
  option_->required();
  return *this;
}

CommandLine::Argument& CommandLine::Argument::List(char delimiter) {
  option_->delimiter(delimiter);
  return *this;
}

CommandLine::Argument& CommandLine::Argument::Count(int n) {
  option_->expected(n);
  return *this;
}

CommandLine::CommandLine(const std::string& description)
    : app_(std::make_unique<CLI::App>(description)) {}

CommandLine::~CommandLine() = default;

CommandLine::Argument& CommandLine::Keep(CLI::Option* option) {
  arguments_.push_back(std::unique_ptr<Argument>(new Argument(option)));
  return *arguments_.back();
}

CommandLine::Argument& CommandLine::Add(const std::string& name, std::string& value,
                                        const std::string& help) {
  return Keep(app_->add_option(name, value, help));
}
CommandLine::Argument& CommandLine::Add(const std::string& name, double& value,
                                        const std::string& help) {
  return Keep(app_->add_option(name, value, help));
}
CommandLine::Argument& CommandLine::Add(const std::string& name, int& value,
                                        const std::string& help) {
  return Keep(app_->add_option(name, value, help));
}
CommandLine::Argument& CommandLine::Add(const std::string& name, std::int64_t& value,
                                        const std::string& help) {
  return Keep(app_->add_option(name, value, help));
}
CommandLine::Argument& CommandLine::Add(const std::string& name, std::uint64_t& value,
                                        const std::string& help) {
  return Keep(app_->add_option(name, value, help));
}
CommandLine::Argument& CommandLine::Add(const std::string& name, std::vector<double>& value,
                                        const std::string& help) {
  return Keep(app_->add_option(name, value, help));
}
CommandLine::Argument& CommandLine::Add(const std::string& name, std::vector<std::string>& value,
                                        const std::string& help) {
  return Keep(app_->add_option(name, value, help));
}
CommandLine::Argument& CommandLine::AddFlag(const std::string& name, bool& value,
                                            const std::string& help) {
  return Keep(app_->add_flag(name, value, help));
}

bool CommandLine::Given(const std::string& name) const { return app_->count(name) > 0; }

std::optional<int> CommandLine::Parse(int argc, char** argv) {
  try {
    app_->parse(argc, argv);
    return std::nullopt;
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app_->exit(e);  // --help: CLI11 prints it
    std::cerr << "error: " << e.what() << " (--help lists the options)\n";
    return 2;
  }
}

}  // namespace blocksim
