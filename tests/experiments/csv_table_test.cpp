#include "experiments/csv_table.h"

#include <gtest/gtest.h>

#include <sstream>
#include <stdexcept>

namespace rcrs::experiments {
namespace {

TEST(CsvTable, WritesHeaderAndRowsWithQuoting) {
  CsvTable t({"name", "value"});
  t.add_row({"plain", "1"});
  t.add_row({"with,comma", "say \"hi\""});
  std::ostringstream out;
  t.write(out);
  EXPECT_EQ(out.str(), "name,value\nplain,1\n\"with,comma\",\"say \"\"hi\"\"\"\n");
  const auto rows = parse_csv(out.str());
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[2], (std::vector<std::string>{"with,comma", "say \"hi\""}));
}

TEST(CsvTable, RejectsRowsOfTheWrongWidth) {
  CsvTable t({"a", "b"});
  EXPECT_THROW(t.add_row({"1"}), std::invalid_argument);
  EXPECT_THROW(CsvTable({}), std::invalid_argument);
}

TEST(CsvTable, NumberCells) {
  EXPECT_EQ(CsvTable::cell(0.5, 3), "0.5");
  EXPECT_EQ(CsvTable::cell(2.0 / 3.0, 3), "0.667");
  EXPECT_EQ(CsvTable::cell(static_cast<long long>(-12)), "-12");
}

}  // namespace
}  // namespace rcrs::experiments
