// ROS 2 recordings in MCAP (website/docs/spec/index.md of foxglove/mcap, major version 0),
// read from the specification: the magic, then records <opcode u8><length u64><content>,
// little-endian. Chunks uncompressed, "lz4" (LZ4 frame) or "zstd" (Zstandard frame),
// their uncompressed_crc checked when non-zero. When the footer points to a summary with
// Chunk Index records, the summary's schemas and channels are used and only the chunks
// holding a wanted channel are read; otherwise the data section is scanned from the
// start. Messages must be "cdr" (ros2msg schemas sensor_msgs/msg/...); see cdr.h.
//
// Every length is checked against the bytes that remain and the decompressed size grows
// with the output actually produced, so a malformed or hostile file is an InputError
// naming the file, the byte offset and the field, never a crash or a huge allocation.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "lkcalib/import/recording.h"

namespace lkcalib {

class McapRecording : public Recording {
 public:
  // Maps the file; throws InputError when it cannot be read or does not start with the
  // MCAP magic and a Header record.
  explicit McapRecording(const std::string& path);
  // Over bytes in memory (the fuzz target); `name` stands for the file in messages.
  McapRecording(std::vector<std::uint8_t> bytes, const std::string& name);
  ~McapRecording() override;

  const std::string& Path() const override { return path_; }
  std::vector<TopicInfo> Topics() override;
  void Visit(const std::vector<std::string>& topics,
             const std::function<void(const RecordedMessage&)>& visit) override;

  // True when the file's summary indexed its chunks and Visit used it.
  bool Indexed() const { return indexed_; }

  struct Channel {
    std::string topic, message_encoding;
    std::uint16_t schema_id = 0;
  };
  struct ChunkIndex {
    std::uint64_t offset = 0, length = 0;
    std::vector<std::uint16_t> channels;  // empty: no message index, read it anyway
  };

 private:
  void Open();
  void ReadSummary();
  // Parses records in [begin, end) of `bytes` (the file, or a decompressed chunk).
  void ParseRecords(const std::uint8_t* bytes, std::uint64_t begin, std::uint64_t end,
                    const std::string& context, bool top_level,
                    const std::vector<std::string>* topics,
                    const std::function<void(const RecordedMessage&)>* visit);
  void ReadChunk(const std::uint8_t* content, std::uint64_t length, std::uint64_t offset,
                 const std::vector<std::string>* topics,
                 const std::function<void(const RecordedMessage&)>* visit);

  std::string path_;
  std::vector<std::uint8_t> owned_;
  const std::uint8_t* data_ = nullptr;
  std::uint64_t size_ = 0;
  void* mapping_ = nullptr;
  std::map<std::uint16_t, std::string> schemas_;  // id -> name
  std::map<std::uint16_t, Channel> channels_;
  std::vector<ChunkIndex> chunk_indexes_;
  bool indexed_ = false;
  bool scanned_ = false;
};

}  // namespace lkcalib
