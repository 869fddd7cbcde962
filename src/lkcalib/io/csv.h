// The plain CSV of lkcalib's files and of `rostopic echo -p` (no quoting: fields split on
// ','; a trailing ',' is an empty last field): rows after a header, numbers checked.
#pragma once

#include <functional>
#include <istream>
#include <optional>
#include <string>
#include <vector>

namespace lkcalib {

std::vector<std::string> SplitCsvLine(const std::string& line);

// Calls `row` for each line of `in` after the one already read (the header): a trailing
// '\r' stripped, empty lines skipped; `line_number` counts from 2.
void ForEachCsvRow(
    std::istream& in,
    const std::function<void(const std::vector<std::string>& fields, int line_number)>& row);

// `text` as a finite number; empty gives nullopt when `empty_ok`. Otherwise an InputError
// "WHERE: NAME: expected a finite number[ or empty], got 'TEXT'".
std::optional<double> ParseCsvNumber(const std::string& text, const std::string& where,
                                     const std::string& name, bool empty_ok);

}  // namespace lkcalib
