// coopnav/telemetry/csv_writer.hpp — CSV (RFC 4180) with a fixed header:
// every row must have as many fields as the header (std::invalid_argument
// otherwise). Numbers with 10 significant digits, non-finite as "nan"/"inf".
//
// NOT real-time code: builds a std::string (allocates). O(output size).
#pragma once

#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

namespace coopnav::telemetry {

class CsvWriter {
 public:
  explicit CsvWriter(std::vector<std::string> header);
  void row(std::initializer_list<double> values);
  void row(const std::vector<double>& values);
  std::size_t rows() const noexcept { return rows_; }
  const std::string& str() const noexcept { return out_; }

 private:
  void append_field(std::string_view field, bool first);
  std::size_t columns_;
  std::size_t rows_ = 0;
  std::string out_;
};

// Writes `text` as the whole of `path`, never half of it (a temporary file
// renamed over it: common/file_replace.hpp); throws std::runtime_error naming
// the path on failure.
void write_text_file(const std::string& path, const std::string& text);

}  // namespace coopnav::telemetry
