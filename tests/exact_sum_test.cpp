// check/exact_sum.h: the sum of doubles kept exactly, so that it does not depend on the order or
// grouping of its terms (what makes merged shards equal the unsharded run), rounded once.
#include "check/exact_sum.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

namespace pbrcheck::check {
namespace {

std::vector<double> wideTerms(int n, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-300, 300);
  std::vector<double> out;
  for (int i = 0; i < n; ++i) out.push_back(std::ldexp(mantissa(rng), exponent(rng)));
  out.push_back(5e-324);  // a subnormal
  out.push_back(-0x1p-1060);
  return out;
}

TEST(ExactSum, TheSumDoesNotDependOnTheOrderOrTheGroupingOfItsTerms) {
  const std::vector<double> terms = wideTerms(5000, 7);
  ExactSum in_order;
  for (double x : terms) in_order += x;
  std::vector<double> shuffled = terms;
  std::shuffle(shuffled.begin(), shuffled.end(), std::mt19937(11));
  ExactSum groups[3], merged;
  for (size_t i = 0; i < shuffled.size(); ++i) groups[i % 3] += shuffled[i];
  merged += groups[2];
  merged += groups[0];
  merged += groups[1];
  EXPECT_EQ(in_order.value(), merged.value());
  EXPECT_EQ(in_order.text(), merged.text());
  // Plain double addition does depend on it: the property is not vacuous on these terms.
  double a = 0, b = 0;
  for (double x : terms) a += x;
  for (double x : shuffled) b += x;
  EXPECT_NE(a, b);
}

TEST(ExactSum, TheValueIsTheExactSumRoundedOnce) {
  ExactSum s;
  for (double x : {1e16, 1.0, -1e16}) s += x;  // in double: 0 (1e16 + 1 rounds to 1e16)
  EXPECT_EQ(s.value(), 1.0);
  ExactSum tiny;
  for (double x : {1.0, 1e-30, -1.0}) tiny += x;
  EXPECT_EQ(tiny.value(), 1e-30);
  ExactSum tie;  // 1 + 2^-53 is halfway between 1 and its successor: ties to even, 1
  tie += 1.0;
  tie += 0x1p-53;
  EXPECT_EQ(tie.value(), 1.0);
  tie += 0x1p-100;  // just above halfway: rounds up
  EXPECT_EQ(tie.value(), 1.0 + 0x1p-52);
  ExactSum negative;
  negative += -3.5;
  negative += 1.25;
  EXPECT_EQ(negative.value(), -2.25);
  EXPECT_EQ(ExactSum().value(), 0.0);
}

TEST(ExactSum, NonFiniteTermsSumAsIeeeArithmeticDoes) {
  ExactSum s;
  s += 1.0;
  s += INFINITY;
  EXPECT_EQ(s.value(), INFINITY);
  s += -INFINITY;
  EXPECT_TRUE(std::isnan(s.value()));
}

TEST(ExactSum, ItsTextReadsBackToTheSameSum) {
  std::vector<ExactSum> sums(4);
  for (double x : wideTerms(100, 3)) sums[0] += x;
  sums[1] += -0.1;
  sums[3] += -INFINITY;
  for (const auto& s : sums) {
    const ExactSum back = ExactSum::fromText(s.text());
    EXPECT_EQ(back.text(), s.text());
    EXPECT_EQ(back.value(), s.value());
  }
  EXPECT_EQ(ExactSum().text(), "0");
  ExactSum three;
  three += 3.0;
  EXPECT_EQ(three.text(),
            "0xcp-2");  // whole hex digits from the unit 2^-1074, no zeros at the ends
  EXPECT_EQ(ExactSum::fromText("0x1p-1073").value(), 0x1p-1073);
  EXPECT_EQ(ExactSum::fromText("-0x18p-4").value(), -1.5);
  for (const char* bad : {"", "0x", "12", "0x1p-1075", "0xgp-1074", "-0xp-1074", "infinity", "0x1p",
                          "0x1p-", "0x1p1x", "0x1p123456"})
    EXPECT_THROW(ExactSum::fromText(bad), std::invalid_argument) << bad;
}

}  // namespace
}  // namespace pbrcheck::check
