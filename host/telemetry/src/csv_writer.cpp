#include "coopnav/telemetry/csv_writer.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "coopnav/common/file_replace.hpp"

namespace coopnav::telemetry {

CsvWriter::CsvWriter(std::vector<std::string> header) : columns_(header.size()) {
  if (header.empty()) throw std::invalid_argument("CsvWriter: empty header");
  for (std::size_t i = 0; i < header.size(); ++i) append_field(header[i], i == 0);
  out_ += "\r\n";
}

void CsvWriter::append_field(std::string_view field, bool first) {
  if (!first) out_ += ',';
  if (field.find_first_of(",\"\r\n") == std::string_view::npos) {
    out_ += field;
    return;
  }
  out_ += '"';
  for (const char c : field) {
    if (c == '"') out_ += '"';
    out_ += c;
  }
  out_ += '"';
}

void CsvWriter::row(std::initializer_list<double> values) { row(std::vector<double>(values)); }

void CsvWriter::row(const std::vector<double>& values) {
  if (values.size() != columns_)
    throw std::invalid_argument("CsvWriter: row has " + std::to_string(values.size()) + " fields, header has " +
                                std::to_string(columns_));
  for (std::size_t i = 0; i < values.size(); ++i) {
    char buf[32];
    const double v = values[i];
    if (std::isnan(v)) {
      std::snprintf(buf, sizeof buf, "nan");
    } else if (std::isinf(v)) {
      std::snprintf(buf, sizeof buf, v > 0 ? "inf" : "-inf");
    } else {
      std::snprintf(buf, sizeof buf, "%.10g", v);
    }
    append_field(buf, i == 0);
  }
  out_ += "\r\n";
  ++rows_;
}

void write_text_file(const std::string& path, const std::string& text) { replace_file_contents(path, text); }

}  // namespace coopnav::telemetry
