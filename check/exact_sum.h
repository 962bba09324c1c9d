// An exact sum of doubles: every addend is kept to its last bit in one integer in units of
// 2^-1074 (the smallest subnormal), so that the sum does not depend on the order or the grouping
// of its terms, and is rounded once, to nearest, when read. The merge of partial statistics uses it
// (check/term_stats.h): a sweep cut into shards and merged gives the same bias statistic as the
// sweep in one piece. Non-finite addends are summed apart, as IEEE arithmetic sums them.
#pragma once

#include <boost/multiprecision/cpp_int.hpp>

#include <string>

namespace pbrcheck::check {

class ExactSum {
 public:
  ExactSum& operator+=(double x);
  ExactSum& operator+=(const ExactSum& other);
  // The sum rounded to the nearest double (ties to even; a sum past the double range is +-inf).
  double value() const;
  bool zero() const { return units_.is_zero() && special_ == 0.0; }

  // A text that reads back to the same sum: "0", "-0x1f3ap-1062" (-0x1f3a x 2^-1062: the hex
  // digits counted from the unit 2^-1074, without zeros at either end), or a non-finite sum
  // ("inf", "-inf", "nan").
  std::string text() const;
  // std::invalid_argument for a text that is none of those, or has bits below 2^-1074.
  static ExactSum fromText(const std::string& text);

  friend bool operator==(const ExactSum&, const ExactSum&) = default;

 private:
  boost::multiprecision::cpp_int units_;  // the finite addends, in units of 2^-1074
  double special_ = 0.0;                  // the sum of the non-finite addends (inf, -inf, nan)
  bool has_special_ = false;
};

}  // namespace pbrcheck::check
