#include "io/config/decimal_range.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <optional>

namespace seasweep::io {
namespace {

// Integers up to 2^53 are exact doubles, and so are the powers of ten up to 1e22: a quotient of two
// such is the double nearest to the decimal it stands for (IEEE 754 division is correctly rounded).
constexpr std::int64_t kExactInteger = std::int64_t{1} << 53;
constexpr int kExactPowerOfTen = 22;

// value = units * 10^-places, with |units| <= 2^53.
struct Decimal {
  std::int64_t units = 0;
  int places = 0;
};

double power_of_ten(int p) {
  double x = 1.0;
  for (int i = 0; i < p; ++i) x *= 10.0;
  return x;
}

// a * 10^p if it stays within the exact integers.
std::optional<std::int64_t> scaled(std::int64_t a, int p) {
  for (int i = 0; i < p; ++i) {
    if (std::abs(a) > kExactInteger / 10) return std::nullopt;
    a *= 10;
  }
  return a;
}

// The shortest decimal that reads back as x (std::to_chars), as integer units and decimal places.
std::optional<Decimal> as_decimal(double x) {
  if (!std::isfinite(x)) return std::nullopt;
  char buf[40];
  const auto r = std::to_chars(buf, buf + sizeof buf, x, std::chars_format::scientific);
  const char* p = buf;
  const bool negative = *p == '-';
  if (negative) ++p;
  std::int64_t units = 0;
  int fraction_digits = 0;
  bool after_point = false;
  for (; p < r.ptr && *p != 'e'; ++p) {
    if (*p == '.') {
      after_point = true;
      continue;
    }
    units = units * 10 + (*p - '0');  // at most 17 digits: within int64
    if (after_point) ++fraction_digits;
  }
  const int exponent = std::atoi(p + 1);
  Decimal d{negative ? -units : units, fraction_digits - exponent};
  if (d.places < 0) {
    const auto u = scaled(d.units, -d.places);
    if (!u) return std::nullopt;
    d = {*u, 0};
  }
  if (std::abs(d.units) > kExactInteger || d.places > kExactPowerOfTen) return std::nullopt;
  return d;
}

// a and b in units of 10^-places, the larger of their places.
std::optional<std::pair<Decimal, Decimal>> common_places(Decimal a, Decimal b) {
  const int places = std::max(a.places, b.places);
  const auto ua = scaled(a.units, places - a.places), ub = scaled(b.units, places - b.places);
  if (!ua || !ub) return std::nullopt;
  return std::make_pair(Decimal{*ua, places}, Decimal{*ub, places});
}

// start + i step for i < n, all in units of 10^-places, if every value is an exact integer.
std::optional<std::vector<double>> decimal_values(std::int64_t start, std::int64_t step, long long n,
                                                  int places) {
  if (n < 1 || step < 0 || (n > 1 && step > kExactInteger / (n - 1))) return std::nullopt;
  if (std::abs(start) > kExactInteger || std::abs(start + step * (n - 1)) > kExactInteger)
    return std::nullopt;
  const double scale = power_of_ten(places);
  std::vector<double> v;
  for (long long i = 0; i < n; ++i) v.push_back(static_cast<double>(start + i * step) / scale);
  return v;
}

}  // namespace

std::vector<double> range_by_step(double start, double stop, double step) {
  const auto a = as_decimal(start), b = as_decimal(stop), s = as_decimal(step);
  if (a && b && s) {
    const auto ab = common_places(*a, *b);
    const auto as = ab ? common_places(ab->first, *s) : std::nullopt;
    const auto bs = as ? common_places(ab->second, *s) : std::nullopt;
    if (as && bs && as->second.units > 0) {
      const long long n = (bs->first.units - as->first.units) / as->second.units + 1;
      if (auto v = decimal_values(as->first.units, as->second.units, n, as->first.places)) return *v;
    }
  }
  // Binary inputs: the step's multiples, with the stop included against round-off.
  const long n = std::lround(std::floor((stop - start) / step + 1e-9)) + 1;
  std::vector<double> v;
  for (long i = 0; i < n; ++i) v.push_back(start + static_cast<double>(i) * step);
  return v;
}

std::vector<double> range_by_count(double start, double stop, long long count) {
  if (count == 1) return {start};
  const auto a = as_decimal(start), b = as_decimal(stop);
  const auto ab = a && b ? common_places(*a, *b) : std::nullopt;
  if (ab) {
    // The step is decimal if the span, in some finer unit 10^-(places + k), divides by count - 1.
    std::int64_t s = ab->first.units, e = ab->second.units;
    for (int places = ab->first.places; places <= kExactPowerOfTen; ++places) {
      if ((e - s) % (count - 1) == 0) {
        if (auto v = decimal_values(s, (e - s) / (count - 1), count, places)) return *v;
        break;
      }
      const auto s10 = scaled(s, 1), e10 = scaled(e, 1);
      if (!s10 || !e10) break;
      s = *s10;
      e = *e10;
    }
  }
  std::vector<double> v;
  for (long long i = 0; i < count; ++i) v.push_back(start + (stop - start) * i / (count - 1));
  return v;
}

}  // namespace seasweep::io
