#include "engine/section/green_function.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "engine/errors.hpp"
#include "engine/section/exp_e1.hpp"

namespace seasweep::engine {
namespace {

using cd = std::complex<double>;
constexpr double kPi = std::numbers::pi;
// The remainder varies on the scale 1/K; four Gauss points per sub-panel of K*length <= 1 keep the
// quadrature error below 1e-6 (4 and 8 points agree to 4 digits, docs/theory/frank-close-fit.md §4).
constexpr double kMaxWavePhasePerSubpanel = 1.0;
constexpr int kMaxSubpanels = 64;
// Beyond this many panel lengths from the image point the remainder is a smooth function along
// the panel and two Gauss points integrate it to about 1e-6 relative (fourth-order error (l/r3)^4/4320).
constexpr double kFarRatio = 4.0;

const GaussRule& two_point_rule() {
  static const GaussRule rule = gauss_legendre(2);
  return rule;
}

// The rule for the remainder from field point p: the caller's rule near the image, two points far.
const GaussRule& remainder_rule(const Panel& panel, Point2 p, const GaussRule& near_rule) {
  const double r3 = std::hypot(p.y - panel.mid.y, p.z + panel.mid.z);
  return r3 > kFarRatio * panel.length && near_rule.nodes.size() > 2 ? two_point_rule() : near_rule;
}

// Remainder pieces that share one evaluation of F = e^{-Z} E1(-Z).
struct RemainderPieces {
  double re_f;
  double im_f;
  cd wave;  // W = 2 pi i e^{-conj Z}
  double log_r3;
  double sign;  // sgn(y - eta)
};

RemainderPieces remainder_pieces(double k, Point2 p, Point2 q) {
  const double dy = p.y - q.y;
  const double x = k * std::abs(dy);
  const double v = -k * (p.z + q.z);
  const double decay = std::exp(-v);
  const double c = decay * std::cos(x);
  const double s = decay * std::sin(x);
  const cd f = exp_e1(cd{-v, x}, cd{c, s});     // e^w = e^{-V} e^{iX}
  const cd wave{2.0 * kPi * s, 2.0 * kPi * c};  // 2 pi i e^{-V} e^{-iX}
  const double dz = p.z + q.z;
  return {f.real(), f.imag(), wave, 0.5 * std::log(dy * dy + dz * dz),
          dy > 0.0 ? 1.0 : (dy < 0.0 ? -1.0 : 0.0)};
}

int subpanel_count(double k, double length) {
  if (!std::isfinite(k)) return 1;
  return std::clamp(static_cast<int>(std::ceil(k * length / kMaxWavePhasePerSubpanel)), 1, kMaxSubpanels);
}

Point2 reflect(Point2 p) { return {p.y, -p.z}; }

// 1/z written out: std::complex division goes through the NaN-safe __divdc3.
cd inverse(cd z) {
  const double scale = 1.0 / std::norm(z);
  return {z.real() * scale, -z.imag() * scale};
}

// Calls node(q, weight) at every quadrature node of the panel's wave remainder: the rule of
// remainder_rule() on each of subpanel_count() equal subpanels.
template <class Node>
void for_each_remainder_node(const Panel& panel, Point2 p, double k, const GaussRule& rule, Node node) {
  const GaussRule& used = remainder_rule(panel, p, rule);
  const int sub = subpanel_count(k, panel.length);
  const double half = 0.5 * panel.length / sub;
  for (int m = 0; m < sub; ++m) {
    const double centre = (2.0 * m + 1.0) * half;
    for (std::size_t g = 0; g < used.nodes.size(); ++g) {
      const double arc = centre + half * used.nodes[g];
      node(Point2{panel.start.y + arc * panel.tangent.y, panel.start.z + arc * panel.tangent.z},
           half * used.weights[g]);
    }
  }
}

}  // namespace

GaussRule gauss_legendre(int points) {
  if (points < 1) throw ModelError("gauss_points", "must be >= 1");
  GaussRule rule;
  rule.nodes.resize(static_cast<std::size_t>(points));
  rule.weights.resize(static_cast<std::size_t>(points));
  for (int i = 0; i < points; ++i) {
    double x = std::cos(kPi * (i + 0.75) / (points + 0.5));  // Newton start (Abramowitz & Stegun 22.16)
    double dp = 1.0;
    for (int iteration = 0; iteration < 100; ++iteration) {
      double p0 = 1.0;
      double p1 = x;
      for (int n = 2; n <= points; ++n) {
        const double p2 = ((2.0 * n - 1.0) * x * p1 - (n - 1.0) * p0) / n;
        p0 = p1;
        p1 = p2;
      }
      if (points == 1) p0 = 1.0;
      dp = points * (x * p1 - p0) / (x * x - 1.0);
      const double step = p1 / dp;
      x -= step;
      if (std::abs(step) < 1e-16) break;
    }
    rule.nodes[static_cast<std::size_t>(i)] = x;
    rule.weights[static_cast<std::size_t>(i)] = 2.0 / ((1.0 - x * x) * dp * dp);
  }
  return rule;
}

std::complex<double> green_function(double k, Point2 p, Point2 q) {
  // docs/theory/frank-close-fit.md §2, boxed form: G = ln r1 - ln r3 - 2 Re F + W.
  const RemainderPieces w = remainder_pieces(k, p, q);
  const double r1 = std::hypot(p.y - q.y, p.z - q.z);
  return std::log(r1) - w.log_r3 - 2.0 * w.re_f + w.wave;
}

WaveRemainder wave_remainder(double k, Point2 p, Point2 q) {
  const RemainderPieces w = remainder_pieces(k, p, q);
  WaveRemainder out;
  out.value = -2.0 * w.log_r3 - 2.0 * w.re_f + w.wave;
  out.dy = 2.0 * k * w.sign * w.im_f + k * w.sign * cd{w.wave.imag(), -w.wave.real()};  // -i K s W
  out.dz = -2.0 * k * w.re_f + k * w.wave;
  return out;
}

LogIntegral log_segment_integral(const Panel& panel, Point2 p, bool principal_value) {
  const double ry = p.y - panel.start.y;
  const double rz = p.z - panel.start.z;
  // nu: the tangent turned by +90 degrees (the formulas hold for either unit normal).
  const Point2 nu{-panel.tangent.z, panel.tangent.y};
  const double s = ry * panel.tangent.y + rz * panel.tangent.z;
  const double h = ry * nu.y + rz * nu.z;
  const double u1 = -s;
  const double u2 = panel.length - s;
  const double q1 = u1 * u1 + h * h;
  const double q2 = u2 * u2 + h * h;
  // Angle subtended by the panel, arctan(u2/h) - arctan(u1/h), continuous through h = 0 off the panel.
  const double angle = std::atan2(h * (u2 - u1), h * h + u1 * u2);
  const auto u_log = [](double u, double q) { return u == 0.0 ? 0.0 : 0.5 * u * std::log(q); };
  LogIntegral out;
  out.value = u_log(u2, q2) - u_log(u1, q1) - (u2 - u1) + h * angle;
  const double along = -0.5 * std::log(q2 / q1);
  const double across = principal_value ? 0.0 : angle;
  out.dy = along * panel.tangent.y + across * nu.y;
  out.dz = along * panel.tangent.z + across * nu.z;
  return out;
}

SourceIntegral source_panel_integral(const Panel& panel, Point2 p, double k, const GaussRule& rule,
                                     bool self_term) {
  const LogIntegral direct = log_segment_integral(panel, p, self_term);
  const LogIntegral image = log_segment_integral(panel, reflect(p));  // ln r3 at the reflected field point
  SourceIntegral out;
  if (!std::isfinite(k)) {  // high-frequency limit: G = ln r1 - ln r3
    out.value = direct.value - image.value;
    out.dy = direct.dy - image.dy;
    out.dz = direct.dz + image.dz;
    return out;
  }
  out.value = direct.value + image.value;
  out.dy = direct.dy + image.dy;
  out.dz = direct.dz - image.dz;
  for_each_remainder_node(panel, p, k, rule, [&](Point2 q, double weight) {
    const WaveRemainder r = wave_remainder(k, p, q);
    out.value += weight * r.value;
    out.dy += weight * r.dy;
    out.dz += weight * r.dz;
  });
  return out;
}

std::complex<double> source_panel_potential(const Panel& panel, Point2 p, double k, const GaussRule& rule) {
  const double direct = log_segment_integral(panel, p).value;
  const double image = log_segment_integral(panel, reflect(p)).value;
  if (!std::isfinite(k)) return direct - image;
  cd value = direct + image;
  for_each_remainder_node(panel, p, k, rule, [&](Point2 q, double weight) {
    const RemainderPieces w = remainder_pieces(k, p, q);
    value += weight * (-2.0 * w.log_r3 - 2.0 * w.re_f + w.wave);  // wave_remainder's value
  });
  return value;
}

std::complex<double> far_field_integral(const Panel& panel, double k, double eta_sign) {
  if (!std::isfinite(k)) return 0.0;
  // exponent c(s) = K (zeta + i eta_sign eta) is linear in arc length s: int_0^l e^{c0 + c1 s} ds.
  const cd c0 = k * cd{panel.start.z, eta_sign * panel.start.y};
  const cd c1 = k * cd{panel.tangent.z, eta_sign * panel.tangent.y};
  const cd x = c1 * panel.length;
  // (e^x - 1)/x, by its series when |x| is small to avoid cancellation.
  cd ratio;
  if (std::abs(x) < 1e-3) {
    ratio = 1.0 + x / 2.0 + x * x / 6.0 + x * x * x / 24.0;
  } else {
    ratio = (std::exp(x) - 1.0) / x;
  }
  return std::exp(c0) * panel.length * ratio;
}

WaveEnd wave_end(double k, double log_k, std::complex<double> w_hat, std::complex<double> log_w_hat,
                 std::complex<double> exp_w) {
  const cd w = k * w_hat;
  const ExpE1Parts parts = exp_e1_parts(w, w_hat == 0.0 ? cd{0.0, 0.0} : log_w_hat + log_k);
  return {parts.f, parts.g, exp_w};
}

std::complex<double> exponential_segment(std::complex<double> c_w, double length) {
  const cd x = c_w * length;
  // (e^x - 1)/x: series below |x| = 1e-2, where 6 terms reach 1e-17.
  if (std::norm(x) < 1e-4)
    return length * (1.0 + x * (0.5 + x * (1.0 / 6.0 + x * (1.0 / 24.0 + x * (1.0 / 120.0 + x / 720.0)))));
  return (std::exp(x) - 1.0) * inverse(c_w);
}

void add_wave_piece(SourceIntegral& out, const WaveEnd& e0, const WaveEnd& e1, std::complex<double> inv,
                    std::complex<double> segment, double sigma, double k, bool value_only) {
  const cd i_f = (e1.g - e0.g) * inv;            // int F ds
  const cd i_w = std::conj(e0.exp_w * segment);  // int e^{-conj Z} ds
  out.value += cd{-2.0 * i_f.real() - 2.0 * kPi * i_w.imag(), 2.0 * kPi * i_w.real()};
  if (value_only) return;
  const cd i_d = (e1.f - e0.f) * inv;  // int (F + 1/Z) ds
  out.dz += cd{-2.0 * k * i_d.real() - 2.0 * kPi * k * i_w.imag(), 2.0 * kPi * k * i_w.real()};
  out.dy += sigma * (2.0 * k * cd{i_d.imag(), 0.0} + 2.0 * kPi * k * i_w);
}

namespace {

double sign_of(double v) { return v > 0.0 ? 1.0 : (v < 0.0 ? -1.0 : 0.0); }

// The wave part of one panel from scratch: ends, and the crossing of the field point's vertical.
void add_exact_wave(SourceIntegral& out, const Panel& panel, Point2 p, double k, bool value_only) {
  const double log_k = std::log(k);
  const auto end = [&](Point2 q) {
    const cd w_hat{p.z + q.z, std::abs(p.y - q.y)};
    return wave_end(k, log_k, w_hat, w_hat == 0.0 ? cd{0.0, 0.0} : std::log(w_hat), std::exp(k * w_hat));
  };
  const auto piece = [&](Point2 q0, Point2 q1, const WaveEnd& e0, const WaveEnd& e1, double sigma) {
    const double length = std::hypot(q1.y - q0.y, q1.z - q0.z);
    if (length == 0.0) return;
    const cd c_w = k * cd{panel.tangent.z, -sigma * panel.tangent.y};
    add_wave_piece(out, e0, e1, inverse(c_w), exponential_segment(c_w, length), sigma, k, value_only);
  };
  const double sa = sign_of(p.y - panel.start.y);
  const double sb = sign_of(p.y - panel.end.y);
  const WaveEnd ea = end(panel.start);
  const WaveEnd eb = end(panel.end);
  if (sa * sb < 0.0) {
    const double s = (p.y - panel.start.y) / panel.tangent.y;
    const Point2 c{p.y, panel.start.z + s * panel.tangent.z};
    const WaveEnd ec = end(c);
    piece(panel.start, c, ea, ec, sa);
    piece(c, panel.end, ec, eb, sb);
  } else {
    piece(panel.start, panel.end, ea, eb, sa != 0.0 ? sa : sb);
  }
}

}  // namespace

SourceIntegral exact_panel_integral(const Panel& panel, Point2 p, double k, bool self_term) {
  const LogIntegral direct = log_segment_integral(panel, p, self_term);
  const LogIntegral image = log_segment_integral(panel, reflect(p));
  SourceIntegral out;
  out.value = direct.value - image.value;
  out.dy = direct.dy - image.dy;
  out.dz = direct.dz + image.dz;
  if (std::isfinite(k)) add_exact_wave(out, panel, p, k, false);
  return out;
}

std::complex<double> exact_panel_potential(const Panel& panel, Point2 p, double k) {
  SourceIntegral out;
  out.value = log_segment_integral(panel, p).value - log_segment_integral(panel, reflect(p)).value;
  if (std::isfinite(k)) add_exact_wave(out, panel, p, k, true);
  return out.value;
}

}  // namespace seasweep::engine
