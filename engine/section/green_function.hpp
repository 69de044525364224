#pragma once
// Deep-water pulsating-source Green function in E1 form and its integrals over straight panels
// (docs/theory/frank-close-fit.md §2 and §4). Time factor e^{i omega t}, z up, source normalisation G ~ ln r.
#include <complex>
#include <vector>

#include "engine/hull/geometry.hpp"
#include "engine/section/panel_geometry.hpp"

namespace seasweep::engine {

// Gauss-Legendre nodes and weights on [-1, 1].
struct GaussRule {
  std::vector<double> nodes;
  std::vector<double> weights;
};
GaussRule gauss_legendre(int points);

// G(p; q) = ln(r1/r3) - 2 Re[e^{-Z} E1(-Z)] + 2 pi i e^{-conj Z}, Z = V - iX, with X = K|y-eta|,
// V = -K(z+zeta) (docs/theory/frank-close-fit.md §2, boxed form). K = omega^2/g > 0, source q below z = 0.
std::complex<double> green_function(double wavenumber, Point2 field, Point2 source);

// The bounded remainder R = G - ln r1 - ln r3 = 2 ln K - 2 H(Z) + 2 pi i e^{-conj Z} and its
// gradient with respect to the field point (docs/theory/frank-close-fit.md §2; the 1/Z terms of the
// gradient cancel against the gradient of -2 ln r3 exactly).
struct WaveRemainder {
  std::complex<double> value;
  std::complex<double> dy;
  std::complex<double> dz;
};
WaveRemainder wave_remainder(double wavenumber, Point2 field, Point2 source);

// Integral over the panel of ln|p - q| ds and its gradient with respect to p
// (docs/theory/frank-close-fit.md §4). With `principal_value` the normal component of the gradient (the +-pi
// jump on the panel) is left out; it is used for the self term, where the jump is the 1/2 sigma of the matrix
// diagonal.
struct LogIntegral {
  double value = 0.0;
  double dy = 0.0;
  double dz = 0.0;
};
LogIntegral log_segment_integral(const Panel& panel, Point2 field, bool principal_value = false);

// Integral over one source panel of G(p; q) ds_q and its gradient with respect to p: logarithms
// analytic, the bounded remainder by Gauss-Legendre (the panel is split so that K * sub-length <= 1).
// wavenumber = +infinity gives the high-frequency limit G = ln r1 - ln r3.
struct SourceIntegral {
  std::complex<double> value;
  std::complex<double> dy;
  std::complex<double> dz;
};
SourceIntegral source_panel_integral(const Panel& panel, Point2 field, double wavenumber,
                                     const GaussRule& rule, bool self_term = false);

// Same, value only (used to evaluate potentials at arbitrary points).
std::complex<double> source_panel_potential(const Panel& panel, Point2 field, double wavenumber,
                                            const GaussRule& rule);

// Far-field integral of the panel, int e^{K zeta} e^{i K eta} ds (exact for a straight panel);
// the mirror panel gives the complex conjugate of the eta phase (docs/theory/frank-close-fit.md §5).
std::complex<double> far_field_integral(const Panel& panel, double wavenumber, double eta_sign);

// --- Frank's closed-form integrals of the wave part (docs/theory/frank-close-fit.md §8) ---
// Along a straight piece of source panel on which sgn(y - eta) = sigma is constant,
// w = -Z = -V + iX is linear in arc length with dw/ds = c_w = K (t_z - i sigma t_y), |c_w| = K, and
// with g(w) = e^w E1(w) + ln w + gamma (g' = e^w E1(w), exp_e1_parts):
//   int F ds = [g]/c_w,  int (F + 1/Z) ds = [F]/c_w,  int e^{-conj Z} ds = conj(e^{w0} L (e^{c_w L} - 1)/(c_w
//   L)).
// A panel that crosses the vertical through the field point is split there (X = 0, the cut from above).

// F = e^w E1(w), g and e^w at one end of a piece (w = -Z).
struct WaveEnd {
  std::complex<double> f;
  std::complex<double> g;
  std::complex<double> exp_w;
};
// w_hat = w / K = -(z + zeta) + i|y - eta| and its principal log, e^w supplied by the caller.
WaveEnd wave_end(double wavenumber, double log_wavenumber, std::complex<double> w_hat,
                 std::complex<double> log_w_hat, std::complex<double> exp_w);

// L (e^x - 1)/x with x = c_w L: int_0^L e^{c_w s} ds, by its series for small |x|.
std::complex<double> exponential_segment(std::complex<double> c_w, double length);

// Adds the integral over one piece (ends e0 -> e1, sign sigma, inv_c_w = 1/c_w, segment =
// exponential_segment(c_w, L)) of G_w = -2 Re F + 2 pi i e^{-conj Z} and its gradient
// (-2K Re(F + 1/Z) + K W, 2 K sigma Im(F + 1/Z) - i K sigma W; docs/theory/frank-close-fit.md §2).
void add_wave_piece(SourceIntegral& out, const WaveEnd& e0, const WaveEnd& e1, std::complex<double> inv_c_w,
                    std::complex<double> segment, double sigma, double wavenumber, bool value_only = false);

// Integral over one source panel of G ds and its gradient, exactly: ln r1 - ln r3 analytic
// (log_segment_integral), the wave part in Frank's closed form. Same conventions as
// source_panel_integral (which it replaces in CloseFitMethod::fast), self_term likewise.
SourceIntegral exact_panel_integral(const Panel& panel, Point2 field, double wavenumber,
                                    bool self_term = false);
std::complex<double> exact_panel_potential(const Panel& panel, Point2 field, double wavenumber);

}  // namespace seasweep::engine
