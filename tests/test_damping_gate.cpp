// The gate of local damping (host/damping_gate.hpp): closed while contacts are made or lost,
// open once the counts have held for the settle time, closed again by any change.
#include <gtest/gtest.h>

#include "host/damping_gate.hpp"

namespace cohdem {
namespace {

TEST(DampingGate, WithoutSettleTimeDampsFromTheStart) {
  DampingGate gate(0.3, 0.0);
  EXPECT_EQ(gate.initial(), 0.3);
  EXPECT_EQ(gate.update(0.0, 5, 7), 0.3);
  EXPECT_EQ(gate.update(0.1, 6, 7), 0.3);
}

TEST(DampingGate, OpensAfterTheNetworkHeldAndClosesOnAChange) {
  DampingGate gate(0.3, 2.0);
  EXPECT_EQ(gate.initial(), 0.0);
  EXPECT_EQ(gate.update(0.0, 5, 7), 0.0);
  EXPECT_EQ(gate.update(1.0, 5, 7), 0.0);
  EXPECT_EQ(gate.update(2.0, 5, 7), 0.3);   // held for the settle time
  EXPECT_EQ(gate.update(2.5, 5, 8), 0.0);   // a distant pair appeared
  EXPECT_EQ(gate.update(4.0, 5, 8), 0.0);
  EXPECT_EQ(gate.update(4.5, 5, 8), 0.3);
  EXPECT_EQ(gate.update(5.0, 4, 8), 0.0);   // a contact opened
}

}  // namespace
}  // namespace cohdem
