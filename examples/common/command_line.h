#pragma once
// The one command-line front end of every program: CLI11 parses, and the outcome is the same
// everywhere — --help prints the options and exits 0; a bad argument prints one line naming it
// on stderr and exits 2, before anything is written.
#include <CLI/CLI.hpp>
#include <iostream>
#include <optional>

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

}  // namespace blocksim
