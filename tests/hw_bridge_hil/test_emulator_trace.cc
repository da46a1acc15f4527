#include "csb/robot_emulator/emulator_trace.h"

#include <unistd.h>

#include <gtest/gtest.h>

#include "trace_csv.h"
#include "temp_path.h"

namespace csb::robot_emulator {
namespace {

TEST(EmulatorTrace, KeepsItsCapacityAndWritesCsvTheHilTestReads) {
  EmulatorTrace trace(2);
  TraceRow row;
  row.time_us = 1000;
  row.applied_torque[kLeftKneeMotor] = 42.5f;
  row.pelvis_position[2] = 1.1f;
  trace.Record(row);
  row.time_us = 1500;
  trace.Record(row);
  trace.Record(row);
  EXPECT_EQ(trace.size(), 2u);
  EXPECT_EQ(trace.dropped(), 1u);
  const std::string path = csb::test::TempPath("trace.csv");
  std::string error;
  ASSERT_TRUE(trace.WriteCsv(path, &error)) << error;
  hil::TraceTable table;
  ASSERT_TRUE(hil::ReadTraceCsv(path, &table, &error)) << error;
  ASSERT_EQ(table.rows.size(), 2u);
  EXPECT_NEAR(table.rows[1][table.Column("time_us")], 1500, 1e-9);
  EXPECT_NEAR(table.rows[0][table.Column("applied_left_knee_motor")], 42.5, 1e-4);
  EXPECT_NEAR(table.rows[0][table.Column("pelvis_z")], 1.1, 1e-6);
  unlink(path.c_str());
}

}  // namespace
}  // namespace csb::robot_emulator
