#include "lkcalib/import/rosbag2_sqlite.h"

#include <sqlite3.h>
#include <zstd.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>

#include "lkcalib/common/error.h"
#include "lkcalib/import/cdr_message.h"
#include "lkcalib/io/yaml_fields.h"

namespace lkcalib {
namespace {

namespace fs = std::filesystem;

constexpr char kSqliteMagic[16] = "SQLite format 3";    // and its NUL: the file's first 16 bytes
constexpr unsigned long long kMaxMessage = 1ull << 30;  // 1 GiB decompressed

// SQLite's URI form of a file name: '%', '?' and '#' escaped (sqlite.org/uri.html).
std::string FileUri(const std::string& path) {
  std::string uri = "file:";
  for (const char c : path) {
    if (c == '%' || c == '?' || c == '#') {
      static const char kHex[] = "0123456789ABCDEF";
      uri += '%';
      uri += kHex[(static_cast<unsigned char>(c) >> 4) & 0xF];
      uri += kHex[static_cast<unsigned char>(c) & 0xF];
    } else {
      uri += c;
    }
  }
  // Immutable: nothing (no -shm, no -wal) is created beside the file. A bag whose recorder
  // did not checkpoint its write-ahead log keeps messages in FILE-wal: then read-only
  // through the log, as rosbag2 itself reads it.
  std::error_code error;
  const bool log = std::filesystem::file_size(path + "-wal", error) > 0 && !error;
  return uri + (log ? "?mode=ro" : "?immutable=1");
}

std::string Text(sqlite3_stmt* statement, int column) {
  const unsigned char* text = sqlite3_column_text(statement, column);
  return text ? reinterpret_cast<const char*>(text) : "";
}

class Statement {
 public:
  Statement(sqlite3* db, const std::string& sql, const std::string& what) : db_(db) {
    if (sqlite3_prepare_v2(db, sql.c_str(), -1, &statement_, nullptr) != SQLITE_OK) {
      throw InputError(what + ": " + sqlite3_errmsg(db));
    }
  }
  ~Statement() { sqlite3_finalize(statement_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  // True at a row, false at the end; InputError (naming `what`) on a corrupt file.
  bool Step(const std::string& what) {
    const int status = sqlite3_step(statement_);
    if (status == SQLITE_ROW) return true;
    if (status == SQLITE_DONE) return false;
    throw InputError(what + ": " + sqlite3_errmsg(db_));
  }
  sqlite3_stmt* get() const { return statement_; }

 private:
  sqlite3* db_;
  sqlite3_stmt* statement_ = nullptr;
};

// One zstd frame, as rosbag2's message compression writes it (ZSTD_compress: the frame
// declares its size); a frame that does not is decoded as a stream. At most 1 GiB either way.
std::vector<std::uint8_t> DecompressZstd(const void* data, size_t size, const std::string& where) {
  const unsigned long long declared = ZSTD_getFrameContentSize(data, size);
  if (declared == ZSTD_CONTENTSIZE_ERROR)
    throw InputError(where + ": data: expected a zstd frame (compression_format zstd)");
  if (declared != ZSTD_CONTENTSIZE_UNKNOWN && declared > kMaxMessage)
    throw InputError(where + ": data: a zstd frame of more than 1 GiB");
  std::vector<std::uint8_t> out(declared == ZSTD_CONTENTSIZE_UNKNOWN
                                    ? std::min<size_t>(4 * size + 1024, kMaxMessage)
                                    : static_cast<size_t>(declared));
  ZSTD_DStream* stream = ZSTD_createDStream();
  ZSTD_inBuffer input{data, size, 0};
  ZSTD_outBuffer output{out.data(), out.size(), 0};
  size_t status = 1;
  while (status != 0) {
    if (output.pos == output.size) {
      if (out.size() >= kMaxMessage) break;
      out.resize(std::min<size_t>(2 * out.size(), kMaxMessage));
      output.dst = out.data();
      output.size = out.size();
    }
    const size_t before = output.pos;
    status = ZSTD_decompressStream(stream, &output, &input);
    if (ZSTD_isError(status) ||
        (status != 0 && input.pos == input.size && output.pos == before && output.pos < out.size()))
      break;
  }
  ZSTD_freeDStream(stream);
  if (status != 0 || input.pos != input.size ||
      (declared != ZSTD_CONTENTSIZE_UNKNOWN && output.pos != declared)) {
    throw InputError(where + ": data: zstd: " +
                     (ZSTD_isError(status) ? ZSTD_getErrorName(status)
                                           : "a truncated frame, or more than 1 GiB"));
  }
  out.resize(output.pos);
  return out;
}

struct TopicRow {
  std::string name, type, format;
};

// The bag's metadata.yaml: its files, in order, and whether each message is compressed.
struct BagMetadata {
  std::vector<std::string> files;
  bool compressed_messages = false;
};

BagMetadata ReadMetadata(const fs::path& yaml_path) {
  const std::string source = yaml_path.string();
  const YAML::Node root = LoadYamlFile(source);
  const YamlContext context(source, "");
  const YAML::Node info = context.Require(root, "", "rosbag2_bagfile_information");
  const std::string field = "rosbag2_bagfile_information";
  if (info["storage_identifier"]) {
    const std::string storage =
        context.String(info["storage_identifier"], field + ".storage_identifier");
    if (storage == "mcap")
      context.Fail(field + ".storage_identifier", "mcap: import the .mcap file with --mcap");
    if (storage != "sqlite3")
      context.Fail(field + ".storage_identifier", "expected sqlite3, got '" + storage + "'");
  }
  std::string format, mode;
  if (info["compression_format"])
    format = context.String(info["compression_format"], field + ".compression_format");
  if (info["compression_mode"])
    mode = context.String(info["compression_mode"], field + ".compression_mode");
  std::transform(mode.begin(), mode.end(), mode.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  BagMetadata metadata;
  if (!format.empty() || (!mode.empty() && mode != "none")) {
    if (mode == "file")
      context.Fail(field + ".compression_mode",
                   "file: the .db3 files are compressed whole; decompress them first (zstd -d "
                   "FILE.db3.zstd) and list the .db3 files, or import the .db3 file itself");
    if (mode != "message" || format != "zstd")
      context.Fail(
          field + ".compression_format",
          "expected zstd with compression_mode message, got '" + format + "' and '" + mode + "'");
    metadata.compressed_messages = true;
  }
  const YAML::Node files = context.Require(info, field, "relative_file_paths");
  if (!files.IsSequence() || files.size() == 0)
    context.Fail(field + ".relative_file_paths", "a list of the bag's .db3 files", files);
  const fs::path folder = yaml_path.parent_path();
  for (size_t i = 0; i < files.size(); ++i) {
    const fs::path listed =
        context.String(files[i], field + ".relative_file_paths[" + std::to_string(i) + "]");
    // Relative to the bag folder; early rosbag2 wrote the folder's own name in front.
    fs::path file = listed.is_absolute() ? listed : folder / listed;
    if (!fs::exists(file) && fs::exists(folder / listed.filename()))
      file = folder / listed.filename();
    if (!fs::exists(file))
      context.Fail(field + ".relative_file_paths[" + std::to_string(i) + "]",
                   "no such file: " + file.string());
    metadata.files.push_back(file.string());
  }
  return metadata;
}

}  // namespace

struct Rosbag2Sqlite::Database {
  std::string name;
  std::vector<std::uint8_t> bytes;  // an in-memory image, owned while the connection lives
  sqlite3* db = nullptr;
  std::map<std::int64_t, TopicRow> topics;

  ~Database() {
    if (db) sqlite3_close(db);
  }

  void Configure() {
    // The settings SQLite advises for database files from elsewhere (sqlite.org/security.html).
    sqlite3_db_config(db, SQLITE_DBCONFIG_DEFENSIVE, 1, nullptr);
    sqlite3_db_config(db, SQLITE_DBCONFIG_TRUSTED_SCHEMA, 0, nullptr);
    sqlite3_exec(db, "PRAGMA cell_size_check = ON; PRAGMA mmap_size = 0;", nullptr, nullptr,
                 nullptr);
    Statement query(db, "SELECT id, name, type, serialization_format FROM topics ORDER BY id",
                    name +
                        ": topics: expected rosbag2's table topics(id, name, type, "
                        "serialization_format)");
    while (query.Step(name + ": topics")) {
      TopicRow row{Text(query.get(), 1), Text(query.get(), 2), Text(query.get(), 3)};
      if (row.name.empty()) throw InputError(name + ": topics: a topic without a name");
      topics[sqlite3_column_int64(query.get(), 0)] = std::move(row);
    }
  }

  void OpenFile(const std::string& path) {
    name = path;
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path + ": cannot open the .db3 file");
    char magic[16] = {};
    in.read(magic, sizeof(magic));
    if (in.gcount() != sizeof(magic) || std::memcmp(magic, kSqliteMagic, sizeof(magic)) != 0)
      throw InputError(path + ": header: expected an SQLite 3 database (a rosbag2 .db3 file)");
    if (sqlite3_open_v2(FileUri(path).c_str(), &db, SQLITE_OPEN_READONLY | SQLITE_OPEN_URI,
                        nullptr) != SQLITE_OK) {
      throw InputError(path + ": " + (db ? sqlite3_errmsg(db) : "cannot open"));
    }
    Configure();
  }

  void OpenBytes(std::vector<std::uint8_t> image, const std::string& source) {
    name = source;
    bytes = std::move(image);
    if (bytes.size() < 16 || std::memcmp(bytes.data(), kSqliteMagic, 16) != 0)
      throw InputError(source + ": header: expected an SQLite 3 database (a rosbag2 .db3 file)");
    if (sqlite3_open_v2(":memory:", &db, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr) !=
        SQLITE_OK)
      throw InputError(source + ": cannot open an in-memory database");
    const int status =
        sqlite3_deserialize(db, "main", bytes.data(), static_cast<sqlite3_int64>(bytes.size()),
                            static_cast<sqlite3_int64>(bytes.size()), SQLITE_DESERIALIZE_READONLY);
    if (status != SQLITE_OK) throw InputError(source + ": " + sqlite3_errmsg(db));
    Configure();
  }
};

Rosbag2Sqlite::Rosbag2Sqlite(const std::string& path) : path_(path) {
  const fs::path given(path);
  std::error_code error;
  std::vector<std::string> files;
  if (fs::is_directory(given, error)) {
    const fs::path yaml = given / "metadata.yaml";
    if (!fs::exists(yaml))
      throw InputError(path + ": expected a rosbag2 folder with metadata.yaml, or a .db3 file");
    const BagMetadata metadata = ReadMetadata(yaml);
    files = metadata.files;
    compressed_messages_ = metadata.compressed_messages;
  } else if (given.extension() == ".yaml") {
    const BagMetadata metadata = ReadMetadata(given);
    files = metadata.files;
    compressed_messages_ = metadata.compressed_messages;
  } else {
    files = {path};
    const fs::path beside = given.parent_path() / "metadata.yaml";
    if (fs::exists(beside)) {
      const BagMetadata metadata = ReadMetadata(beside);
      for (const std::string& file : metadata.files) {
        if (fs::equivalent(file, given, error)) compressed_messages_ = metadata.compressed_messages;
      }
    }
  }
  for (const std::string& file : files) {
    databases_.push_back(std::make_unique<Database>());
    databases_.back()->OpenFile(file);
  }
}

Rosbag2Sqlite::Rosbag2Sqlite(std::vector<std::uint8_t> bytes, const std::string& name)
    : path_(name) {
  databases_.push_back(std::make_unique<Database>());
  databases_.back()->OpenBytes(std::move(bytes), name);
}

Rosbag2Sqlite::~Rosbag2Sqlite() = default;

std::vector<std::string> Rosbag2Sqlite::Files() const {
  std::vector<std::string> files;
  for (const auto& database : databases_) files.push_back(database->name);
  return files;
}

std::vector<TopicInfo> Rosbag2Sqlite::Topics() {
  std::vector<TopicInfo> topics;
  for (const auto& database : databases_) {
    for (const auto& entry : database->topics) {
      const TopicRow& row = entry.second;
      const std::string type = NormalisedType(row.type);
      const auto same = std::find_if(topics.begin(), topics.end(),
                                     [&](const TopicInfo& t) { return t.topic == row.name; });
      if (same == topics.end()) {
        topics.push_back({row.name, type});
      } else if (same->type != type) {
        throw InputError(database->name + ": topics: " + row.name + " is " + row.type +
                         " here and " + same->type + " in an earlier file of the bag");
      }
    }
  }
  return topics;
}

void Rosbag2Sqlite::Visit(const std::vector<std::string>& topics,
                          const std::function<void(const RecordedMessage&)>& visit) {
  for (const auto& database : databases_) {
    std::vector<std::int64_t> ids;
    for (const auto& [id, row] : database->topics) {
      if (std::find(topics.begin(), topics.end(), row.name) != topics.end()) ids.push_back(id);
    }
    if (ids.empty()) continue;
    std::string sql = "SELECT id, topic_id, timestamp, data FROM messages WHERE topic_id IN (";
    for (size_t i = 0; i < ids.size(); ++i) sql += i ? ", ?" : "?";
    sql += ") ORDER BY timestamp, id";
    const std::string what = database->name + ": messages";
    Statement query(database->db, sql,
                    what + ": expected rosbag2's table messages(id, topic_id, timestamp, data)");
    for (size_t i = 0; i < ids.size(); ++i)
      sqlite3_bind_int64(query.get(), static_cast<int>(i + 1), ids[i]);
    while (query.Step(what)) {
      sqlite3_stmt* row = query.get();
      const std::int64_t id = sqlite3_column_int64(row, 0);
      const TopicRow& topic = database->topics.at(sqlite3_column_int64(row, 1));
      const std::string where =
          database->name + ": message " + std::to_string(id) + " on " + topic.name;
      if (sqlite3_column_type(row, 2) != SQLITE_INTEGER)
        throw InputError(where + ": timestamp: expected an integer (ns)");
      const std::int64_t time = sqlite3_column_int64(row, 2);
      const void* blob = sqlite3_column_blob(row, 3);
      const size_t size = static_cast<size_t>(sqlite3_column_bytes(row, 3));
      if (sqlite3_column_type(row, 3) != SQLITE_BLOB && size > 0)
        throw InputError(where + ": data: expected a blob");
      std::vector<std::uint8_t> decompressed;
      const std::uint8_t* data = static_cast<const std::uint8_t*>(blob);
      size_t data_size = size;
      if (compressed_messages_) {
        decompressed = DecompressZstd(blob, size, where);
        data = decompressed.data();
        data_size = decompressed.size();
      }
      static const std::uint8_t kEmpty = 0;
      visit(CdrMessage(topic.name, topic.format, "topic serialization_format", time, where,
                       data ? data : &kEmpty, data_size));
    }
  }
}

}  // namespace lkcalib
