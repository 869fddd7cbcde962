// libFuzzer target: the SCIP 2.0 reply reader and decoders (capture/scip2_protocol.h): the
// bytes a device sends, cut where the first byte says, through every decoder a reply can
// reach. These return false with an error; none may crash.
#include <algorithm>
#include <map>

#include "fuzz_common.h"
#include "lkcalib/capture/scip2_protocol.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  if (size == 0) return 0;
  namespace scip2 = lkcalib::scip2;
  const size_t cut = data[0] % size;
  const std::string bytes(reinterpret_cast<const char*>(data + 1), size - 1);
  scip2::ReplyReader reader;
  reader.Append(bytes.substr(0, cut));
  reader.NextFor("MD");
  reader.Append(bytes.substr(std::min(cut, bytes.size())));
  while (std::optional<scip2::Reply> reply = reader.Next()) {
    std::string error;
    scip2::CheckReply(*reply, true, &error);
    scip2::CheckReply(*reply, false, &error);
    std::map<std::string, std::string> values;
    if (scip2::ParseKeyValues(*reply, &values, &error)) {
      scip2::SensorParameters parameters;
      if (scip2::ParseParameters(values, &parameters, &error)) parameters.StepAngle(0);
    }
    for (int width : {2, 3}) {
      scip2::ScanData scan;
      scip2::ParseScan(*reply, width, -1, &scan, &error);
      scip2::ParseScan(*reply, width, 682, &scan, &error);
    }
    scip2::Decode(reply->echo, 3, &error);
  }
  return 0;
}
