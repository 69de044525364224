#include "io/report/body_plan_svg.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <utility>
#include <vector>

namespace seasweep::io {
namespace {

// SMP numbers stations in twentieths of Lpp from the FP (station 10 is midship).
constexpr double kStationsPerLpp = 20.0;

// Layout in multiples of the label font size u, itself a fraction of the drawing's larger extent so
// that a model and a ship look alike.
constexpr double kFontFraction = 1.0 / 32.0;
constexpr double kMarkerRadius = 0.1;
constexpr double kStationStroke = 0.05;
constexpr double kAxisStroke = 0.08;
constexpr double kMargin = 1.5;
constexpr int kLabelRows = 3;
constexpr double kLabelRowPitch = 1.25;
// Average advance of a sans-serif glyph per font size, generous so that estimated boxes contain the text.
constexpr double kGlyphWidth = 0.6;

constexpr const char* kForeColour = "#1f5fbf";
constexpr const char* kAftColour = "#c0392b";
constexpr const char* kRightArrow = "\xE2\x86\x92";   // U+2192
constexpr const char* kEnDash = "\xE2\x80\x93";       // U+2013
constexpr const char* kReplacement = "\xEF\xBF\xBD";  // U+FFFD

// Shortest text that reads back as the same double, so drawn coordinates are the offsets exactly.
std::string num(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v + 0.0);  // + 0.0: no "-0"
  return std::string(buf, r.ptr);
}

std::string fixed(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

// A station number with at most four decimals and no trailing zeros: 0.25, 10, -0.5.
std::string station_number_text(double n) {
  if (std::abs(n) < 5e-5) n = 0.0;
  std::string s = fixed("%.4f", n);
  s.erase(s.find_last_not_of('0') + 1);
  if (s.back() == '.') s.pop_back();
  return s;
}

// 0 for a whole station, 1 for a half station, 2 otherwise: rounder numbers keep their labels.
int roundness(double n) {
  if (std::abs(n - std::round(n)) < 1e-6) return 0;
  if (std::abs(2.0 * n - std::round(2.0 * n)) < 1e-6) return 1;
  return 2;
}

std::size_t code_points(const std::string& s) {
  return static_cast<std::size_t>(
      std::count_if(s.begin(), s.end(), [](char c) { return (c & 0xC0) != 0x80; }));
}

double text_width(const std::string& s, double font) {
  return kGlyphWidth * font * static_cast<double>(code_points(s));
}

// The largest 1, 2 or 5 times a power of ten not above `limit` (> 0).
double nice_length(double limit) {
  const double p = std::pow(10.0, std::floor(std::log10(limit)));
  for (double m : {5.0, 2.0, 1.0}) {
    if (m * p <= limit) return m * p;
  }
  return p;
}

// A run of consecutive stations on one side drawn by one label (identical contours coincide: a
// prismatic body shows one curve for many stations).
struct Label {
  std::size_t first = 0, last = 0;  // station indices
  double side = 1.0;                // +1 fore (right), -1 aft (left)
  double half_breadth = 0.0;        // the run's largest y
  std::string text;
  int priority = 0;
};

// Length of a valid UTF-8 sequence at s[i] (1-4), or 0 for an invalid one or a code point XML forbids.
std::size_t utf8_sequence(const std::string& s, std::size_t i) {
  const auto b = [&](std::size_t k) { return i + k < s.size() ? static_cast<unsigned char>(s[i + k]) : 0u; };
  const unsigned c = b(0);
  const auto cont = [&](std::size_t k) { return (b(k) & 0xC0u) == 0x80u; };
  if (c >= 0xC2 && c <= 0xDF) return cont(1) ? 2 : 0;
  if (c >= 0xE0 && c <= 0xEF) {
    if (!cont(1) || !cont(2)) return 0;
    if (c == 0xE0 && b(1) < 0xA0) return 0;                   // overlong
    if (c == 0xED && b(1) >= 0xA0) return 0;                  // surrogate
    if (c == 0xEF && b(1) == 0xBF && b(2) >= 0xBE) return 0;  // U+FFFE, U+FFFF
    return 3;
  }
  if (c >= 0xF0 && c <= 0xF4) {
    if (!cont(1) || !cont(2) || !cont(3)) return 0;
    if (c == 0xF0 && b(1) < 0x90) return 0;   // overlong
    if (c == 0xF4 && b(1) >= 0x90) return 0;  // above U+10FFFF
    return 4;
  }
  return 0;
}

}  // namespace

std::string xml_escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c < 0x80) {
      switch (c) {
        case '&':
          out += "&amp;";
          break;
        case '<':
          out += "&lt;";
          break;
        case '>':
          out += "&gt;";
          break;
        case '"':
          out += "&quot;";
          break;
        case '\'':
          out += "&apos;";
          break;
        default:
          if (c >= 0x20 || c == '\t' || c == '\n' || c == '\r') out += static_cast<char>(c);
      }
      ++i;
      continue;
    }
    const std::size_t n = utf8_sequence(text, i);
    if (n == 0) {
      out += kReplacement;
      ++i;
    } else {
      out.append(text, i, n);
      i += n;
    }
  }
  return out;
}

std::string body_plan_svg(const engine::Hull& hull, const BodyPlanOptions& options) {
  const std::vector<engine::Station>& stations = hull.stations();
  const double lpp = hull.lpp();
  const auto side_of = [&](const engine::Station& s) { return s.x_from_fp < 0.5 * lpp ? 1.0 : -1.0; };

  double half_width = 0.5 * hull.beam(), draft = 0.0;
  for (const engine::Station& s : stations) {
    for (const engine::Point2& p : s.offsets) {
      half_width = std::max(half_width, p.y);
      draft = std::max(draft, -p.z);
    }
  }
  double size = std::max(2.0 * half_width, draft);
  if (!(size > 0.0)) size = 1.0;
  const double u = size * kFontFraction;
  const double title_font = 1.4 * u;

  const std::string title = options.title.empty() ? hull.name() : options.title;
  const std::string particulars = "Lpp " + fixed("%.6g", lpp) + " m, beam " + fixed("%.6g", hull.beam()) +
                                  " m, draft " + fixed("%.6g", draft) + " m, " +
                                  std::to_string(stations.size()) + " stations";
  const std::string fore_legend = std::string("fore body ") + kRightArrow + " right";
  const std::string aft_legend = std::string("aft body ") + kRightArrow + " left";
  const std::string legend_line = fore_legend + ", " + aft_legend;
  const std::string key_line = "circles: offset points; DWL: design waterline; CL: centreline; true scale";

  // Vertical layout (Y down): title and label rows above the waterline, scale and legend below the keel.
  const double label_top = -(0.5 + (kLabelRows - 1) * kLabelRowPitch + 0.8) * u;
  const double centreline_top = label_top - 0.4 * u;
  const double cl_label_y = centreline_top - 0.3 * u;
  const double particulars_y = cl_label_y - 1.8 * u;
  const double title_y = particulars_y - 1.7 * u;
  const double top = title_y - title_font - kMargin * u;
  const double centreline_bottom = draft + 0.8 * u;
  const double scale_y = draft + 2.0 * u;
  const double legend_y = scale_y + 2.8 * u;
  const double key_y = legend_y + 1.3 * u;
  const double bottom = key_y + 0.4 * u + kMargin * u;

  const double waterline_end = half_width + 0.8 * u;
  double half_extent = half_width + 3.5 * u;
  half_extent = std::max({half_extent, 0.5 * text_width(title, title_font), 0.5 * text_width(particulars, u),
                          0.5 * text_width(legend_line, u), 0.5 * text_width(key_line, u)});
  half_extent += kMargin * u;
  const double view_width = 2.0 * half_extent, view_height = bottom - top;

  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" << num(options.width_px)
      << "\" height=\"" << num(options.width_px * view_height / view_width) << "\" viewBox=\""
      << num(-half_extent) << ' ' << num(top) << ' ' << num(view_width) << ' ' << num(view_height)
      << "\" font-family=\"sans-serif\">\n";
  svg << "<title>Body plan: " << xml_escape(title) << "</title>\n";
  svg << "<desc>SMP-style body plan (manual Figures 9-11), true scale, metres: X = +y for stations "
         "forward of midship, X = -y for the others, Y = -z (z up, design waterline at Y = 0, centreline "
         "at X = 0).</desc>\n";
  svg << "<rect x=\"" << num(-half_extent) << "\" y=\"" << num(top) << "\" width=\"" << num(view_width)
      << "\" height=\"" << num(view_height) << "\" fill=\"#ffffff\"/>\n";

  // Axes: the centreline (dash-dot) and the design waterline.
  svg << "<g id=\"axes\" stroke=\"#000000\" stroke-width=\"" << num(kAxisStroke * u) << "\" fill=\"none\">\n";
  svg << "<line id=\"centreline\" x1=\"0\" y1=\"" << num(centreline_top) << "\" x2=\"0\" y2=\""
      << num(centreline_bottom) << "\" stroke-dasharray=\"" << num(2.0 * u) << ' ' << num(0.5 * u) << ' '
      << num(0.3 * u) << ' ' << num(0.5 * u) << "\"/>\n";
  svg << "<line id=\"waterline\" x1=\"" << num(-waterline_end) << "\" y1=\"0\" x2=\"" << num(waterline_end)
      << "\" y2=\"0\"/>\n";
  svg << "</g>\n";
  svg << "<g id=\"axis-labels\" font-size=\"" << num(u) << "\" fill=\"#000000\">\n";
  svg << "<text x=\"0\" y=\"" << num(cl_label_y) << "\" text-anchor=\"middle\">CL</text>\n";
  svg << "<text x=\"" << num(waterline_end + 0.3 * u) << "\" y=\"" << num(0.35 * u) << "\">DWL</text>\n";
  svg << "<text x=\"" << num(-waterline_end - 0.3 * u) << "\" y=\"" << num(0.35 * u)
      << "\" text-anchor=\"end\">DWL</text>\n";
  svg << "</g>\n";

  // Stations, fore to aft as given.
  svg << "<g id=\"stations\" stroke-width=\"" << num(kStationStroke * u) << "\">\n";
  for (std::size_t i = 0; i < stations.size(); ++i) {
    const engine::Station& s = stations[i];
    const double side = side_of(s);
    const char* colour = side > 0 ? kForeColour : kAftColour;
    std::string about = "Station " + station_number_text(s.x_from_fp / (lpp / kStationsPerLpp)) +
                        ": x = " + fixed("%.6g", s.x_from_fp) + " m aft of the FP, " +
                        (side > 0 ? "fore" : "aft") + " body, ";
    if (s.offsets.empty()) {
      about += "no offsets (end station)";
    } else {
      about += std::to_string(s.offsets.size()) + " offset points" +
               (s.kind == engine::SectionKind::submerged ? ", fully submerged" : "");
    }
    svg << "<g id=\"station-" << i + 1 << "\" class=\"station " << (side > 0 ? "fore" : "aft")
        << "\" stroke=\"" << colour << "\" fill=\"" << colour << "\">\n<title>" << about << "</title>\n";
    if (s.offsets.size() >= 2) {
      svg << "<polyline fill=\"none\" points=\"";
      for (std::size_t j = 0; j < s.offsets.size(); ++j) {
        svg << (j ? " " : "") << num(side * s.offsets[j].y) << ',' << num(-s.offsets[j].z);
      }
      svg << "\"/>\n";
    }
    for (const engine::Point2& p : s.offsets) {
      svg << "<circle cx=\"" << num(side * p.y) << "\" cy=\"" << num(-p.z) << "\" r=\""
          << num(kMarkerRadius * u) << "\"/>\n";
    }
    svg << "</g>\n";
  }
  svg << "</g>\n";

  // Station-number labels above the waterline, over each station's widest point; greedy rows.
  std::vector<Label> labels;
  for (std::size_t i = 0; i < stations.size(); ++i) {
    const double side = side_of(stations[i]);
    double y_max = 0.0;
    for (const engine::Point2& p : stations[i].offsets) y_max = std::max(y_max, p.y);
    if (!labels.empty() && labels.back().side == side && !stations[i].offsets.empty() &&
        stations[labels.back().last].offsets == stations[i].offsets) {
      labels.back().last = i;
      continue;
    }
    labels.push_back({i, i, side, y_max, "", 0});
  }
  for (Label& l : labels) {
    const double first = stations[l.first].x_from_fp / (lpp / kStationsPerLpp);
    const double last = stations[l.last].x_from_fp / (lpp / kStationsPerLpp);
    l.text = station_number_text(first) + (l.last > l.first ? kEnDash + station_number_text(last) : "");
    l.priority = roundness(first);
  }
  std::vector<std::size_t> order(labels.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return labels[a].priority < labels[b].priority; });
  std::vector<std::vector<std::pair<double, double>>> rows(kLabelRows);
  svg << "<g id=\"labels\" font-size=\"" << num(u) << "\" text-anchor=\"middle\">\n";
  for (std::size_t k : order) {
    const Label& l = labels[k];
    const double w = text_width(l.text, u);
    const double centre =
        l.side * std::max(l.half_breadth, 0.5 * w + 0.2 * u);  // never across the centreline
    const double lo = centre - 0.5 * w - 0.15 * u, hi = centre + 0.5 * w + 0.15 * u;
    for (int r = 0; r < kLabelRows; ++r) {
      auto& row = rows[static_cast<std::size_t>(r)];
      if (std::any_of(row.begin(), row.end(), [&](const auto& b) { return lo < b.second && b.first < hi; }))
        continue;
      row.emplace_back(lo, hi);
      svg << "<text x=\"" << num(centre) << "\" y=\"" << num(-(0.5 + r * kLabelRowPitch) * u) << "\" fill=\""
          << (l.side > 0 ? kForeColour : kAftColour) << "\">" << l.text << "</text>\n";
      break;
    }
  }
  svg << "</g>\n";

  // Title, scale bar and legend.
  svg << "<g id=\"title\" text-anchor=\"middle\" fill=\"#000000\">\n";
  svg << "<text x=\"0\" y=\"" << num(title_y) << "\" font-size=\"" << num(title_font)
      << "\" font-weight=\"bold\">" << xml_escape(title) << "</text>\n";
  svg << "<text x=\"0\" y=\"" << num(particulars_y) << "\" font-size=\"" << num(u) << "\">" << particulars
      << "</text>\n";
  svg << "</g>\n";

  const double bar = nice_length(half_width > 0.0 ? half_width : size);
  svg << "<g id=\"scale\" stroke=\"#000000\" stroke-width=\"" << num(kAxisStroke * u) << "\">\n";
  svg << "<line x1=\"" << num(-0.5 * bar) << "\" y1=\"" << num(scale_y) << "\" x2=\"" << num(0.5 * bar)
      << "\" y2=\"" << num(scale_y) << "\"/>\n";
  for (double x : {-0.5 * bar, 0.5 * bar}) {
    svg << "<line x1=\"" << num(x) << "\" y1=\"" << num(scale_y - 0.3 * u) << "\" x2=\"" << num(x)
        << "\" y2=\"" << num(scale_y + 0.3 * u) << "\"/>\n";
  }
  svg << "<text x=\"0\" y=\"" << num(scale_y + 1.2 * u) << "\" font-size=\"" << num(u)
      << "\" text-anchor=\"middle\" stroke=\"none\" fill=\"#000000\">" << fixed("%g", bar) << " m</text>\n";
  svg << "</g>\n";

  svg << "<g id=\"legend\" font-size=\"" << num(u) << "\" text-anchor=\"middle\" fill=\"#000000\">\n";
  svg << "<text x=\"0\" y=\"" << num(legend_y) << "\"><tspan fill=\"" << kForeColour << "\">" << fore_legend
      << "</tspan>, <tspan fill=\"" << kAftColour << "\">" << aft_legend << "</tspan></text>\n";
  svg << "<text x=\"0\" y=\"" << num(key_y) << "\">" << key_line << "</text>\n";
  svg << "</g>\n";
  svg << "</svg>\n";
  return svg.str();
}

}  // namespace seasweep::io
