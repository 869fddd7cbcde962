// A small RAII wrapper of an SQLite database (Debian libsqlite3-dev): open in WAL mode,
// execute, prepared statements with typed binds and columns. Every SQLite failure is an
// InputError naming the database file. Used by the sweeps' results store (sweep_store.h).
#pragma once

#include <string>

struct sqlite3;
struct sqlite3_stmt;

namespace lkcalib {

class SqliteDatabase {
 public:
  // Opens (creating) the file read-write: write-ahead log, synced at checkpoints.
  explicit SqliteDatabase(const std::string& path);
  ~SqliteDatabase();
  SqliteDatabase(const SqliteDatabase&) = delete;
  SqliteDatabase& operator=(const SqliteDatabase&) = delete;

  void Exec(const std::string& sql);

  class Statement {
   public:
    Statement(SqliteDatabase* db, const std::string& sql);
    ~Statement();
    Statement(const Statement&) = delete;
    Statement& operator=(const Statement&) = delete;
    Statement& Bind(int i, double v);
    Statement& Bind(int i, int v);
    Statement& Bind(int i, const std::string& v);
    // True while a row is there; false when done.
    bool Step();
    void Reset();
    int Int(int column);
    double Double(int column);
    std::string Text(int column);

   private:
    SqliteDatabase* db_;
    sqlite3_stmt* statement_ = nullptr;
  };

  const std::string& path() const { return path_; }

 private:
  std::string path_;
  sqlite3* db_ = nullptr;
};

}  // namespace lkcalib
