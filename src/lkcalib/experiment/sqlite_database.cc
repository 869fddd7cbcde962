#include "lkcalib/experiment/sqlite_database.h"

#include <sqlite3.h>

#include "lkcalib/common/error.h"

namespace lkcalib {

SqliteDatabase::SqliteDatabase(const std::string& path) : path_(path) {
  if (sqlite3_open_v2(path.c_str(), &db_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr) !=
      SQLITE_OK) {
    const std::string message = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw InputError(path + ": cannot open the results store: " + message);
  }
  sqlite3_busy_timeout(db_, 10000);
  // Write-ahead log, synced at checkpoints: a committed trial survives the process being
  // killed (SIGKILL included); only a crash of the machine itself could cost the last
  // few. A sync per trial cost more than the trial on this machine's disk.
  sqlite3_exec(db_, "PRAGMA journal_mode=WAL; PRAGMA synchronous=NORMAL;", nullptr, nullptr,
               nullptr);
}

SqliteDatabase::~SqliteDatabase() { sqlite3_close(db_); }

void SqliteDatabase::Exec(const std::string& sql) {
  char* error = nullptr;
  if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &error) != SQLITE_OK) {
    const std::string message = error ? error : "unknown error";
    sqlite3_free(error);
    throw InputError(path_ + ": " + message);
  }
}

SqliteDatabase::Statement::Statement(SqliteDatabase* db, const std::string& sql) : db_(db) {
  if (sqlite3_prepare_v2(db->db_, sql.c_str(), -1, &statement_, nullptr) != SQLITE_OK)
    throw InputError(db->path_ + ": " + sqlite3_errmsg(db->db_));
}

SqliteDatabase::Statement::~Statement() { sqlite3_finalize(statement_); }

SqliteDatabase::Statement& SqliteDatabase::Statement::Bind(int i, double v) {
  sqlite3_bind_double(statement_, i, v);
  return *this;
}

SqliteDatabase::Statement& SqliteDatabase::Statement::Bind(int i, int v) {
  sqlite3_bind_int(statement_, i, v);
  return *this;
}

SqliteDatabase::Statement& SqliteDatabase::Statement::Bind(int i, const std::string& v) {
  sqlite3_bind_text(statement_, i, v.c_str(), static_cast<int>(v.size()), SQLITE_TRANSIENT);
  return *this;
}

bool SqliteDatabase::Statement::Step() {
  const int code = sqlite3_step(statement_);
  if (code == SQLITE_ROW) return true;
  if (code == SQLITE_DONE) return false;
  throw InputError(db_->path_ + ": " + sqlite3_errmsg(db_->db_));
}

void SqliteDatabase::Statement::Reset() {
  sqlite3_reset(statement_);
  sqlite3_clear_bindings(statement_);
}

int SqliteDatabase::Statement::Int(int column) { return sqlite3_column_int(statement_, column); }

double SqliteDatabase::Statement::Double(int column) {
  return sqlite3_column_double(statement_, column);
}

std::string SqliteDatabase::Statement::Text(int column) {
  const unsigned char* text = sqlite3_column_text(statement_, column);
  return text ? reinterpret_cast<const char*>(text) : "";
}

}  // namespace lkcalib
