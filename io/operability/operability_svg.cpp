#include "io/operability/operability_svg.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>

namespace seasweep::io {
namespace {

constexpr double kWidth = 760.0, kCentreX = 380.0, kCentreY = 420.0, kRadius = 270.0;
constexpr double kLegendTop = 735.0, kLegendRow = 17.0;
constexpr double kEndGapFactor =
    1.5;  // a wrap-around gap wider than this x the widest inner gap is open water
constexpr double kMinLabelCellDeg = 14.0;  // narrower sectors get no text

struct Sector {
  double phi = 0.0;  // screen angle, clockwise from up, deg
  std::size_t heading = 0;
  double lo = 0.0, hi = 0.0;
};

std::string f1(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f", v + 0.0);
  return b;
}

std::string escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '<')
      o += "&lt;";
    else if (c == '>')
      o += "&gt;";
    else if (c == '&')
      o += "&amp;";
    else
      o += c;
  }
  return o;
}

double px(double r, double phi) { return kCentreX + r * std::sin(phi * std::numbers::pi / 180.0); }
double py(double r, double phi) { return kCentreY - r * std::cos(phi * std::numbers::pi / 180.0); }

// Red (0) through amber (0.5) to green (1).
std::string colour(double index) {
  if (std::isnan(index)) return "#d0d0d0";
  const double t = std::clamp(index, 0.0, 1.0);
  const double r0[3] = {192, 57, 43}, r1[3] = {243, 176, 36}, r2[3] = {39, 174, 96};
  const double* a = t < 0.5 ? r0 : r1;
  const double* b = t < 0.5 ? r1 : r2;
  const double u = t < 0.5 ? t / 0.5 : (t - 0.5) / 0.5;
  char buf[16];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", static_cast<int>(a[0] + u * (b[0] - a[0])),
                static_cast<int>(a[1] + u * (b[1] - a[1])), static_cast<int>(a[2] + u * (b[2] - a[2])));
  return buf;
}

std::string cell_path(double r0, double r1, double a0, double a1) {
  std::ostringstream p;
  const int large = a1 - a0 > 180.0 ? 1 : 0;
  p << "M" << f1(px(r1, a0)) << "," << f1(py(r1, a0)) << " A" << f1(r1) << "," << f1(r1) << " 0 " << large
    << " 1 " << f1(px(r1, a1)) << "," << f1(py(r1, a1));
  if (r0 > 0.0) {
    p << " L" << f1(px(r0, a1)) << "," << f1(py(r0, a1)) << " A" << f1(r0) << "," << f1(r0) << " 0 " << large
      << " 0 " << f1(px(r0, a0)) << "," << f1(py(r0, a0)) << " Z";
  } else {
    p << " L" << f1(kCentreX) << "," << f1(kCentreY) << " Z";
  }
  return p.str();
}

std::vector<Sector> sectors(const OperabilityPolar& plot) {
  std::vector<Sector> s;
  for (std::size_t i = 0; i < plot.headings_deg.size(); ++i) {
    const double mu = plot.headings_deg[i];
    s.push_back({180.0 - mu, i, 0, 0});
    const bool on_axis = std::abs(std::fmod(mu, 180.0)) < 1e-9;
    if (plot.mirror && !on_axis) s.push_back({mu - 180.0, i, 0, 0});
  }
  std::sort(s.begin(), s.end(), [](const Sector& a, const Sector& b) { return a.phi < b.phi; });
  const std::size_t n = s.size();
  if (n == 1) {
    s[0].lo = s[0].phi - 180.0, s[0].hi = s[0].phi + 180.0;
    return s;
  }
  double widest = 0.0;
  for (std::size_t i = 1; i < n; ++i) widest = std::max(widest, s[i].phi - s[i - 1].phi);
  const double wrap = s[0].phi + 360.0 - s[n - 1].phi;
  const bool closed = wrap <= kEndGapFactor * widest + 1e-9;
  for (std::size_t i = 0; i < n; ++i) {
    const double prev = i > 0 ? s[i].phi - s[i - 1].phi : (closed ? wrap : s[1].phi - s[0].phi);
    const double next = i + 1 < n ? s[i + 1].phi - s[i].phi : (closed ? wrap : s[n - 1].phi - s[n - 2].phi);
    s[i].lo = s[i].phi - prev / 2.0;
    s[i].hi = s[i].phi + next / 2.0;
  }
  return s;
}

}  // namespace

std::string operability_polar_svg(const OperabilityPolar& plot) {
  const std::size_t rings = plot.ring_labels.size();
  const double height = kLegendTop + kLegendRow * static_cast<double>(plot.criteria.size() + 3);
  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << kWidth << "\" height=\"" << f1(height)
    << "\" viewBox=\"0 0 " << kWidth << " " << f1(height)
    << "\" font-family=\"Helvetica, Arial, sans-serif\">\n";
  o << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  o << "<text x=\"" << kCentreX << "\" y=\"28\" font-size=\"18\" font-weight=\"bold\" text-anchor=\"middle\">"
    << escape(plot.title) << "</text>\n";
  o << "<text x=\"" << kCentreX << "\" y=\"50\" font-size=\"12.5\" text-anchor=\"middle\" fill=\"#333\">"
    << escape(plot.subtitle) << "</text>\n";
  const auto secs = sectors(plot);
  for (const Sector& s : secs) {
    for (std::size_t r = 0; r < rings; ++r) {
      const double r0 = kRadius * static_cast<double>(r) / static_cast<double>(rings);
      const double r1 = kRadius * static_cast<double>(r + 1) / static_cast<double>(rings);
      const double idx = plot.index[s.heading][r];
      o << "<path d=\"" << cell_path(r0, r1, s.lo, s.hi) << "\" fill=\"" << colour(idx)
        << "\" stroke=\"white\" stroke-width=\"1.5\"><title>heading " << plot.headings_deg[s.heading]
        << " deg, " << escape(plot.ring_labels[r]) << ": "
        << (std::isnan(idx) ? std::string("not evaluated") : f1(100.0 * idx) + " %") << "</title></path>\n";
      const double mid =
          0.5 * (r0 + r1) + (r == 0 && rings > 1 ? kRadius * 0.15 / static_cast<double>(rings) : 0.0);
      if (s.hi - s.lo < kMinLabelCellDeg) continue;
      const double a = 0.5 * (s.lo + s.hi);
      std::string text =
          std::isnan(idx) ? "n/a" : std::to_string(static_cast<int>(std::round(100.0 * idx))) + "%";
      const int lim = plot.limiting[s.heading][r];
      o << "<text x=\"" << f1(px(mid, a)) << "\" y=\"" << f1(py(mid, a) + 1.0)
        << "\" font-size=\"12\" font-weight=\"bold\" text-anchor=\"middle\" fill=\"#111\">" << text
        << "</text>\n";
      if (lim > 0 && !(idx >= 1.0))
        o << "<text x=\"" << f1(px(mid, a)) << "\" y=\"" << f1(py(mid, a) + 14.0)
          << "\" font-size=\"10.5\" text-anchor=\"middle\" fill=\"#111\">(" << lim << ")</text>\n";
    }
  }
  // Ring and heading guides.
  for (std::size_t r = 1; r <= rings; ++r)
    o << "<circle cx=\"" << kCentreX << "\" cy=\"" << kCentreY << "\" r=\""
      << f1(kRadius * static_cast<double>(r) / static_cast<double>(rings))
      << "\" fill=\"none\" stroke=\"#555\" stroke-width=\"0.8\"/>\n";
  for (const Sector& s : secs) {
    const double shown = std::fmod(180.0 - s.phi + 360.0, 360.0);  // the direction's heading (port: 360 - mu)
    char deg[32];
    std::snprintf(deg, sizeof deg, "%g", shown);
    o << "<text x=\"" << f1(px(kRadius + 22.0, s.phi)) << "\" y=\"" << f1(py(kRadius + 22.0, s.phi) + 4.0)
      << "\" font-size=\"12\" text-anchor=\"middle\" fill=\"#222\">" << deg << "&#176;</text>\n";
  }
  // Ring labels in the upper right corner, outer ring first.
  for (std::size_t r = 0; r < rings; ++r) {
    o << "<text x=\"" << f1(kWidth - 18.0) << "\" y=\""
      << f1(72.0 + 15.0 * static_cast<double>(rings - 1 - r))
      << "\" font-size=\"11.5\" text-anchor=\"end\" fill=\"#222\">ring " << r + 1 << ": "
      << escape(plot.ring_labels[r]) << "</text>\n";
  }
  o << "<text x=\"18\" y=\"72\" font-size=\"11.5\" fill=\"#222\">rings inner to outer: increasing "
       "speed</text>\n";
  o << "<text x=\"18\" y=\"87\" font-size=\"11.5\" fill=\"#222\">180&#176; head seas (up), 90&#176; waves "
       "from "
       "starboard (right)</text>\n";
  // Ship silhouette in the centre: bow up.
  o << "<path d=\"M" << kCentreX << "," << kCentreY - 16 << " L" << kCentreX + 5 << "," << kCentreY - 4
    << " L" << kCentreX + 5 << "," << kCentreY + 14 << " L" << kCentreX - 5 << "," << kCentreY + 14 << " L"
    << kCentreX - 5 << "," << kCentreY - 4 << " Z\" fill=\"#1f3b57\" opacity=\"0.85\"/>\n";
  // Colour bar.
  const double bar_x = 150.0, bar_w = 460.0, bar_y = kLegendTop - 30.0;
  o << "<defs><linearGradient id=\"idx\" x1=\"0\" x2=\"1\"><stop offset=\"0\" stop-color=\"" << colour(0.0)
    << "\"/><stop offset=\"0.5\" stop-color=\"" << colour(0.5) << "\"/><stop offset=\"1\" stop-color=\""
    << colour(1.0) << "\"/></linearGradient></defs>\n";
  o << "<rect x=\"" << bar_x << "\" y=\"" << bar_y << "\" width=\"" << bar_w
    << "\" height=\"12\" fill=\"url(#idx)\" stroke=\"#555\" stroke-width=\"0.6\"/>\n";
  o << "<text x=\"" << bar_x - 8 << "\" y=\"" << bar_y + 10
    << "\" font-size=\"11\" text-anchor=\"end\">0 %</text>\n";
  o << "<text x=\"" << bar_x + bar_w + 8 << "\" y=\"" << bar_y + 10
    << "\" font-size=\"11\">100 % operable</text>\n";
  o << "<text x=\"" << bar_x + bar_w + 8 << "\" y=\"" << bar_y + 26 << "\" font-size=\"11\""
    << " fill=\"#555\">grey: not evaluated</text>\n";
  double y = kLegendTop + 8.0;
  o << "<text x=\"60\" y=\"" << f1(y)
    << "\" font-size=\"12\" font-weight=\"bold\">Criteria (number in a cell: the "
       "limiting one)</text>\n";
  for (std::size_t i = 0; i < plot.criteria.size(); ++i) {
    y += kLegendRow;
    o << "<text x=\"60\" y=\"" << f1(y) << "\" font-size=\"12\">(" << i + 1 << ") "
      << escape(plot.criteria[i]) << "</text>\n";
  }
  o << "</svg>\n";
  return o.str();
}

}  // namespace seasweep::io
