#include "diagrams/sqlite_file.h"

#include <fcntl.h>
#include <sqlite3.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace blocksim {

SqliteStatement::SqliteStatement(sqlite3* db, const std::string& sql, const std::string& path)
    : db_(db), path_(path) {
  if (sqlite3_prepare_v2(db, sql.c_str(), -1, &stmt_, nullptr) != SQLITE_OK) Fail("prepare");
}
SqliteStatement::~SqliteStatement() { sqlite3_finalize(stmt_); }

void SqliteStatement::Bind(int i, const std::string& text) {
  Check(sqlite3_bind_text(stmt_, i, text.c_str(), -1, SQLITE_TRANSIENT));
}
void SqliteStatement::Bind(int i, std::int64_t v) { Check(sqlite3_bind_int64(stmt_, i, v)); }
void SqliteStatement::Bind(int i, double v) {
  Check(std::isnan(v) ? sqlite3_bind_null(stmt_, i) : sqlite3_bind_double(stmt_, i, v));
}
bool SqliteStatement::Step() {
  const int rc = sqlite3_step(stmt_);
  if (rc == SQLITE_ROW) return true;
  if (rc != SQLITE_DONE) Fail("step");
  return false;
}
std::string SqliteStatement::Text(int c) const {
  const unsigned char* t = sqlite3_column_text(stmt_, c);
  return t ? reinterpret_cast<const char*>(t) : "";
}
std::int64_t SqliteStatement::Int(int c) const { return sqlite3_column_int64(stmt_, c); }
double SqliteStatement::Real(int c) const {
  return sqlite3_column_type(stmt_, c) == SQLITE_NULL ? NAN : sqlite3_column_double(stmt_, c);
}
void SqliteStatement::Check(int rc) {
  if (rc != SQLITE_OK) Fail("bind");
}
void SqliteStatement::Fail(const char* what) const {
  throw std::runtime_error("database '" + path_ + "': " + what + ": " + sqlite3_errmsg(db_));
}

std::string QuotedName(const std::string& name) { return "\"" + name + "\""; }

std::string JoinList(const std::vector<std::string>& names) {
  std::string text;
  for (const auto& n : names) text += (text.empty() ? "" : ", ") + n;
  return text;
}

namespace {

// The process that holds a flock on the file open as `fd`, read from /proc/locks (Linux), with
// its command line: "process 1234 (robustness_study s.yaml)", or "another process".
std::string LockHolder(int fd) {
  struct stat st {};
  if (fstat(fd, &st) != 0) return "another process";
  std::ifstream locks("/proc/locks");
  std::string line;
  const std::string inode = ":" + std::to_string(st.st_ino);
  while (std::getline(locks, line)) {
    // "1: FLOCK  ADVISORY  WRITE 1234 fd:01:567 0 EOF"
    std::istringstream fields(line);
    std::string number, kind, advisory, mode, pid, device;
    if (!(fields >> number >> kind >> advisory >> mode >> pid >> device) || kind != "FLOCK")
      continue;
    if (device.size() < inode.size() ||
        device.compare(device.size() - inode.size(), inode.size(), inode) != 0)
      continue;
    std::ifstream cmdline("/proc/" + pid + "/cmdline");
    std::string arg, command;
    while (std::getline(cmdline, arg, '\0')) command += (command.empty() ? "" : " ") + arg;
    return "process " + pid + (command.empty() ? "" : " (" + command + ")");
  }
  return "another process";
}

}  // namespace

// A flock, which SQLite's own (fcntl) locks leave alone, on a descriptor of our own kept open
// until the database is closed; then the file itself.
SqliteFile::SqliteFile(const std::string& path, const std::string& in_use_hint) : path_(path) {
  lock_fd_ = open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (lock_fd_ < 0)
    throw std::runtime_error("cannot open database '" + path_ + "': " + std::strerror(errno));
  if (flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
    const std::string holder = errno == EWOULDBLOCK ? LockHolder(lock_fd_) : std::strerror(errno);
    close(lock_fd_);
    throw std::runtime_error("database '" + path_ + "' is in use by " + holder + ": " +
                             in_use_hint);
  }
  if (sqlite3_open_v2(path_.c_str(), &db_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr) !=
      SQLITE_OK) {
    const std::string why = db_ ? sqlite3_errmsg(db_) : "out of memory";
    Close();  // a constructor that throws runs no destructor
    throw std::runtime_error("cannot open database '" + path_ + "': " + why);
  }
  sqlite3_busy_timeout(db_, 10000);
}

SqliteFile::~SqliteFile() { Close(); }

void SqliteFile::Close() {
  sqlite3_close(db_);
  db_ = nullptr;
  if (lock_fd_ >= 0) close(lock_fd_);  // after SQLite's: closing it releases the flock
  lock_fd_ = -1;
}

void SqliteFile::Exec(const std::string& sql) const {
  char* error = nullptr;
  if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &error) != SQLITE_OK) {
    const std::string why = error ? error : sqlite3_errmsg(db_);
    sqlite3_free(error);
    throw std::runtime_error("database '" + path_ + "': " + why);
  }
}

std::vector<std::string> SqliteFile::Tables() const {
  std::vector<std::string> tables;
  SqliteStatement read(db_, "SELECT name FROM sqlite_schema WHERE type = 'table' ORDER BY name",
                       path_);
  while (read.Step()) tables.push_back(read.Text(0));
  return tables;
}

std::vector<std::string> SqliteFile::ColumnsOf(const std::string& table) const {
  std::vector<std::string> names;
  SqliteStatement info(db_, "SELECT name FROM pragma_table_info(" + QuotedName(table) + ")", path_);
  while (info.Step()) names.push_back(info.Text(0));
  return names;
}

std::vector<std::string> SqliteFile::CheckTables(
    const std::function<void(const std::vector<std::string>&)>& check) const {
  Exec("BEGIN");
  const std::vector<std::string> tables = Tables();
  check(tables);
  Exec("COMMIT");
  Exec("PRAGMA journal_mode=WAL; PRAGMA synchronous=NORMAL;");
  return tables;
}

std::string SqliteFile::SettingsDifferences(const std::string& table, const Settings& settings,
                                            const std::string& what) const {
  std::map<std::string, std::string> stored;
  SqliteStatement read(db_, "SELECT key, value FROM " + QuotedName(table), path_);
  while (read.Step()) stored[read.Text(0)] = read.Text(1);
  std::string differences;
  for (const auto& [key, value] : settings) {
    const auto found = stored.find(key);
    const std::string theirs = found == stored.end() ? "(none)" : found->second;
    if (theirs != value)
      differences += "\n  " + key + ": database '" + theirs + "', " + what + " '" + value + "'";
  }
  return differences;
}

void SqliteFile::CreateSettings(const std::string& table, const Settings& settings) const {
  Exec("CREATE TABLE " + QuotedName(table) + " (key TEXT PRIMARY KEY, value TEXT NOT NULL)");
  for (const auto& [key, value] : settings) {
    SqliteStatement insert(db_, "INSERT INTO " + QuotedName(table) + " (key, value) VALUES (?, ?)",
                           path_);
    insert.Bind(1, key);
    insert.Bind(2, value);
    insert.Step();
  }
}

}  // namespace blocksim
