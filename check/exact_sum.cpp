#include "check/exact_sum.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <iterator>
#include <stdexcept>
#include <vector>

namespace pbrcheck::check {
namespace {

constexpr int kUnitExponent = -1074;  // the addends' common unit, 2^-1074
using boost::multiprecision::cpp_int;

}  // namespace

ExactSum& ExactSum::operator+=(double x) {
  if (!std::isfinite(x)) {
    special_ = has_special_ ? special_ + x : x;
    has_special_ = true;
    return *this;
  }
  if (x == 0.0) return *this;
  // x = m 2^(e - 53) with an integer |m| < 2^53 (frexp's fraction scaled), e - 53 >= -1074.
  int e = 0;
  const double fraction = std::frexp(x, &e);
  int shift = e - 53 - kUnitExponent;
  auto m = static_cast<int64_t>(std::ldexp(fraction, 53));
  if (shift < 0) {  // a subnormal: m has trailing zeros below the unit
    m >>= -shift;
    shift = 0;
  }
  cpp_int term = m;
  units_ += term << shift;
  return *this;
}

ExactSum& ExactSum::operator+=(const ExactSum& other) {
  units_ += other.units_;
  if (other.has_special_) {
    special_ = has_special_ ? special_ + other.special_ : other.special_;
    has_special_ = true;
  }
  return *this;
}

double ExactSum::value() const {
  if (has_special_) return special_;
  if (units_.is_zero()) return 0.0;
  const bool negative = units_.sign() < 0;
  const cpp_int magnitude = negative ? cpp_int(-units_) : units_;
  // The top 64 bits, with every bit below them folded into the last one (a sticky bit): the
  // conversion to double then rounds as the exact value would (there are 11 bits below the 53).
  const auto top = static_cast<int>(boost::multiprecision::msb(magnitude));
  const int drop = std::max(0, top - 63);
  cpp_int high = magnitude >> drop;
  if (drop > 0 && (high << drop) != magnitude) high |= 1;
  const double rounded = static_cast<double>(static_cast<uint64_t>(high));
  const double out = std::ldexp(rounded, drop + kUnitExponent);
  return negative ? -out : out;
}

std::string ExactSum::text() const {
  if (has_special_) return std::isnan(special_) ? "nan" : (special_ > 0 ? "inf" : "-inf");
  if (units_.is_zero()) return "0";
  const bool negative = units_.sign() < 0;
  const cpp_int magnitude = negative ? cpp_int(-units_) : units_;
  // Hexadecimal digits from 32-bit words, most significant first (cpp_int's own str() trips
  // GCC 12's -Wrestrict), without the zero digits at either end: 0xDIGITSpE is DIGITS x 2^E.
  std::vector<uint32_t> words;
  boost::multiprecision::export_bits(magnitude, std::back_inserter(words), 32);
  std::string digits;
  for (const uint32_t w : words) {
    char buffer[9];
    std::snprintf(buffer, sizeof buffer, "%08x", w);
    digits.append(buffer);
  }
  digits.erase(0, digits.find_first_not_of('0'));
  const size_t last = digits.find_last_not_of('0');
  const int exponent = kUnitExponent + 4 * static_cast<int>(digits.size() - 1 - last);
  digits.erase(last + 1);
  std::string out(negative ? "-0x" : "0x");
  out.append(digits).append("p").append(std::to_string(exponent));
  return out;
}

ExactSum ExactSum::fromText(const std::string& text) {
  ExactSum s;
  if (text == "0") return s;
  if (text == "inf" || text == "-inf" || text == "nan") {
    s.has_special_ = true;
    s.special_ = text == "nan" ? NAN : (text == "inf" ? INFINITY : -INFINITY);
    return s;
  }
  auto refuse = [&]() -> ExactSum {
    throw std::invalid_argument(std::string("not an exact sum: \"").append(text).append("\""));
  };
  const bool negative = text.rfind('-', 0) == 0;
  const size_t start = negative ? 3 : 2, p = text.find('p');
  if (text.compare(negative ? 1 : 0, 2, "0x") != 0 || p == std::string::npos || p <= start)
    return refuse();
  const std::string digits = text.substr(start, p - start), power = text.substr(p + 1);
  const std::string number = power.substr(!power.empty() && power[0] == '-' ? 1 : 0);
  if (digits.empty() || digits.find_first_not_of("0123456789abcdef") != std::string::npos ||
      number.empty() || number.size() > 5 ||
      number.find_first_not_of("0123456789") != std::string::npos)
    return refuse();
  const int exponent = std::stoi(power);
  if (exponent < kUnitExponent || exponent > 1024) return refuse();
  std::vector<uint32_t> words;
  for (size_t end = digits.size(); end > 0; end -= std::min<size_t>(end, 8)) {
    const size_t begin = end - std::min<size_t>(end, 8);
    words.insert(words.begin(),
                 static_cast<uint32_t>(std::stoul(digits.substr(begin, end - begin), nullptr, 16)));
  }
  boost::multiprecision::import_bits(s.units_, words.begin(), words.end(), 32);
  s.units_ <<= (exponent - kUnitExponent);
  if (negative) s.units_ = -s.units_;
  return s;
}

}  // namespace pbrcheck::check
