#pragma once
// Shape-preserving piecewise cubic Hermite interpolation (Fritsch & Carlson 1980; the slopes of
// MATLAB's pchip: weighted harmonic means inside, one-sided three-point formula at the ends).
#include <array>
#include <cstddef>
#include <vector>

namespace seasweep::engine {

// Slopes at the nodes x (strictly increasing, at least 2) of the data y.
std::vector<double> pchip_slopes(const std::vector<double>& x, const std::vector<double>& y);

// Slopes of the parabola through each node and its two neighbours (one-sided three-point formula at
// the ends): third-order accurate for smooth data, also at extrema, where the shape-preserving slopes
// drop to second order; not shape-preserving (docs/validation-section.md §3).
std::vector<double> parabolic_slopes(const std::vector<double>& x, const std::vector<double>& y);

// Interval index i with x[i] <= t <= x[i+1] (clamped to the first and last interval).
std::size_t pchip_interval(const std::vector<double>& x, double t);

// Hermite basis on [x0, x1] at t: value = w[0] y0 + w[1] y1 + w[2] d0 + w[3] d1.
std::array<double, 4> hermite_weights(double x0, double x1, double t);

// Convenience: interpolate one data set at t (clamped to [x.front(), x.back()]).
double pchip(const std::vector<double>& x, const std::vector<double>& y, double t);

}  // namespace seasweep::engine
