#include <CppUTest/TestHarness.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "coopnav/telemetry/csv_writer.hpp"

using coopnav::telemetry::CsvWriter;

TEST_GROUP(CsvWriter){};

TEST(CsvWriter, WritesHeaderAndRows) {
  CsvWriter c({"t_s", "x_m"});
  c.row({0.5, -1.25});
  c.row({1.0, std::nan("")});
  LONGS_EQUAL(2, c.rows());
  STRCMP_EQUAL("t_s,x_m\r\n0.5,-1.25\r\n1,nan\r\n", c.str().c_str());
}

TEST(CsvWriter, QuotesHeaderFieldsThatNeedIt) {
  CsvWriter c({"a,b", "say \"hi\""});
  STRCMP_EQUAL("\"a,b\",\"say \"\"hi\"\"\"\r\n", c.str().c_str());
}

TEST(CsvWriter, RejectsRowsOfTheWrongWidth) {
  CsvWriter c({"a", "b"});
  CHECK_THROWS(std::invalid_argument, c.row({1.0}));
  CHECK_THROWS(std::invalid_argument, c.row({1.0, 2.0, 3.0}));
  LONGS_EQUAL(0, c.rows());
}

TEST(CsvWriter, WritesFilesAndNamesUnwritablePaths) {
  const std::string path = "/tmp/coopnav_test_csv_writer.csv";
  coopnav::telemetry::write_text_file(path, "a\r\n1\r\n");
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  STRCMP_EQUAL("a\r\n1\r\n", s.str().c_str());
  std::remove(path.c_str());
  try {
    coopnav::telemetry::write_text_file("/nonexistent_dir/x.csv", "a");
    FAIL("no exception");
  } catch (const std::runtime_error& e) {
    CHECK(std::string(e.what()).find("/nonexistent_dir/x.csv") != std::string::npos);
  }
}
