#include "csb/qp/qp_status.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace csb::qp {
namespace {

TEST(QpStatus, EveryStatusHasItsOwnName) {
  const QpStatus all[] = {QpStatus::kSolved, QpStatus::kIterationLimit, QpStatus::kInfeasible,
                          QpStatus::kInvalidInput, QpStatus::kNotConvex};
  std::set<std::string> names;
  for (QpStatus s : all) names.insert(ToString(s));
  EXPECT_EQ(names.size(), 5u);
  EXPECT_EQ(std::string(ToString(QpStatus::kIterationLimit)), "iteration_limit");
}

}  // namespace
}  // namespace csb::qp
