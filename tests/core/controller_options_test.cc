// The one check of controller options and gains that every reader calls:
// each broken field is named, with what is wrong.
#include "core/controller.h"

#include <cmath>

#include <gtest/gtest.h>

namespace twbmr {
namespace {

std::string KeyOf(const ControllerOptions& c) {
  std::string key, error;
  return c.IsValid(&key, &error) ? "" : key;
}

TEST(ControllerOptions, NamesTheFieldThatMakesNoController) {
  ControllerOptions c;
  EXPECT_EQ(KeyOf(c), "");
  ControllerOptions e = c;
  e.eps = 0;
  EXPECT_EQ(KeyOf(e), "eps");
  ControllerOptions q = c;
  q.q1 = 7, q.p1 = 5;  // odd, but q1 >= p1
  EXPECT_EQ(KeyOf(q), "q1");
  q.q1 = 4;
  EXPECT_EQ(KeyOf(q), "q1");
  ControllerOptions b = c;
  b.boundary_layer = -0.1;
  EXPECT_EQ(KeyOf(b), "boundary_layer");
  ControllerOptions t = c;
  t.torque_limit = 0.0;
  EXPECT_EQ(KeyOf(t), "torque_limit");
  // 500 Hz is the Nyquist rate of 1 ms: a cutoff there is refused, below it not.
  ControllerOptions f = c;
  f.lowpass[kV] = 500;
  std::string key, error;
  EXPECT_FALSE(f.IsValid(&key, &error));
  EXPECT_EQ(key, "lowpass.v");
  EXPECT_NE(error.find("Nyquist rate 1/(2 Ts) = 500 Hz"), std::string::npos) << error;
  f.lowpass[kV] = 499;
  EXPECT_EQ(KeyOf(f), "");
  f.Ts = 0.002;  // now 250 Hz
  EXPECT_EQ(KeyOf(f), "lowpass.v");
}

TEST(Gains, AreFiniteAndNotNegative) {
  Gains g{0.72, 3.3, 0.0125, 0.012, 3.4, 0.0157, 2.07, 11.8, 1.04, 1.28, 14.6, 0.138, 0.14};
  std::string key, error;
  EXPECT_TRUE(g.IsValid(&key, &error));
  g.k3 = -1;
  EXPECT_FALSE(g.IsValid(&key, &error));
  EXPECT_EQ(key, "k3");
  EXPECT_EQ(error, "must be a finite number >= 0, got -1");
  g.k3 = 1;
  g.zeta = std::nan("");
  EXPECT_FALSE(g.IsValid(&key, &error));
  EXPECT_EQ(key, "zeta");
}

}  // namespace
}  // namespace twbmr
