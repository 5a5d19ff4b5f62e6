// Table 2 has one definition: every logical UART is on one link, found by its id, at the rate the
// board files configure (hal::kUartRates).
#include "link/table2_links.h"

#include <gtest/gtest.h>

#include <string>

namespace bluefoot::sim {
namespace {

TEST(Table2Links, EveryUartIsFoundByIdAtTheFirmwaresRate) {
  for (int i = 0; i < static_cast<int>(hal::UartId::kCount); ++i) {
    const auto id = static_cast<hal::UartId>(i);
    const Table2Link& l = table2_link(id);
    EXPECT_TRUE(l.a_uart == id || l.b_uart == id) << i;
    EXPECT_EQ(l.baud_bps, hal::uart_baud_bps(id)) << i;
    EXPECT_GT(l.baud_bps, 0U) << i;
  }
}

TEST(Table2Links, LinksAreTheThesisPairs) {
  EXPECT_EQ(std::string(table2_link(hal::UartId::kServoBus).b), "servos");
  EXPECT_EQ(table2_link(hal::UartId::kServoBus).baud_bps, 1000000U);
  EXPECT_EQ(std::string(table2_link(hal::UartId::kGroundStation).b), "ground_station");
  EXPECT_EQ(table2_link(hal::UartId::kGroundStation).baud_bps, 57600U);
  // Both ends of the TM4C <-> RM48 pair name the same link.
  EXPECT_EQ(&table2_link(hal::UartId::kMotionBrain), &table2_link(hal::UartId::kLowerBrain));
  EXPECT_EQ(std::string(table2_link(hal::UartId::kUpperBrain).b), "odroid");
  EXPECT_EQ(table2_link(hal::UartId::kUpperBrain).baud_bps, 223400U);
}

}  // namespace
}  // namespace bluefoot::sim
