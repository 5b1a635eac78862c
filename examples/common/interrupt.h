#pragma once
// Ctrl-C (SIGINT) or SIGTERM during a long program: one line — how much this run stored, where,
// and that the same command resumes — and exit 130. Each result is committed as it finishes,
// so stopping at once loses only the runs in flight; SQLite's journal keeps the file whole.
#include <cstdint>
#include <string>

namespace blocksim {

/// Installs the handlers for SIGINT and SIGTERM: "PROGRAM: interrupted after storing N UNIT
/// in WHERE; the same command resumes from there". Call once, after WHERE is open.
void ExitOnInterrupt(const std::string& program, const std::string& unit, const std::string& where);
/// One more result stored (from any thread; async-signal-safe to read).
void CountStored();

}  // namespace blocksim
