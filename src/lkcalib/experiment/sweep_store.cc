#include "lkcalib/experiment/sweep_store.h"

#include <map>

#include "lkcalib/common/error.h"

namespace lkcalib {

void CreateSweepSchema(SqliteDatabase* db) {
  db->Exec(
      "CREATE TABLE IF NOT EXISTS meta(key TEXT PRIMARY KEY, value TEXT NOT NULL);"
      "CREATE TABLE IF NOT EXISTS trials(setting INTEGER NOT NULL, trial INTEGER NOT NULL,"
      " poses_used INTEGER, points INTEGER, failure TEXT, rot_crlb_trace REAL,"
      " trans_crlb_trace REAL, render_s REAL, extract_s REAL, solve_s REAL,"
      " PRIMARY KEY(setting, trial));"
      "CREATE TABLE IF NOT EXISTS methods(setting INTEGER NOT NULL, trial INTEGER NOT NULL,"
      " ordinal INTEGER NOT NULL, method TEXT NOT NULL, ok INTEGER, failure TEXT,"
      " rot_err_deg REAL, trans_err_mm REAL, reproj_mean_cm REAL, converged INTEGER,"
      " solve_s REAL, PRIMARY KEY(setting, trial, ordinal));"
      "CREATE TABLE IF NOT EXISTS extras(setting INTEGER NOT NULL, trial INTEGER NOT NULL,"
      " ordinal INTEGER NOT NULL, name TEXT NOT NULL, error REAL,"
      " PRIMARY KEY(setting, trial, ordinal, name));"
      "CREATE TABLE IF NOT EXISTS findings(setting INTEGER NOT NULL, trial INTEGER NOT NULL,"
      " ordinal INTEGER NOT NULL, finding TEXT NOT NULL, holds INTEGER,"
      " PRIMARY KEY(setting, trial, ordinal));");
}

std::string ReadSweepMeta(SqliteDatabase* db, const std::string& key) {
  SqliteDatabase::Statement query(db, "SELECT value FROM meta WHERE key = ?");
  query.Bind(1, key);
  return query.Step() ? query.Text(0) : "";
}

void RequireSweepStoreFormat(SqliteDatabase* db, const std::string& store_path) {
  const std::string format = ReadSweepMeta(db, "format");
  if (!format.empty() && format != kSweepStoreFormat) {
    throw InputError(store_path + ": format: expected " + kSweepStoreFormat + ", got " + format +
                     " (written by an older lkcalib): run the sweep into a new --out");
  }
}

void WriteSweepMeta(SqliteDatabase* db, const std::string& key, const std::string& value) {
  SqliteDatabase::Statement insert(db, "INSERT OR REPLACE INTO meta(key, value) VALUES(?, ?)");
  insert.Bind(1, key).Bind(2, value);
  insert.Step();
}

void InsertTrial(SqliteDatabase* db, const StoredTrial& trial) {
  db->Exec("BEGIN IMMEDIATE");
  try {
    SqliteDatabase::Statement insert(
        db, "INSERT OR REPLACE INTO trials VALUES(?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
    insert.Bind(1, trial.setting)
        .Bind(2, trial.trial)
        .Bind(3, trial.poses_used)
        .Bind(4, trial.points)
        .Bind(5, trial.failure)
        .Bind(6, trial.rot_crlb_trace)
        .Bind(7, trial.trans_crlb_trace)
        .Bind(8, trial.render_s)
        .Bind(9, trial.extract_s)
        .Bind(10, trial.solve_s);
    insert.Step();
    SqliteDatabase::Statement method(
        db, "INSERT OR REPLACE INTO methods VALUES(?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
    SqliteDatabase::Statement extra(db, "INSERT OR REPLACE INTO extras VALUES(?, ?, ?, ?, ?)");
    for (size_t m = 0; m < trial.methods.size(); ++m) {
      const StoredMethod& r = trial.methods[m];
      method.Reset();
      method.Bind(1, trial.setting)
          .Bind(2, trial.trial)
          .Bind(3, static_cast<int>(m))
          .Bind(4, r.method)
          .Bind(5, r.ok ? 1 : 0)
          .Bind(6, r.failure)
          .Bind(7, r.rot_err_deg)
          .Bind(8, r.trans_err_mm)
          .Bind(9, r.reproj_mean_cm)
          .Bind(10, r.converged ? 1 : 0)
          .Bind(11, r.solve_s);
      method.Step();
      for (const auto& [name, error] : r.extra_errors) {
        extra.Reset();
        extra.Bind(1, trial.setting)
            .Bind(2, trial.trial)
            .Bind(3, static_cast<int>(m))
            .Bind(4, name)
            .Bind(5, error);
        extra.Step();
      }
    }
    SqliteDatabase::Statement finding(db, "INSERT OR REPLACE INTO findings VALUES(?, ?, ?, ?, ?)");
    for (size_t f = 0; f < trial.findings.size(); ++f) {
      finding.Reset();
      finding.Bind(1, trial.setting)
          .Bind(2, trial.trial)
          .Bind(3, static_cast<int>(f))
          .Bind(4, trial.findings[f].first)
          .Bind(5, trial.findings[f].second ? 1 : 0);
      finding.Step();
    }
    db->Exec("COMMIT");
  } catch (...) {
    db->Exec("ROLLBACK");
    throw;
  }
}

std::vector<StoredTrial> ReadTrials(SqliteDatabase* db) {
  std::vector<StoredTrial> trials;
  std::map<std::pair<int, int>, size_t> index;
  SqliteDatabase::Statement query(db, "SELECT * FROM trials ORDER BY setting, trial");
  while (query.Step()) {
    StoredTrial t;
    t.setting = query.Int(0);
    t.trial = query.Int(1);
    t.poses_used = query.Int(2);
    t.points = query.Int(3);
    t.failure = query.Text(4);
    t.rot_crlb_trace = query.Double(5);
    t.trans_crlb_trace = query.Double(6);
    t.render_s = query.Double(7);
    t.extract_s = query.Double(8);
    t.solve_s = query.Double(9);
    index[{t.setting, t.trial}] = trials.size();
    trials.push_back(t);
  }
  SqliteDatabase::Statement methods(db, "SELECT * FROM methods ORDER BY setting, trial, ordinal");
  while (methods.Step()) {
    const auto at = index.find({methods.Int(0), methods.Int(1)});
    if (at == index.end()) continue;  // a method row without its trial: not committed whole
    StoredMethod m;
    m.method = methods.Text(3);
    m.ok = methods.Int(4) != 0;
    m.failure = methods.Text(5);
    m.rot_err_deg = methods.Double(6);
    m.trans_err_mm = methods.Double(7);
    m.reproj_mean_cm = methods.Double(8);
    m.converged = methods.Int(9) != 0;
    m.solve_s = methods.Double(10);
    trials[at->second].methods.push_back(m);
  }
  SqliteDatabase::Statement extras(db,
                                   "SELECT * FROM extras ORDER BY setting, trial, ordinal, rowid");
  while (extras.Step()) {
    const auto at = index.find({extras.Int(0), extras.Int(1)});
    if (at == index.end()) continue;
    std::vector<StoredMethod>& methods_of = trials[at->second].methods;
    const size_t ordinal = static_cast<size_t>(extras.Int(2));
    if (ordinal < methods_of.size()) {
      methods_of[ordinal].extra_errors.emplace_back(extras.Text(3), extras.Double(4));
    }
  }
  SqliteDatabase::Statement findings(db, "SELECT * FROM findings ORDER BY setting, trial, ordinal");
  while (findings.Step()) {
    const auto at = index.find({findings.Int(0), findings.Int(1)});
    if (at == index.end()) continue;
    trials[at->second].findings.emplace_back(findings.Text(3), findings.Int(4) != 0);
  }
  return trials;
}

}  // namespace lkcalib
