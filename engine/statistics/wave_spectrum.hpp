#pragma once
// Wave spectra over the absolute wave frequency, and the moments of a response spectrum in a
// long- or short-crested sea (docs/theory/operability.md §1-2). The same integration as
// scripts/python/irregular_sea.py, so that the two agree to rounding.
#include <vector>

namespace seasweep::engine {

enum class SpectrumKind { bretschneider, jonswap };

struct SeaState {
  SpectrumKind kind = SpectrumKind::jonswap;
  double hs = 0.0;     // significant wave height (m)
  double tp = 0.0;     // peak period (s)
  double gamma = 3.3;  // JONSWAP peak enhancement (>= 1)
};

// int_0^inf 5 x^-5 exp(-5/4 x^-4) gamma^r(x) dx: the JONSWAP normalisation that makes m0 = Hs^2/16.
double jonswap_normalisation(double gamma);

// S(omega) in m^2 s/rad (docs/theory/operability.md §1). omega <= 0 gives 0.
double wave_spectrum(const SeaState& sea, double omega);

// The store's frequencies (ascending, any order in) plus a uniform grid of step omega_p / 400
// between the lowest and highest, at least 2001 points (irregular_sea.py integration_grid).
std::vector<double> integration_grid(std::vector<double> omega, double tp);

// One wave direction of a short-crested sea: |H|^2 at the store's frequencies, its heading and weight.
struct DirectionalTransfer {
  std::vector<double> omega;  // the store's wave frequencies (rad/s, any order)
  std::vector<double> rao2;   // |H|^2 per frequency
  double heading_deg = 180.0;
  double weight = 1.0;
};

struct ResponseMoments {
  double m0 = 0.0;                       // int S_R d omega
  double m2e = 0.0;                      // int omega_e^2 S_R d omega (the moment of the response's rate)
  double significant_amplitude() const;  // 2 sqrt(m0)
};

// m0 and m2_e over the absolute frequency with trapezoids on integration_grid() of each direction's
// frequencies: |H|^2 linear in omega between them and 0 outside; omega_e = omega - omega^2 V cos(mu) / g.
ResponseMoments response_moments(const std::vector<DirectionalTransfer>& dirs, const SeaState& sea,
                                 double speed, double gravity);

// The transfer without its NaN frequencies (wavelengths the sweep did not compute, e.g. where
// |omega_e| is too small): |H|^2 is then interpolated across them. Returns how many were dropped.
std::size_t drop_missing(DirectionalTransfer& transfer);

// A direction of a short-crested sea and the store heading whose transfer function it uses:
// `mirrored` when it is the port image 360 - mu of a stored starboard heading mu.
struct WaveDirection {
  double direction_deg = 0.0;
  double source_heading_deg = 0.0;
  bool mirrored = false;
  double weight = 0.0;
};

// cos^2s spreading about `mean_deg` over the stored headings and their port images (irregular_sea.py
// wave_directions, spreading_weights): trapezoidal weights in theta over |theta| <= 90 deg,
// normalised to sum 1. s = 0 gives the mean heading alone (long-crested). Empty when fewer than two
// directions lie within 90 deg of the mean (s > 0) or the mean is not stored (s = 0).
std::vector<WaveDirection> spreading_directions(double mean_deg, const std::vector<double>& headings_deg,
                                                double s);

}  // namespace seasweep::engine
