#!/usr/bin/python3
"""Writes the rosbag2 sqlite3 fixtures of the importer's tests from an MCAP fixture.

The container is written by Python's own sqlite3 module in the tables rosbag2's sqlite3
storage plugin creates (rosbag2_storage_sqlite3, schema versions 1 and 4); the message
bytes are the CDR the npm serialiser wrote into tests/data/mcap/capture_unchunked.mcap
(make_mcap_fixtures.mjs), taken out of it with the MCAP reader below, written here from
the MCAP specification. Neither the container nor the payload comes from lkcalib's code,
so the C++ reader is checked against rosbag2's layout, not against itself. The outputs are
committed; CI needs nothing of this script.

    /usr/bin/python3 tests/data/rosbag2/make_db3_fixtures.py \\
        tests/data/mcap/capture_unchunked.mcap tests/data/rosbag2

Writes
    capture/           a split bag as `ros2 bag record -s sqlite3 --max-bag-duration ...
                       --compression-mode message --compression-format zstd` leaves it:
                       metadata.yaml (version 5) listing capture_0.db3 and capture_1.db3,
                       the messages split inside pose 0 (its last scan opens the second
                       file), each message's
                       data a zstd frame (the zstd command), schema version 4 (topics with
                       offered_qos_profiles and type_description_hash; schema, metadata and
                       message_definitions tables).
    eloquent_pose0.db3 pose 0 alone, uncompressed, in the first layout (Dashing/Eloquent:
                       topics without offered_qos_profiles, no schema table), no
                       metadata.yaml.

With --seed, one small .db3 of every message of the given MCAP instead (the fuzz seed
tests/fuzz/corpus/db3/tiny.db3, from tests/fuzz/corpus/mcap/tiny_unchunked.mcap):

    /usr/bin/python3 tests/data/rosbag2/make_db3_fixtures.py --seed \
        tests/fuzz/corpus/mcap/tiny_unchunked.mcap tests/fuzz/corpus/db3/tiny.db3
"""
import os
import sqlite3
import struct
import subprocess
import sys

MAGIC = b"\x89MCAP0\r\n"
QOS = ("- history: 3\n  depth: 0\n  reliability: 1\n  durability: 2\n  deadline:\n    sec: 0\n"
       "    nsec: 0\n  lifespan:\n    sec: 0\n    nsec: 0\n  liveliness: 1\n"
       "  liveliness_lease_duration:\n    sec: 0\n    nsec: 0\n"
       "  avoid_ros_namespace_conventions: false")


def read_mcap(path):
    """(schemas, channels, messages) of an unchunked MCAP file's data section."""
    data = open(path, "rb").read()
    assert data[:8] == MAGIC, "not an MCAP file"
    pos, schemas, channels, messages = 8, {}, {}, []

    def string(buf, at):
        (n,) = struct.unpack_from("<I", buf, at)
        return buf[at + 4:at + 4 + n].decode(), at + 4 + n

    while pos + 9 <= len(data) and data[pos:pos + 8] != MAGIC:
        opcode = data[pos]
        (length,) = struct.unpack_from("<Q", data, pos + 1)
        body = data[pos + 9:pos + 9 + length]
        pos += 9 + length
        if opcode == 0x03:  # Schema
            (sid,) = struct.unpack_from("<H", body, 0)
            name, at = string(body, 2)
            encoding, at = string(body, at)
            (n,) = struct.unpack_from("<I", body, at)
            schemas[sid] = (name, encoding, body[at + 4:at + 4 + n].decode())
        elif opcode == 0x04:  # Channel
            cid, sid = struct.unpack_from("<HH", body, 0)
            topic, at = string(body, 4)
            encoding, at = string(body, at)
            channels[cid] = (topic, sid, encoding)
        elif opcode == 0x05:  # Message
            cid, _sequence, log_time, _publish = struct.unpack_from("<HIQQ", body, 0)
            messages.append((cid, log_time, body[22:]))
        elif opcode == 0x06:
            raise SystemExit("chunked MCAP: use capture_unchunked.mcap")
    return schemas, channels, messages


def zstd_frame(payload):
    """A frame declaring its size, as rosbag2's ZSTD_compress writes it."""
    return subprocess.run(["zstd", "-q", "-c", "-19", "--stream-size=%d" % len(payload)],
                          input=payload, check=True, stdout=subprocess.PIPE).stdout


def topics_of(schemas, channels):
    """[(id, topic, type, serialization_format, definition)] in channel order."""
    rows = []
    for index, (cid, (topic, sid, encoding)) in enumerate(sorted(channels.items()), start=1):
        name, _encoding, definition = schemas[sid]
        rows.append((index, cid, topic, name, encoding, definition))
    return rows


MESSAGES_TABLE = ("CREATE TABLE messages(id INTEGER PRIMARY KEY,topic_id INTEGER NOT NULL,"
                  "timestamp INTEGER NOT NULL, data BLOB NOT NULL);"
                  "CREATE INDEX timestamp_idx ON messages (timestamp ASC);")
# rosbag2_storage_sqlite3's tables: the first layout (Dashing/Eloquent) and schema version 4.
LAYOUTS = {
    1: "CREATE TABLE topics(id INTEGER PRIMARY KEY,name TEXT NOT NULL,type TEXT NOT NULL,"
       "serialization_format TEXT NOT NULL);" + MESSAGES_TABLE,
    4: "CREATE TABLE schema(schema_version INTEGER PRIMARY KEY,ros_distro TEXT NOT NULL);"
       "CREATE TABLE metadata(id INTEGER PRIMARY KEY,metadata_version INTEGER NOT NULL,"
       "metadata TEXT NOT NULL);"
       "CREATE TABLE topics(id INTEGER PRIMARY KEY,name TEXT NOT NULL,type TEXT NOT NULL,"
       "serialization_format TEXT NOT NULL,offered_qos_profiles TEXT NOT NULL,"
       "type_description_hash TEXT NOT NULL);"
       "CREATE TABLE message_definitions(id INTEGER PRIMARY KEY,topic_type TEXT NOT NULL,"
       "encoding TEXT NOT NULL,encoded_message_definition TEXT NOT NULL,"
       "type_description_hash TEXT NOT NULL);" + MESSAGES_TABLE,
}


def write_db3(path, topics, messages, layout, compress=False):
    if os.path.exists(path):
        os.remove(path)
    db = sqlite3.connect(path)
    db.executescript(LAYOUTS[layout])
    if layout == 4:
        db.execute("INSERT INTO schema VALUES (4, 'humble')")
    ids = {}
    for index, cid, topic, name, encoding, definition in topics:
        ids[cid] = index
        if layout == 1:
            db.execute("INSERT INTO topics VALUES (?, ?, ?, ?)", (index, topic, name, encoding))
        else:
            db.execute("INSERT INTO topics VALUES (?, ?, ?, ?, ?, '')",
                       (index, topic, name, encoding, QOS))
            db.execute("INSERT INTO message_definitions VALUES (?, ?, 'ros2msg', ?, '')",
                       (index, name, definition))
    for cid, time, payload in messages:
        db.execute("INSERT INTO messages(topic_id, timestamp, data) VALUES (?, ?, ?)",
                   (ids[cid], time, zstd_frame(payload) if compress else payload))
    db.commit()
    db.execute("VACUUM")
    db.close()


def main():
    if sys.argv[1] == "--seed":
        schemas, channels, messages = read_mcap(sys.argv[2])
        write_db3(sys.argv[3], topics_of(schemas, channels), messages, 1)
        return
    mcap, out = sys.argv[1], sys.argv[2]
    schemas, channels, messages = read_mcap(mcap)
    topics = topics_of(schemas, channels)
    messages.sort(key=lambda m: m[1])
    folder = os.path.join(out, "capture")
    os.makedirs(folder, exist_ok=True)
    half = len(messages) // 2 - 1  # pose 0's last scan opens the second file
    parts = [messages[:half], messages[half:]]
    for k, part in enumerate(parts):
        write_db3(os.path.join(folder, f"capture_{k}.db3"), topics, part, 4, compress=True)
    start = messages[0][1]
    duration = messages[-1][1] - start
    with open(os.path.join(folder, "metadata.yaml"), "w") as f:
        f.write("rosbag2_bagfile_information:\n  version: 5\n  storage_identifier: sqlite3\n")
        f.write("  duration:\n    nanoseconds: %d\n" % duration)
        f.write("  starting_time:\n    nanoseconds_since_epoch: %d\n" % start)
        f.write("  message_count: %d\n  topics_with_message_count:\n" % len(messages))
        for _index, cid, topic, name, encoding, _definition in topics:
            count = sum(1 for m in messages if m[0] == cid)
            f.write("    - topic_metadata:\n        name: %s\n        type: %s\n"
                    "        serialization_format: %s\n        offered_qos_profiles: %s\n"
                    "      message_count: %d\n" % (topic, name, encoding, '"' +
                                                   QOS.replace("\n", "\\n") + '"', count))
        f.write("  compression_format: zstd\n  compression_mode: MESSAGE\n")
        f.write("  relative_file_paths:\n")
        for k in range(len(parts)):
            f.write("    - capture_%d.db3\n" % k)
        f.write("  files:\n")
        for k, part in enumerate(parts):
            f.write("    - path: capture_%d.db3\n      starting_time:\n"
                    "        nanoseconds_since_epoch: %d\n      duration:\n"
                    "        nanoseconds: %d\n      message_count: %d\n"
                    % (k, part[0][1], part[-1][1] - part[0][1], len(part)))
    # Pose 0: the messages before the gap to pose 1 (poses are 3.5 s apart).
    pose0 = [m for m in messages if m[1] < start + 1_750_000_000]
    write_db3(os.path.join(out, "eloquent_pose0.db3"), topics, pose0, 1)
    print("wrote %s (%d messages in 2 files) and eloquent_pose0.db3 (%d)"
          % (folder, len(messages), len(pose0)))


if __name__ == "__main__":
    main()
