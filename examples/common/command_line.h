#pragma once
// The one command-line front end of every program: CLI11 parses, and the outcome is the same
// everywhere — --help prints the options and exits 0; a bad argument prints one line naming it
// on stderr and exits 2, before anything is written.
#include <CLI/CLI.hpp>
#include <charconv>
#include <cmath>
#include <iostream>
#include <optional>
#include <string>

namespace blocksim {

/// Parses argv into `app`. Returns std::nullopt when the program should go on, otherwise the
/// exit code to return from main (0 after --help, 2 after a bad argument).
inline std::optional<int> ParseCommandLine(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
    return std::nullopt;
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help: CLI11 prints it
    std::cerr << "error: " << e.what() << " (--help lists the options)\n";
    return 2;
  }
}

/// Checks of an option's text, run before CLI11 converts it; each names what it got.
namespace cli {

/// "" when `text` is one finite number in C notation, else why not ("abc", "nan", "1e999").
inline std::string NotFinite(const std::string& text, double* value = nullptr) {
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

/// A finite number.
inline const CLI::Validator kFinite([](std::string& text) { return NotFinite(text); }, "NUMBER");

/// A finite number > 0.
inline const CLI::Validator kPositive(
    [](std::string& text) {
      double v = 0;
      if (std::string why = NotFinite(text, &v); !why.empty()) return why;
      return v > 0 ? std::string() : "'" + text + "' must be > 0";
    },
    "POSITIVE");

/// A whole number >= 0 without a sign: CLI11 alone would read "-1" as 2^64 - 1.
inline const CLI::Validator kUnsigned(
    [](std::string& text) {
      const bool digits =
          !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
      return digits ? std::string() : "'" + text + "' must be a whole number >= 0";
    },
    "UNSIGNED");

}  // namespace cli

}  // namespace blocksim
