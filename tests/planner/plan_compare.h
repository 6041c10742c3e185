#pragma once
// Plan equality for the planner tests: everything a plan reports, NaN-aware for expected_value.

#include <gtest/gtest.h>

#include <cmath>

#include "planner/planner.h"

namespace rcrs::planner::testing {

inline void expect_same_plan(const Plan& a, const Plan& b) {
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.message, b.message);
  EXPECT_EQ(a.next_vertices(), b.next_vertices());
  ASSERT_EQ(a.agents.size(), b.agents.size());
  for (std::size_t j = 0; j < a.agents.size(); ++j) {
    EXPECT_EQ(a.agents[j].targets, b.agents[j].targets) << "agent " << j;
    EXPECT_EQ(a.agents[j].cluster, b.agents[j].cluster) << "agent " << j;
    EXPECT_EQ(a.agents[j].fallback, b.agents[j].fallback) << "agent " << j;
  }
  EXPECT_EQ(a.model_size.states, b.model_size.states);
  EXPECT_EQ(a.model_size.sweeps, b.model_size.sweeps);
  EXPECT_EQ(a.model_size.models, b.model_size.models);
  EXPECT_EQ(std::isnan(a.expected_value), std::isnan(b.expected_value));
  if (!std::isnan(a.expected_value)) {
    EXPECT_EQ(a.expected_value, b.expected_value);
  }
}

}  // namespace rcrs::planner::testing
