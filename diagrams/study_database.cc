#include "diagrams/study_database.h"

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

namespace {

// A prepared statement, finalized on scope exit.
class Statement {
 public:
  Statement(sqlite3* db, const std::string& sql, const std::string& path) : db_(db), path_(path) {
    if (sqlite3_prepare_v2(db, sql.c_str(), -1, &stmt_, nullptr) != SQLITE_OK) Fail("prepare");
  }
  ~Statement() { sqlite3_finalize(stmt_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  void Bind(int i, const std::string& text) {
    Check(sqlite3_bind_text(stmt_, i, text.c_str(), -1, SQLITE_TRANSIENT));
  }
  void Bind(int i, std::int64_t v) { Check(sqlite3_bind_int64(stmt_, i, v)); }
  void Bind(int i, double v) {  // NaN is stored as NULL (SQLite has no NaN)
    Check(std::isnan(v) ? sqlite3_bind_null(stmt_, i) : sqlite3_bind_double(stmt_, i, v));
  }
  bool Step() {
    const int rc = sqlite3_step(stmt_);
    if (rc == SQLITE_ROW) return true;
    if (rc != SQLITE_DONE) Fail("step");
    return false;
  }
  std::string Text(int c) const {
    const unsigned char* t = sqlite3_column_text(stmt_, c);
    return t ? reinterpret_cast<const char*>(t) : "";
  }
  std::int64_t Int(int c) const { return sqlite3_column_int64(stmt_, c); }
  double Real(int c) const {
    return sqlite3_column_type(stmt_, c) == SQLITE_NULL ? NAN : sqlite3_column_double(stmt_, c);
  }

 private:
  void Check(int rc) {
    if (rc != SQLITE_OK) Fail("bind");
  }
  [[noreturn]] void Fail(const char* what) const {
    throw std::runtime_error("database '" + path_ + "': " + what + ": " + sqlite3_errmsg(db_));
  }
  sqlite3* db_;
  std::string path_;
  sqlite3_stmt* stmt_ = nullptr;
};

std::string Quoted(const std::string& name) { return "\"" + name + "\""; }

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

StudyDatabase::StudyDatabase(const std::string& path, const Study& study) : path_(path) {
  try {
    Open(study);
  } catch (...) {
    Close();  // a constructor that throws runs no destructor
    throw;
  }
}

void StudyDatabase::Close() {
  sqlite3_close(db_);
  db_ = nullptr;
  if (lock_fd_ >= 0) close(lock_fd_);  // after SQLite's: closing it releases the flock
  lock_fd_ = -1;
}

namespace {
std::string List(const std::vector<std::string>& names) {
  std::string text;
  for (const auto& n : names) text += (text.empty() ? "" : ", ") + n;
  return text;
}
}  // namespace

void StudyDatabase::Open(const Study& study) {
  columns_ = study.uncertainty.ColumnNames(study.num_joints());
  for (const auto& name : study.OutcomeNames()) columns_.push_back(name);
  Lock();
  if (sqlite3_open_v2(path_.c_str(), &db_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr) !=
      SQLITE_OK) {
    const std::string why = db_ ? sqlite3_errmsg(db_) : "out of memory";
    throw std::runtime_error("cannot open database '" + path_ + "': " + why);
  }
  sqlite3_busy_timeout(db_, 10000);
  // Read only, before anything is written: a file that is not ours (not SQLite, or another
  // program's tables) is refused as it is, and so is another study's database.
  Exec("BEGIN");
  std::vector<std::string> tables;
  {
    Statement read(db_, "SELECT name FROM sqlite_schema WHERE type = 'table' ORDER BY name", path_);
    while (read.Step()) tables.push_back(read.Text(0));
  }
  if (!tables.empty()) CheckExisting(study, tables);
  Exec("COMMIT");
  // WAL: a commit is one append, and a killed writer leaves the last committed state.
  Exec("PRAGMA journal_mode=WAL; PRAGMA synchronous=NORMAL;");
  if (tables.empty()) CreateTables(study);
}

// A flock, which SQLite's own (fcntl) locks leave alone, on a descriptor of our own kept open
// until the database is closed.
void StudyDatabase::Lock() {
  lock_fd_ = open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (lock_fd_ < 0)
    throw std::runtime_error("cannot open database '" + path_ + "': " + std::strerror(errno));
  if (flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
    const std::string holder = errno == EWOULDBLOCK ? LockHolder(lock_fd_) : std::strerror(errno);
    throw std::runtime_error(
        "database '" + path_ + "' is in use by " + holder +
        ": one study at a time per database (wait for it, or use another --db)");
  }
}

void StudyDatabase::Exec(const std::string& sql) const {
  char* error = nullptr;
  if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &error) != SQLITE_OK) {
    const std::string why = error ? error : sqlite3_errmsg(db_);
    sqlite3_free(error);
    throw std::runtime_error("database '" + path_ + "': " + why);
  }
}

std::vector<std::string> StudyDatabase::ColumnsOf(const std::string& table) const {
  std::vector<std::string> names;
  Statement info(db_, "SELECT name FROM pragma_table_info(" + Quoted(table) + ")", path_);
  while (info.Step()) names.push_back(info.Text(0));
  return names;
}

void StudyDatabase::CheckExisting(const Study& study,
                                  const std::vector<std::string>& tables) const {
  const std::vector<std::string> study_columns = ColumnsOf("study");
  const std::vector<std::string> sample_columns = ColumnsOf("samples");
  if (tables != std::vector<std::string>{"samples", "study"} ||
      study_columns != std::vector<std::string>{"key", "value"} || sample_columns.size() < 5 ||
      sample_columns[0] != "cell" || sample_columns[1] != "sample_index") {
    throw std::runtime_error("'" + path_ + "' is not a blocksim study database (its tables: " +
                             List(tables) + "); it was left as it is: use another --db");
  }
  std::map<std::string, std::string> stored;
  {
    Statement read(db_, "SELECT key, value FROM study", path_);
    while (read.Step()) stored[read.Text(0)] = read.Text(1);
  }
  std::string differences;
  for (const auto& [key, value] : study.Identity()) {
    const auto found = stored.find(key);
    const std::string theirs = found == stored.end() ? "(none)" : found->second;
    if (theirs != value)
      differences += "\n  " + key + ": database '" + theirs + "', study '" + value + "'";
  }
  if (!differences.empty()) {
    throw std::runtime_error("database '" + path_ +
                             "' holds another study's samples; it differs in:" + differences +
                             "\n(use another --db, or remove the file)");
  }
  std::vector<std::string> expected = {"cell", "sample_index", "seed"};
  expected.insert(expected.end(), columns_.begin(), columns_.end());
  expected.insert(expected.end(), {"reason", "wall_s"});
  if (sample_columns != expected) {
    throw std::runtime_error("database '" + path_ + "': its samples table has the columns " +
                             List(sample_columns) + ", this study's are " + List(expected));
  }
}

// A new database: its tables and the study's settings, in one transaction.
void StudyDatabase::CreateTables(const Study& study) {
  std::string samples =
      "CREATE TABLE samples (cell TEXT NOT NULL, sample_index INTEGER NOT NULL, "
      "seed INTEGER NOT NULL";
  for (const auto& c : columns_)
    samples += ", " + Quoted(c) + (c == "diverged" ? " INTEGER" : " REAL");
  samples += ", reason TEXT NOT NULL, wall_s REAL NOT NULL, PRIMARY KEY (cell, sample_index))";
  Exec("BEGIN IMMEDIATE; CREATE TABLE study (key TEXT PRIMARY KEY, value TEXT NOT NULL); " +
       samples + ";");
  for (const auto& [key, value] : study.Identity()) {
    Statement insert(db_, "INSERT INTO study (key, value) VALUES (?, ?)", path_);
    insert.Bind(1, key);
    insert.Bind(2, value);
    insert.Step();
  }
  Exec("COMMIT");
}

StudyDatabase::~StudyDatabase() { Close(); }

std::set<std::pair<std::string, std::int64_t>> StudyDatabase::Finished() const {
  std::set<std::pair<std::string, std::int64_t>> done;
  Statement read(db_, "SELECT cell, sample_index FROM samples", path_);
  while (read.Step()) done.emplace(read.Text(0), read.Int(1));
  return done;
}

void StudyDatabase::Insert(const std::string& cell, const MonteCarloResult& result) {
  std::string sql = "INSERT INTO samples (cell, sample_index, seed";
  for (const auto& c : columns_) sql += ", " + Quoted(c);
  sql += ", reason, wall_s) VALUES (?, ?, ?";
  for (std::size_t k = 0; k < columns_.size(); ++k) sql += ", ?";
  sql += ", ?, ?)";
  Statement insert(db_, sql, path_);
  int i = 1;
  insert.Bind(i++, cell);
  insert.Bind(i++, result.index);
  // SQLite integers are signed: the seed's 64 bits are stored as they are (read back the same).
  insert.Bind(i++, static_cast<std::int64_t>(result.seed));
  const bool failed = !result.error.empty();
  if (!failed && result.output.values.size() != columns_.size()) {
    throw std::runtime_error("database '" + path_ + "': sample " + std::to_string(result.index) +
                             " of " + cell + " has " + std::to_string(result.output.values.size()) +
                             " values for " + std::to_string(columns_.size()) + " columns");
  }
  for (std::size_t k = 0; k < columns_.size(); ++k) {
    if (columns_[k] == "diverged") {
      insert.Bind(i++, static_cast<std::int64_t>(failed || result.output.values[k] != 0));
    } else {
      insert.Bind(i++, failed ? NAN : result.output.values[k]);
    }
  }
  insert.Bind(i++, failed ? "error: " + result.error : result.output.note);
  insert.Bind(i++, result.wall_s);
  insert.Step();  // autocommit: its own transaction
}

std::vector<StudyRow> StudyDatabase::Rows() const {
  std::string sql = "SELECT cell, sample_index, seed";
  for (const auto& c : columns_) sql += ", " + Quoted(c);
  sql += ", reason, wall_s FROM samples ORDER BY cell, sample_index";
  Statement read(db_, sql, path_);
  std::vector<StudyRow> rows;
  while (read.Step()) {
    StudyRow row;
    row.cell = read.Text(0);
    row.sample_index = read.Int(1);
    row.seed = static_cast<std::uint64_t>(read.Int(2));
    for (std::size_t k = 0; k < columns_.size(); ++k)
      row.values.push_back(read.Real(3 + static_cast<int>(k)));
    row.reason = read.Text(3 + static_cast<int>(columns_.size()));
    row.wall_s = read.Real(4 + static_cast<int>(columns_.size()));
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace blocksim
