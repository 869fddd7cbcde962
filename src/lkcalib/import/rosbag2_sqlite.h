// ROS 2 bags in rosbag2's sqlite3 storage (rosbag2_storage_sqlite3: the `.db3` files ROS 2
// recorded by default up to Humble), read through SQLite itself (Debian libsqlite3):
//   topics(id, name, type, serialization_format[, offered_qos_profiles]
//          [, type_description_hash])   every schema version has the first four columns;
//   messages(id, topic_id, timestamp, data)   timestamp in ns, data the serialized message;
//   schema(schema_version, ros_distro), metadata(...), message_definitions(...)   from
//          schema version 3/4 on, not needed to read.
// Columns are selected by name, so bags of every schema version (with and without the
// later tables and columns) read alike. Messages are visited in timestamp order (then row
// id), as rosbag2's sqlite3 reader returns them; CDR is decoded by cdr.h.
//
// A bag folder's metadata.yaml (rosbag2_bagfile_information, versions 1 to 9) names the
// files of a split bag (`relative_file_paths`, read in that order) and their compression:
// `compression_mode: message` with `compression_format: zstd` (each message's data a
// zstd frame) is decompressed here; `compression_mode: file` (whole .db3 files compressed)
// is refused with what to run. Files are opened read-only and immutable, so nothing (no
// -shm or -wal file) is written beside them, unless a non-empty FILE-wal holds messages the
// recorder did not checkpoint: then read-only through that log, as rosbag2 reads it. A file that is
// not a database, or not a rosbag2 one, is an InputError naming the file and the table or column.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "lkcalib/import/recording.h"

namespace lkcalib {

class Rosbag2Sqlite : public Recording {
 public:
  // `path`: a .db3 file, a bag folder holding metadata.yaml, or that metadata.yaml. A .db3
  // file with a metadata.yaml beside it that lists it takes its compression from there.
  explicit Rosbag2Sqlite(const std::string& path);
  // One .db3's bytes in memory (the fuzz target); `name` stands for the file in messages.
  Rosbag2Sqlite(std::vector<std::uint8_t> bytes, const std::string& name);
  ~Rosbag2Sqlite() override;

  const std::string& Path() const override { return path_; }
  std::vector<TopicInfo> Topics() override;
  void Visit(const std::vector<std::string>& topics,
             const std::function<void(const RecordedMessage&)>& visit) override;

  // The files read, in order (one, or a split bag's).
  std::vector<std::string> Files() const;

 private:
  struct Database;
  std::string path_;
  bool compressed_messages_ = false;  // metadata.yaml: compression zstd, mode message
  std::vector<std::unique_ptr<Database>> databases_;
};

}  // namespace lkcalib
