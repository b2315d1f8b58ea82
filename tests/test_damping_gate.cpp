// The gate of local damping (host/dynamics/damping_gate.hpp): closed while contacts are made or lost,
// open once the counts have held for the settle time, closed again by any change.
#include <gtest/gtest.h>

#include "host/dynamics/damping_gate.hpp"

namespace cohdem {
namespace {

TEST(DampingGate, WithoutSettleTimeDampsFromTheStart) {
  DampingGate gate(0.3, 0.0, 200);
  EXPECT_EQ(gate.initial(), 0.3);
  EXPECT_EQ(gate.update(0.0, 5, 7), 0.3);
  EXPECT_EQ(gate.update(0.1, 6, 7), 0.3);
}

TEST(DampingGate, OpensAfterTheNetworkHeldAndClosesOnAChange) {
  DampingGate gate(0.3, 2.0, 200);
  ASSERT_EQ(gate.band(), 2);
  EXPECT_EQ(gate.initial(), 0.0);
  EXPECT_EQ(gate.update(0.0, 50, 70), 0.0);
  EXPECT_EQ(gate.update(1.0, 50, 70), 0.0);
  EXPECT_EQ(gate.update(2.0, 50, 70), 0.3);  // held for the settle time
  EXPECT_EQ(gate.update(2.5, 52, 71), 0.0);  // three changes: more than the band
  EXPECT_EQ(gate.update(4.0, 52, 71), 0.0);
  EXPECT_EQ(gate.update(4.5, 52, 71), 0.3);
  EXPECT_EQ(gate.update(5.0, 49, 71), 0.0);  // three contacts opened
}

// A contact flickering across h = 0 in a ringing network does not hold the gate shut.
TEST(DampingGate, AFlickeringContactStaysWithinTheBand) {
  DampingGate gate(0.3, 2.0, 1400);
  ASSERT_EQ(gate.band(), 3);
  double lambda = 0.0;
  for (int k = 0; k <= 40; ++k) lambda = gate.update(0.1 * k, 2264 + k % 2, 2307);
  EXPECT_EQ(lambda, 0.3);
}

// Slow growth of the network, a contact at a time, eventually exceeds the band and closes it.
TEST(DampingGate, SteadyGrowthKeepsItClosed) {
  DampingGate gate(0.3, 2.0, 200);
  double lambda = 0.0;
  for (int k = 0; k <= 40; ++k) lambda = gate.update(0.1 * k, 50 + k / 3, 70 + k / 3);
  EXPECT_EQ(lambda, 0.0);
}

}  // namespace
}  // namespace cohdem
