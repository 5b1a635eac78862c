// CsvTrajectory, the CSV reader's errors (file, line, column), and the log CSV writer.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "blocks/primitives/constant_source.h"
#include "blocks/primitives/csv_table.h"
#include "blocks/primitives/csv_trajectory.h"
#include "blocks/primitives/log_sink.h"
#include "framework/context.h"
#include "framework/diagram_builder.h"
#include "framework/simulator.h"

namespace blocksim {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

class CsvTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("blocksim_csv_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string Write(const std::string& name, const std::string& text) {
    const std::string path = (dir_ / name).string();
    std::ofstream(path) << text;
    return path;
  }
  std::string ErrorOf(const std::string& path, std::vector<std::string> columns = {"q1", "q2"}) {
    try {
      CsvTrajectory trajectory(path, columns);
    } catch (const std::exception& e) {
      return e.what();
    }
    return "(no exception)";
  }
  std::filesystem::path dir_;
};

TEST_F(CsvTest, InterpolatesLinearlyAndHoldsOutside) {
  const std::string path = Write("ok.csv", "t, q1,q2\n0,0,10\n1,2,10\r\n\n3,4,4\n");
  CsvTrajectory trajectory(path, {"q2", "q1"});
  auto ctx = trajectory.CreateDefaultContext();
  auto at = [&](double t, const char* port) {
    ctx->set_time(t);
    return Vector(trajectory.EvalOutput(*ctx, port));
  };
  EXPECT_EQ(at(0.5, "y"), Vector((Vector(2) << 10, 1).finished()));
  EXPECT_EQ(at(2.0, "y"), Vector((Vector(2) << 7, 3).finished()));
  EXPECT_EQ(at(2.0, "dy"), Vector((Vector(2) << -3, 1).finished()));
  EXPECT_EQ(at(-1.0, "y"), Vector((Vector(2) << 10, 0).finished()));
  EXPECT_EQ(at(9.0, "y"), Vector((Vector(2) << 4, 4).finished()));
  EXPECT_EQ(at(9.0, "dy"), Vector::Zero(2));
}

TEST_F(CsvTest, MissingFileIsNamed) {
  EXPECT_THAT(ErrorOf((dir_ / "nope.csv").string()), AllOf(HasSubstr("nope.csv"), HasSubstr("cannot read")));
}

TEST_F(CsvTest, MissingColumnNamesFileAndColumns) {
  EXPECT_THAT(ErrorOf(Write("a.csv", "t,q1\n0,1\n")),
              AllOf(HasSubstr("a.csv"), HasSubstr("no column 'q2'"), HasSubstr("columns: t, q1")));
}

TEST_F(CsvTest, NonNumericCellNamesLineAndColumn) {
  EXPECT_THAT(ErrorOf(Write("b.csv", "t,q1,q2\n0,1,2\n0.1,abc,2\n")),
              AllOf(HasSubstr("b.csv' line 3, column 2 ('q1')"), HasSubstr("'abc'")));
}

TEST_F(CsvTest, NonIncreasingTimeNamesLine) {
  EXPECT_THAT(ErrorOf(Write("c.csv", "t,q1,q2\n0,1,2\n0.2,1,2\n0.2,1,2\n")),
              AllOf(HasSubstr("c.csv' line 4, column 1 ('t')"), HasSubstr("does not increase")));
}

TEST_F(CsvTest, EmptyFileAndNoRowsRejected) {
  EXPECT_THAT(ErrorOf(Write("d.csv", "")), AllOf(HasSubstr("d.csv"), HasSubstr("empty file")));
  EXPECT_THAT(ErrorOf(Write("e.csv", "t,q1,q2\n")), AllOf(HasSubstr("e.csv"), HasSubstr("no data rows")));
}

TEST_F(CsvTest, UnreadableFileIsNamed) {
  for (const std::string& path : {std::string("/nonexistent/q.csv"), dir_.string()}) {
    EXPECT_THAT([&] { ReadCsvTable(path); },
                ::testing::ThrowsMessage<std::invalid_argument>(
                    HasSubstr("cannot read CSV file '" + path + "'")));
  }
}

// A NUL byte inside a cell is not the end of its number.
TEST_F(CsvTest, NulByteInACellIsRejected) {
  EXPECT_THAT([] { ParseCsvTable("n.csv", std::string_view("t,q\n0,1\0x\n", 11)); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("'1\\x00x' is not a finite number")));
}

TEST_F(CsvTest, RaggedRowNamesLine) {
  EXPECT_THAT(ErrorOf(Write("f.csv", "t,q1,q2\n0,1\n")),
              AllOf(HasSubstr("f.csv' line 2"), HasSubstr("2 cells, but the header has 3")));
}

TEST_F(CsvTest, LogCsvHasHeaderAndFullPrecision) {
  DiagramBuilder b("logged");
  auto& src = b.AddSystem<ConstantSource>((Vector(2) << 1.0 / 3.0, -2.5).finished(), "src");
  auto& log = b.AddSystem<LogSink>(std::vector<std::string>{"a", "b"}, 0.5, "log");
  b.Connect(src.get_output_port("y"), log.get_input_port("u"));
  auto d = b.Build();
  Simulator sim(*d);
  sim.AdvanceTo(1.0);
  const std::string path = (dir_ / "log.csv").string();
  WriteCsv(path, {&log.GetLog(sim.get_context())});
  const CsvTable table = ReadCsvTable(path);
  EXPECT_EQ(table.header, (std::vector<std::string>{"t", "a", "b"}));
  ASSERT_EQ(table.num_rows(), 2u);
  EXPECT_EQ(table.columns[0][1], 0.5);
  EXPECT_EQ(table.columns[1][1], 1.0 / 3.0);  // round-trips exactly
  EXPECT_EQ(table.columns[2][0], -2.5);
}

TEST_F(CsvTest, LogWriterNamesUnwritablePath) {
  Log log;
  log.column_names = {"a"};
  EXPECT_THAT([&] { WriteCsv((dir_ / "missing_dir" / "x.csv").string(), {&log}); },
              ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("missing_dir")));
}

}  // namespace
}  // namespace blocksim
