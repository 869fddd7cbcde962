#include "lkcalib/import/ros1_bag_check.h"

#include <bzlib.h>
#include <fcntl.h>
#include <roslz4/lz4s.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <map>
#include <set>
#include <vector>

#include "lkcalib/common/error.h"

namespace lkcalib {

namespace {

constexpr char kVersionLine[] = "#ROSBAG V2.0\n";
constexpr std::uint8_t kMessageData = 0x02, kBagHeader = 0x03, kIndexData = 0x04, kChunk = 0x05,
                       kChunkInfo = 0x06, kConnection = 0x07;
constexpr std::uint64_t kMaxChunkSize = std::uint64_t{1} << 31;  // rosbag's buffers: int-sized

std::uint32_t U32(const std::uint8_t* p) {
  return std::uint32_t{p[0]} | std::uint32_t{p[1]} << 8 | std::uint32_t{p[2]} << 16 |
         std::uint32_t{p[3]} << 24;
}
std::uint64_t U64(const std::uint8_t* p) { return U32(p) | std::uint64_t{U32(p + 4)} << 32; }

struct Record {
  std::uint64_t start = 0;  // offset of header_len
  std::uint8_t op = 0;
  std::map<std::string, std::string> fields;
  const std::uint8_t* data = nullptr;
  std::uint32_t data_len = 0;
  std::uint64_t end = 0;  // offset after the data
};

class BagChecker {
 public:
  explicit BagChecker(const std::string& path) : path_(path) {}

  [[noreturn]] void Fail(std::uint64_t offset, const std::string& context,
                         const std::string& what) const {
    throw InputError(path_ + ": byte " + std::to_string(offset) + context + ": " + what);
  }

  // The record at `offset` of [bytes, bytes + size); `context` says where that range is.
  Record ReadRecord(const std::uint8_t* bytes, std::uint64_t size, std::uint64_t offset,
                    const std::string& context) const {
    Record record;
    record.start = offset;
    if (size - offset < 4) Fail(offset, context, "header_len: expected 4 bytes, the bag ends");
    const std::uint32_t header_len = U32(bytes + offset);
    if (header_len > size - offset - 4)
      Fail(offset, context,
           "header_len: " + std::to_string(header_len) + " bytes run past the end");
    std::uint64_t at = offset + 4;
    const std::uint64_t header_end = at + header_len;
    while (at < header_end) {
      if (header_end - at < 4) Fail(at, context, "header field length: expected 4 bytes");
      const std::uint32_t field_len = U32(bytes + at);
      at += 4;
      if (field_len > header_end - at)
        Fail(at - 4, context,
             "header field length " + std::to_string(field_len) + " runs past the header");
      const char* field = reinterpret_cast<const char*>(bytes + at);
      const void* equals = std::memchr(field, '=', field_len);
      if (!equals) Fail(at, context, "header field: expected name=value");
      const size_t name_len = static_cast<const char*>(equals) - field;
      record.fields[std::string(field, name_len)] =
          std::string(field + name_len + 1, field_len - name_len - 1);
      at += field_len;
    }
    const auto op = record.fields.find("op");
    if (op == record.fields.end() || op->second.size() != 1)
      Fail(offset, context, "op: expected a one-byte op field in the record header");
    record.op = static_cast<std::uint8_t>(op->second[0]);
    if (size - header_end < 4) Fail(header_end, context, "data_len: expected 4 bytes");
    record.data_len = U32(bytes + header_end);
    std::uint64_t extent = record.data_len;
    const auto count = record.fields.find("count");
    if (record.op == kIndexData && count != record.fields.end() && count->second.size() == 4) {
      // rosbag reads an index record's 12 x count bytes and ignores its data_len, which
      // early rosbag wrote as 20 x count (quirk 1, ros1_bag_check.h): follow count.
      extent = std::uint64_t{12} * U32(reinterpret_cast<const std::uint8_t*>(count->second.data()));
      if (extent > size - header_end - 4)
        Fail(header_end, context,
             "count: " + std::to_string(extent / 12) + " index entries run past the end");
    } else if (record.data_len > size - header_end - 4) {
      Fail(header_end, context,
           "data_len: " + std::to_string(record.data_len) + " bytes run past the end");
    }
    record.data = bytes + header_end + 4;
    record.end = header_end + 4 + extent;
    return record;
  }

  std::uint32_t Field32(const Record& r, const char* name, const std::string& context) const {
    const auto it = r.fields.find(name);
    if (it == r.fields.end() || it->second.size() != 4)
      Fail(r.start, context, std::string(name) + ": expected a 4-byte field");
    return U32(reinterpret_cast<const std::uint8_t*>(it->second.data()));
  }
  std::uint64_t Field64(const Record& r, const char* name, const std::string& context) const {
    const auto it = r.fields.find(name);
    if (it == r.fields.end() || it->second.size() != 8)
      Fail(r.start, context, std::string(name) + ": expected an 8-byte field");
    return U64(reinterpret_cast<const std::uint8_t*>(it->second.data()));
  }

  void Connection(const Record& r, const std::string& context) {
    const std::uint32_t conn = Field32(r, "conn", context);
    if (r.fields.find("topic") == r.fields.end())
      Fail(r.start, context, "topic: expected the connection's topic");
    // The data is a header of its own: type, md5sum, message_definition, ...
    std::uint64_t at = 0;
    std::string type;
    while (at < r.data_len) {
      if (r.data_len - at < 4) Fail(r.start, context, "connection data: field length");
      const std::uint32_t field_len = U32(r.data + at);
      at += 4;
      if (field_len > r.data_len - at) Fail(r.start, context, "connection data: field length");
      const char* field = reinterpret_cast<const char*>(r.data + at);
      const void* equals = std::memchr(field, '=', field_len);
      if (!equals) Fail(r.start, context, "connection data: expected name=value");
      const size_t name_len = static_cast<const char*>(equals) - field;
      if (std::string(field, name_len) == "type")
        type = std::string(field + name_len + 1, field_len - name_len - 1);
      at += field_len;
    }
    types_[conn] = type;
  }

  // ROS1 serialisation of the three messages: every length within the message's bytes.
  void Message(const Record& r, const std::string& context) {
    const std::uint32_t conn = Field32(r, "conn", context);
    Field64(r, "time", context);
    const auto type = types_.find(conn);
    if (type == types_.end())
      Fail(r.start, context,
           "conn: expected a connection record before its messages, got " + std::to_string(conn));
    const std::uint8_t* p = r.data;
    std::uint64_t left = r.data_len;
    auto need = [&](std::uint64_t bytes, const char* field) {
      if (bytes > left)
        Fail(r.start, context,
             std::string(type->second) + " " + field + ": expected " + std::to_string(bytes) +
                 " bytes, the message has " + std::to_string(left));
      p += bytes;
      left -= bytes;
    };
    auto array = [&](std::uint64_t element, const char* field) {
      need(4, field);
      need(element * U32(p - 4), field);
    };
    auto header = [&] {
      need(12, "header");
      array(1, "header.frame_id");
    };
    if (type->second == "sensor_msgs/LaserScan") {
      header();
      need(28, "angle_min..range_max");
      array(4, "ranges");
      array(4, "intensities");
    } else if (type->second == "sensor_msgs/Image") {
      header();
      need(8, "height, width");
      array(1, "encoding");
      need(5, "is_bigendian, step");
      array(1, "data");
    } else if (type->second == "sensor_msgs/CameraInfo") {
      header();
      need(8, "height, width");
      array(1, "distortion_model");
      array(8, "D");
      need(8 * 30 + 8 + 17, "K, R, P, binning, roi");
    }
  }

  void Check() {
    const int fd = ::open(path_.c_str(), O_RDONLY);
    if (fd < 0) throw InputError(path_ + ": cannot open ROS1 bag");
    struct stat info {};
    if (fstat(fd, &info) != 0 || !S_ISREG(info.st_mode)) {
      ::close(fd);
      throw InputError(path_ + ": expected a regular ROS1 bag file");
    }
    const auto size = static_cast<std::uint64_t>(info.st_size);
    const size_t line = sizeof(kVersionLine) - 1;
    void* mapping = nullptr;
    if (size > 0) mapping = mmap(nullptr, size, PROT_READ, MAP_PRIVATE, fd, 0);
    ::close(fd);
    if (mapping == MAP_FAILED) throw InputError(path_ + ": cannot map ROS1 bag");
    struct Unmap {
      void* p;
      std::uint64_t n;
      ~Unmap() {
        if (p) munmap(p, n);
      }
    } unmap{mapping, size};
    const auto* bytes = static_cast<const std::uint8_t*>(mapping);
    if (size < line || std::memcmp(bytes, kVersionLine, line) != 0)
      throw InputError(path_ +
                       ": byte 0: expected the line '#ROSBAG V2.0' (a ROS1 bag, format 2.0)");

    std::map<std::uint64_t, Record> records;
    std::set<std::uint64_t> chunks;
    std::uint64_t index_pos = 0;
    std::uint32_t conn_count = 0, chunk_count = 0;
    std::set<std::uint64_t> chunk_messages;  // of the last chunk: offsets of op-2 records
    std::map<std::uint64_t, std::uint32_t> chunk_message_conn;
    for (std::uint64_t at = line; at < size;) {
      Record r = ReadRecord(bytes, size, at, "");
      if (at == line && r.op != kBagHeader)
        Fail(at, "", "op: expected the bag header record (op 3) first");
      switch (r.op) {
        case kBagHeader:
          if (at != line) Fail(at, "", "op: a second bag header");
          index_pos = Field64(r, "index_pos", "");
          conn_count = Field32(r, "conn_count", "");
          chunk_count = Field32(r, "chunk_count", "");
          break;
        case kChunk: {
          const auto compression = r.fields.find("compression");
          const std::uint32_t declared = Field32(r, "size", "");
          if (compression == r.fields.end()) Fail(at, "", "compression: expected none, bz2 or lz4");
          const std::vector<std::uint8_t> content = Decompress(compression->second, r, declared);
          const std::string context = " (in the chunk at byte " + std::to_string(at) + ")";
          chunk_messages.clear();
          chunk_message_conn.clear();
          for (std::uint64_t inner = 0; inner < content.size();) {
            Record m = ReadRecord(content.data(), content.size(), inner, context);
            if (m.op == kMessageData) {
              Message(m, context);
              chunk_messages.insert(inner);
              chunk_message_conn[inner] = Field32(m, "conn", context);
            } else if (m.op == kConnection) {
              Connection(m, context);
            } else {
              Fail(inner, context,
                   "op: expected message data (2) or connections (7) in a "
                   "chunk, got " +
                       std::to_string(m.op));
            }
            inner = m.end;
          }
          chunks.insert(at);
          break;
        }
        case kIndexData: {
          if (Field32(r, "ver", "") != 1) Fail(at, "", "ver: expected index data version 1");
          const std::uint32_t conn = Field32(r, "conn", "");
          const std::uint32_t count = Field32(r, "count", "");  // the extent: ReadRecord
          for (std::uint32_t k = 0; k < count; ++k) {
            const std::uint32_t offset = U32(r.data + size_t{12} * k + 8);
            const auto message = chunk_message_conn.find(offset);
            if (message == chunk_message_conn.end() || message->second != conn)
              Fail(at, "",
                   "offset " + std::to_string(offset) +
                       ": expected a message of "
                       "connection " +
                       std::to_string(conn) + " in the chunk before it");
          }
          break;
        }
        case kConnection:
          Connection(r, "");
          break;
        case kChunkInfo:
          if (Field32(r, "ver", "") != 1) Fail(at, "", "ver: expected chunk info version 1");
          Field64(r, "chunk_pos", "");
          Field64(r, "start_time", "");
          Field64(r, "end_time", "");
          if (std::uint64_t{Field32(r, "count", "")} * 8 != r.data_len)
            Fail(at, "", "count: expected data_len = 8 x count");
          break;
        case kMessageData:
          Message(r, "");
          break;
        default:
          Fail(at, "", "op: expected a record type 2 to 7, got " + std::to_string(r.op));
      }
      const std::uint64_t end = r.end;
      records.emplace(at, std::move(r));
      at = end;
    }
    if (records.empty()) Fail(line, "", "expected the bag header record");
    // What rosbag reads from index_pos: conn_count connections, then chunk_count infos.
    if (index_pos == 0) Fail(line, "", "index_pos: 0, an unindexed bag (rosbag reindex it)");
    // A bag closed without a message: its index (no connections, no chunks) is at the end
    // of the file, where rosbag reads nothing (quirk 2).
    if (index_pos == size && conn_count == 0 && chunk_count == 0) return;
    auto it = records.find(index_pos);
    if (it == records.end())
      Fail(line, "", "index_pos: " + std::to_string(index_pos) + " is not at a record");
    for (std::uint32_t k = 0; k < conn_count; ++k, ++it) {
      if (it == records.end() || it->second.op != kConnection)
        Fail(line, "",
             "conn_count: expected " + std::to_string(conn_count) +
                 " connection records at index_pos");
    }
    for (std::uint32_t k = 0; k < chunk_count; ++k, ++it) {
      if (it == records.end() || it->second.op != kChunkInfo)
        Fail(line, "",
             "chunk_count: expected " + std::to_string(chunk_count) +
                 " chunk info records after the connections");
      const std::uint64_t chunk_pos = Field64(it->second, "chunk_pos", "");
      if (chunks.count(chunk_pos) == 0)
        Fail(it->first, "", "chunk_pos: " + std::to_string(chunk_pos) + " is not at a chunk");
    }
  }

 private:
  std::vector<std::uint8_t> Decompress(const std::string& compression, const Record& r,
                                       std::uint32_t declared) const {
    const std::string context = " (chunk)";
    std::vector<std::uint8_t> out;
    if (compression == "none") {
      if (declared != r.data_len)
        Fail(r.start, context,
             "size: expected the data's " + std::to_string(r.data_len) +
                 " bytes (compression none)");
      return std::vector<std::uint8_t>(r.data, r.data + r.data_len);
    }
    if (declared > kMaxChunkSize) Fail(r.start, context, "size: expected at most 2 GiB");
    if (compression == "bz2") {
      bz_stream stream{};
      if (BZ2_bzDecompressInit(&stream, 0, 0) != BZ_OK)
        Fail(r.start, context, "bz2: cannot start the decoder");
      stream.next_in = const_cast<char*>(reinterpret_cast<const char*>(r.data));
      stream.avail_in = r.data_len;
      int status = BZ_OK;
      // One byte beyond the declared size: room to notice a chunk that gives more.
      const std::uint64_t room = std::uint64_t{declared} + 1;
      out.resize(static_cast<size_t>(std::min<std::uint64_t>(room, 1 << 20)));
      std::uint64_t produced = 0;
      while (status == BZ_OK && produced < room) {
        if (produced == out.size())
          out.resize(static_cast<size_t>(std::min<std::uint64_t>(room, 2 * out.size())));
        stream.next_out = reinterpret_cast<char*>(out.data() + produced);
        stream.avail_out = static_cast<unsigned>(out.size() - produced);
        status = BZ2_bzDecompress(&stream);
        const std::uint64_t now = out.size() - stream.avail_out;
        if (status == BZ_OK && now == produced && stream.avail_in == 0) status = BZ_DATA_ERROR;
        produced = now;
      }
      BZ2_bzDecompressEnd(&stream);
      if (status != BZ_STREAM_END || produced != declared)
        Fail(r.start, context,
             "bz2: expected a stream of " + std::to_string(declared) + " bytes (size), got " +
                 (status == BZ_STREAM_END ? std::to_string(produced) + " bytes"
                                          : "a corrupt or truncated stream"));
      out.resize(produced);
      return out;
    }
    if (compression == "lz4") {
      // LZ4 cannot expand data by more than 255 times (one length byte per 255 bytes of a
      // match): a larger size is a lie, refused before rosbag allocates it.
      if (declared > 256 * std::uint64_t{r.data_len} + 65536)
        Fail(r.start, context,
             "size: " + std::to_string(declared) + " bytes cannot come from " +
                 std::to_string(r.data_len) + " bytes of lz4");
      out.resize(declared);
      unsigned int produced = declared;
      const int status =
          roslz4_buffToBuffDecompress(const_cast<char*>(reinterpret_cast<const char*>(r.data)),
                                      r.data_len, reinterpret_cast<char*>(out.data()), &produced);
      if (status != ROSLZ4_OK || produced != declared)
        Fail(r.start, context,
             "lz4: expected a roslz4 stream of " + std::to_string(declared) + " bytes (size)");
      return out;
    }
    Fail(r.start, context,
         "compression: expected none, bz2 or lz4, got '" + EscapeNonPrintable(compression) + "'");
  }

  std::string path_;
  std::map<std::uint32_t, std::string> types_;  // connection -> message type
};

}  // namespace

void CheckRos1BagStructure(const std::string& path) { BagChecker(path).Check(); }

}  // namespace lkcalib
