#include "lkcalib/import/mcap_recording.h"

#include <fcntl.h>
#include <lz4frame.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zlib.h>
#include <zstd.h>

#include <algorithm>
#include <cstring>

#include "lkcalib/common/error.h"
#include "lkcalib/import/cdr_message.h"

namespace lkcalib {

namespace {

constexpr std::uint8_t kMagic[8] = {0x89, 'M', 'C', 'A', 'P', 0x30, '\r', '\n'};
constexpr std::uint8_t kHeader = 0x01, kFooter = 0x02, kSchema = 0x03, kChannel = 0x04,
                       kMessage = 0x05, kChunk = 0x06, kChunkIndex = 0x08, kDataEnd = 0x0F;
constexpr std::uint64_t kFooterRecord = 1 + 8 + 20;          // opcode, length, 8 + 8 + 4 bytes
constexpr std::uint64_t kMaxChunk = std::uint64_t{1} << 32;  // 4 GiB of records

// A bounds-checked little-endian reader over [begin, end) of a byte range.
class Fields {
 public:
  Fields(const std::uint8_t* bytes, std::uint64_t begin, std::uint64_t end, std::string where)
      : bytes_(bytes), position_(begin), end_(end), where_(std::move(where)) {}

  template <typename T>
  T Read(const char* field) {
    Need(sizeof(T), field);
    T value = 0;
    for (size_t k = 0; k < sizeof(T); ++k)
      value |= static_cast<T>(static_cast<T>(bytes_[position_ + k]) << (8 * k));
    position_ += sizeof(T);
    return value;
  }
  std::string String(const char* field) {
    const std::uint32_t length = Read<std::uint32_t>(field);
    Need(length, field);
    std::string text(reinterpret_cast<const char*>(bytes_ + position_), length);
    position_ += length;
    return text;
  }
  // Skips a uint32- or uint64-length-prefixed field (a map, an array, bytes).
  void Skip32(const char* field) { Advance(Read<std::uint32_t>(field), field); }
  void Advance(std::uint64_t bytes, const char* field) {
    Need(bytes, field);
    position_ += bytes;
  }
  void Need(std::uint64_t bytes, const char* field) const {
    if (bytes > end_ - position_)
      throw InputError(where_ + ": " + field + ": expected " + std::to_string(bytes) +
                       " more bytes, the record has " + std::to_string(end_ - position_));
  }
  std::uint64_t position() const { return position_; }
  std::uint64_t remaining() const { return end_ - position_; }

 private:
  const std::uint8_t* bytes_;
  std::uint64_t position_, end_;
  std::string where_;
};

std::vector<std::uint8_t> Decompress(const std::string& compression, const std::uint8_t* in,
                                     std::uint64_t in_size, std::uint64_t out_size,
                                     const std::string& where) {
  if (out_size > kMaxChunk)
    throw InputError(where + ": uncompressed_size: expected at most 4 GiB, got " +
                     std::to_string(out_size));
  std::vector<std::uint8_t> out;
  // Grows with what the decoder produces, never to the declared size up front; one byte
  // beyond the declared size is room to notice a chunk that decompresses to more.
  const std::uint64_t room = out_size + 1;
  out.resize(static_cast<size_t>(std::min<std::uint64_t>(room, 1 << 20)));
  size_t produced = 0;
  auto grow = [&]() {
    out.resize(static_cast<size_t>(std::min<std::uint64_t>(room, 2 * out.size())));
  };
  if (compression == "zstd") {
    ZSTD_DStream* stream = ZSTD_createDStream();
    ZSTD_initDStream(stream);
    ZSTD_inBuffer input{in, static_cast<size_t>(in_size), 0};
    size_t status = 1;
    while ((status != 0 || input.pos < input.size) && produced <= out_size) {
      if (produced == out.size()) grow();
      ZSTD_outBuffer output{out.data(), out.size(), produced};
      status = ZSTD_decompressStream(stream, &output, &input);
      if (ZSTD_isError(status)) {
        const std::string reason = ZSTD_getErrorName(status);
        ZSTD_freeDStream(stream);
        throw InputError(where + ": records: zstd: " + reason);
      }
      const bool progress = output.pos > produced;
      produced = output.pos;
      if (status != 0 && input.pos == input.size && !progress && produced < out.size()) {
        ZSTD_freeDStream(stream);
        throw InputError(where + ": records: zstd: the frame is truncated");
      }
    }
    ZSTD_freeDStream(stream);
  } else if (compression == "lz4") {
    LZ4F_dctx* context = nullptr;
    if (LZ4F_isError(LZ4F_createDecompressionContext(&context, LZ4F_VERSION)))
      throw InputError(where + ": records: lz4: cannot create a decoder");
    size_t consumed = 0;
    size_t status = 1;
    while (consumed < in_size && produced <= out_size) {
      if (produced == out.size()) grow();
      size_t out_room = out.size() - produced;
      size_t in_room = static_cast<size_t>(in_size) - consumed;
      status = LZ4F_decompress(context, out.data() + produced, &out_room, in + consumed, &in_room,
                               nullptr);
      if (LZ4F_isError(status)) {
        const std::string reason = LZ4F_getErrorName(status);
        LZ4F_freeDecompressionContext(context);
        throw InputError(where + ": records: lz4: " + reason);
      }
      produced += out_room;
      consumed += in_room;
      if (in_room == 0 && out_room == 0) break;
    }
    LZ4F_freeDecompressionContext(context);
    if (status != 0 && produced <= out_size)
      throw InputError(where + ": records: lz4: the frame is truncated");
  } else {
    throw InputError(where + ": compression: expected \"\", \"lz4\" or \"zstd\", got \"" +
                     EscapeNonPrintable(compression) + "\"");
  }
  if (produced != out_size)
    throw InputError(where + ": uncompressed_size: expected " + std::to_string(out_size) +
                     " bytes, " + compression + " gave " +
                     (produced > out_size ? "more" : std::to_string(produced)));
  out.resize(produced);
  return out;
}

}  // namespace

McapRecording::McapRecording(const std::string& path) : path_(path) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) throw InputError(path + ": cannot open MCAP file");
  struct stat info {};
  if (fstat(fd, &info) != 0 || !S_ISREG(info.st_mode)) {
    ::close(fd);
    throw InputError(path + ": expected a regular MCAP file");
  }
  size_ = static_cast<std::uint64_t>(info.st_size);
  if (size_ > 0) {
    mapping_ = mmap(nullptr, size_, PROT_READ, MAP_PRIVATE, fd, 0);
    if (mapping_ == MAP_FAILED) {
      mapping_ = nullptr;
      ::close(fd);
      throw InputError(path + ": cannot map MCAP file");
    }
    data_ = static_cast<const std::uint8_t*>(mapping_);
  }
  ::close(fd);
  Open();
}

McapRecording::McapRecording(std::vector<std::uint8_t> bytes, const std::string& name)
    : path_(name), owned_(std::move(bytes)) {
  data_ = owned_.data();
  size_ = owned_.size();
  Open();
}

McapRecording::~McapRecording() {
  if (mapping_) munmap(mapping_, size_);
}

void McapRecording::Open() {
  if (size_ < 8 || std::memcmp(data_, kMagic, 8) != 0)
    throw InputError(path_ + ": byte 0: expected the MCAP magic 89 4D 43 41 50 30 0D 0A");
  if (size_ < 17 || data_[8] != kHeader)
    throw InputError(path_ + ": byte 8: expected the Header record (opcode 0x01)");
  ReadSummary();
}

void McapRecording::ReadSummary() {
  // Footer: the last record before the trailing magic, 20 bytes of content.
  if (size_ < 8 + 9 + kFooterRecord + 8) return;
  const std::uint64_t footer = size_ - 8 - kFooterRecord;
  if (std::memcmp(data_ + size_ - 8, kMagic, 8) != 0 || data_[footer] != kFooter) return;
  Fields fields(data_, footer + 1, size_ - 8, path_ + ": footer at byte " + std::to_string(footer));
  if (fields.Read<std::uint64_t>("length") != 20) return;
  const std::uint64_t summary_start = fields.Read<std::uint64_t>("summary_start");
  const std::uint64_t summary_offset_start = fields.Read<std::uint64_t>("summary_offset_start");
  if (summary_start == 0) return;
  std::uint64_t summary_end = footer;
  if (summary_offset_start != 0) summary_end = summary_offset_start;
  if (summary_start < 9 || summary_start > summary_end || summary_end > footer)
    throw InputError(path_ + ": footer at byte " + std::to_string(footer) +
                     ": summary_start, summary_offset_start: expected offsets inside the file "
                     "before the footer, got " +
                     std::to_string(summary_start) + ", " + std::to_string(summary_offset_start));
  ParseRecords(data_, summary_start, summary_end, "summary", false, nullptr, nullptr);
  indexed_ = !chunk_indexes_.empty();
  std::sort(chunk_indexes_.begin(), chunk_indexes_.end(),
            [](const ChunkIndex& a, const ChunkIndex& b) { return a.offset < b.offset; });
}

void McapRecording::ParseRecords(const std::uint8_t* bytes, std::uint64_t begin, std::uint64_t end,
                                 const std::string& context, bool top_level,
                                 const std::vector<std::string>* topics,
                                 const std::function<void(const RecordedMessage&)>* visit) {
  std::uint64_t position = begin;
  while (position < end) {
    const std::string where =
        path_ + ": " + context + " record at byte " + std::to_string(position);
    Fields head(bytes, position, end, where);
    const auto opcode = head.Read<std::uint8_t>("opcode");
    const auto length = head.Read<std::uint64_t>("record length");
    head.Need(length, "record content");
    const std::uint64_t content = head.position();
    const std::uint64_t next = content + length;
    if (opcode == 0) throw InputError(where + ": opcode: expected a record type, got 0x00");
    Fields fields(bytes, content, next, where);
    switch (opcode) {
      case kSchema: {
        const auto id = fields.Read<std::uint16_t>("schema id");
        std::string name = fields.String("schema name");
        if (id != 0) schemas_[id] = std::move(name);
        break;
      }
      case kChannel: {
        const auto id = fields.Read<std::uint16_t>("channel id");
        Channel channel;
        channel.schema_id = fields.Read<std::uint16_t>("channel schema_id");
        channel.topic = fields.String("channel topic");
        channel.message_encoding = fields.String("channel message_encoding");
        channels_[id] = std::move(channel);
        break;
      }
      case kMessage: {
        if (!visit) break;
        const auto channel_id = fields.Read<std::uint16_t>("message channel_id");
        fields.Read<std::uint32_t>("message sequence");
        const auto log_time = fields.Read<std::uint64_t>("message log_time");
        fields.Read<std::uint64_t>("message publish_time");
        const auto channel = channels_.find(channel_id);
        if (channel == channels_.end())
          throw InputError(where +
                           ": message channel_id: expected a channel defined before it, "
                           "got " +
                           std::to_string(channel_id));
        if (std::find(topics->begin(), topics->end(), channel->second.topic) == topics->end())
          break;
        const CdrMessage message(
            channel->second.topic, channel->second.message_encoding, "channel message_encoding",
            static_cast<std::int64_t>(log_time), where + " (" + channel->second.topic + ")",
            bytes + fields.position(), static_cast<size_t>(fields.remaining()));
        (*visit)(message);
        break;
      }
      case kChunk:
        if (!top_level) throw InputError(where + ": opcode: a Chunk inside a chunk");
        ReadChunk(bytes + content, length, content, topics, visit);
        break;
      case kChunkIndex: {
        ChunkIndex index;
        fields.Read<std::uint64_t>("chunk index message_start_time");
        fields.Read<std::uint64_t>("chunk index message_end_time");
        index.offset = fields.Read<std::uint64_t>("chunk index chunk_start_offset");
        index.length = fields.Read<std::uint64_t>("chunk index chunk_length");
        const auto map_length = fields.Read<std::uint32_t>("chunk index message_index_offsets");
        if (map_length % 10 != 0)
          throw InputError(where +
                           ": chunk index message_index_offsets: expected (uint16, "
                           "uint64) pairs, got " +
                           std::to_string(map_length) + " bytes");
        for (std::uint32_t k = 0; k < map_length / 10; ++k) {
          index.channels.push_back(fields.Read<std::uint16_t>("message_index_offsets channel"));
          fields.Read<std::uint64_t>("message_index_offsets offset");
        }
        if (index.offset < 9 || index.offset >= size_ || index.length > size_ - index.offset ||
            index.length < 9)
          throw InputError(where +
                           ": chunk index chunk_start_offset, chunk_length: expected a "
                           "record inside the file, got " +
                           std::to_string(index.offset) + ", " + std::to_string(index.length));
        chunk_indexes_.push_back(std::move(index));
        break;
      }
      case kDataEnd:
      case kFooter:
        if (top_level) return;
        break;
      default:
        break;  // Header, indexes, attachments, metadata, statistics, private records
    }
    position = next;
  }
}

void McapRecording::ReadChunk(const std::uint8_t* content, std::uint64_t length,
                              std::uint64_t offset, const std::vector<std::string>* topics,
                              const std::function<void(const RecordedMessage&)>* visit) {
  const std::string where = path_ + ": chunk at byte " + std::to_string(offset - 9);
  Fields fields(content, 0, length, where);
  fields.Read<std::uint64_t>("chunk message_start_time");
  fields.Read<std::uint64_t>("chunk message_end_time");
  const auto uncompressed_size = fields.Read<std::uint64_t>("chunk uncompressed_size");
  const auto crc = fields.Read<std::uint32_t>("chunk uncompressed_crc");
  const std::string compression = fields.String("chunk compression");
  const auto records_size = fields.Read<std::uint64_t>("chunk records");
  fields.Need(records_size, "chunk records");
  const std::uint8_t* records = content + fields.position();
  std::vector<std::uint8_t> decompressed;
  if (compression.empty()) {
    if (uncompressed_size != records_size)
      throw InputError(where + ": uncompressed_size: expected the records' " +
                       std::to_string(records_size) + " bytes (no compression), got " +
                       std::to_string(uncompressed_size));
  } else {
    decompressed = Decompress(compression, records, records_size, uncompressed_size, where);
    records = decompressed.data();
  }
  if (crc != 0) {
    uLong actual = crc32(0L, Z_NULL, 0);
    for (std::uint64_t done = 0; done < uncompressed_size;) {
      const auto step =
          static_cast<uInt>(std::min<std::uint64_t>(uncompressed_size - done, 1u << 30));
      actual = crc32(actual, records + done, step);
      done += step;
    }
    if (actual != crc)
      throw InputError(where +
                       ": uncompressed_crc: the records' CRC32 does not match (corrupt "
                       "chunk)");
  }
  ParseRecords(records, 0, uncompressed_size, "chunk at byte " + std::to_string(offset - 9) + ":",
               false, topics, visit);
}

std::vector<TopicInfo> McapRecording::Topics() {
  if (!indexed_ && !scanned_) {
    ParseRecords(data_, 8, size_, "data section", true, nullptr, nullptr);
    scanned_ = true;
  }
  std::vector<TopicInfo> topics;
  for (const auto& [id, channel] : channels_) {
    const auto schema = schemas_.find(channel.schema_id);
    TopicInfo info{channel.topic, schema == schemas_.end() ? "" : NormalisedType(schema->second)};
    const bool seen = std::any_of(topics.begin(), topics.end(),
                                  [&](const TopicInfo& t) { return t.topic == info.topic; });
    if (!seen) topics.push_back(std::move(info));
  }
  return topics;
}

void McapRecording::Visit(const std::vector<std::string>& topics,
                          const std::function<void(const RecordedMessage&)>& visit) {
  if (!indexed_) {
    ParseRecords(data_, 8, size_, "data section", true, &topics, &visit);
    return;
  }
  std::vector<std::uint16_t> wanted;
  for (const auto& [id, channel] : channels_) {
    if (std::find(topics.begin(), topics.end(), channel.topic) != topics.end())
      wanted.push_back(id);
  }
  for (const ChunkIndex& index : chunk_indexes_) {
    const bool needed =
        index.channels.empty() ||
        std::any_of(index.channels.begin(), index.channels.end(), [&](std::uint16_t id) {
          return std::find(wanted.begin(), wanted.end(), id) != wanted.end();
        });
    if (!needed) continue;
    const std::string where =
        path_ + ": chunk index's chunk at byte " + std::to_string(index.offset);
    Fields head(data_, index.offset, index.offset + index.length, where);
    if (head.Read<std::uint8_t>("opcode") != kChunk)
      throw InputError(where + ": opcode: expected a Chunk record (0x06)");
    const auto length = head.Read<std::uint64_t>("record length");
    head.Need(length, "chunk content");
    ReadChunk(data_ + head.position(), length, head.position(), &topics, &visit);
  }
}

}  // namespace lkcalib
