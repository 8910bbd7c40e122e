// runs.csv as the runs finish: in run order whatever order they finish in,
// and a resumed study's old rows copied into their places.
#include "studies/runs_table.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace labrador::studies {
namespace {

std::string lines_of(const RunsTable& t) {
  std::string out;
  t.read_lines([&](std::string_view line) { (out += line) += '\n'; });
  return out;
}

TEST(RunsTable, RowsAreInRunOrderWhateverOrderTheyFinishIn) {
  RunsTable t("run,x", 5);
  t.add(2, "3,c");
  t.add(0, "1,a");
  EXPECT_EQ(lines_of(t), "run,x\n1,a\n3,c\n") << "an unfinished run is left out, the rows after it kept";
  t.add(4, "5,e");
  t.add(1, "2,b");
  t.add(3, "4,d");
  EXPECT_EQ(lines_of(t), "run,x\n1,a\n2,b\n3,c\n4,d\n5,e\n");
  EXPECT_EQ(lines_of(t), "run,x\n1,a\n2,b\n3,c\n4,d\n5,e\n") << "reading leaves the table as it was";
}

TEST(RunsTable, AResumedTablesOldRowsTakeTheirPlacesVerbatim) {
  const std::filesystem::path file = std::filesystem::temp_directory_path() / "labrador-runs-table-test.csv";
  std::ofstream(file, std::ios::binary) << "run,x\n1,a\n3,c-as-it-was\n";
  RunsTable t("run,x", 4);
  t.resume_from(file, {1, 0, 1, 0});
  EXPECT_EQ(lines_of(t), "run,x\n1,a\n3,c-as-it-was\n");
  t.add(3, "4,d");
  EXPECT_EQ(lines_of(t), "run,x\n1,a\n3,c-as-it-was\n4,d\n");
  t.add(1, "2,b");
  EXPECT_EQ(lines_of(t), "run,x\n1,a\n2,b\n3,c-as-it-was\n4,d\n");
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace labrador::studies
