// The sweeps' results store in SQLite (trials.sqlite): one row a trial, one a method of
// a trial, one a finding of a paired trial, and a meta table (the config fingerprint, the
// shard, the store's layout). A trial is inserted in one transaction, so a killed sweep
// loses nothing (sweep.h).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "lkcalib/experiment/sqlite_database.h"
#include "lkcalib/experiment/trial.h"

namespace lkcalib {

// The store's own layout: /2 added the depth unit's errors to `methods`; /3 keeps every
// solver's extra parameters' errors in `extras`, a row a parameter. A store of another
// layout is refused, never half-read.
inline constexpr char kSweepStoreFormat[] = "lkcalib-sweep-store/3";

// A method's row is the trial's own record, without the per-point errors.
using StoredMethod = MethodTrial;

struct StoredTrial {
  int setting = 0, trial = 0, poses_used = 0, points = 0;
  std::string failure;
  double rot_crlb_trace = 0, trans_crlb_trace = 0, render_s = 0, extract_s = 0, solve_s = 0;
  std::vector<StoredMethod> methods;
  std::vector<std::pair<std::string, bool>> findings;  // paired mode
};

// The tables, when they are not there yet.
void CreateSweepSchema(SqliteDatabase* db);

// The meta value of `key`, "" when absent.
std::string ReadSweepMeta(SqliteDatabase* db, const std::string& key);
void WriteSweepMeta(SqliteDatabase* db, const std::string& key, const std::string& value);

// InputError when the store was written in another layout than kSweepStoreFormat.
void RequireSweepStoreFormat(SqliteDatabase* db, const std::string& store_path);

// One trial with its methods and findings, in one transaction.
void InsertTrial(SqliteDatabase* db, const StoredTrial& trial);

// Every whole trial, ordered by setting and trial.
std::vector<StoredTrial> ReadTrials(SqliteDatabase* db);

}  // namespace lkcalib
