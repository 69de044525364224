#include "io/report/body_plan_svg.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "io/hull_file.hpp"
#include "tests/support/sample_hulls.hpp"

namespace seasweep::io {
namespace {

// The SVG holds shortest round-trip decimals, so only the parse itself rounds.
constexpr double kRelative = 1e-9;

struct DrawnPoint {
  double x = 0.0, y = 0.0;  // drawing coordinates
};

struct DrawnStation {
  std::string side;  // "fore" or "aft"
  int polylines = 0;
  std::vector<DrawnPoint> polyline;
  std::vector<DrawnPoint> circles;
};

// The value of attribute `name` in the tag starting at `from`, or "" when the tag has none.
std::string attribute(const std::string& svg, std::size_t from, const std::string& name) {
  const std::size_t end = svg.find('>', from);
  const std::size_t at = svg.find(" " + name + "=\"", from);
  if (at == std::string::npos || at > end) return "";
  const std::size_t begin = at + name.size() + 3;
  return svg.substr(begin, svg.find('"', begin) - begin);
}

std::vector<DrawnStation> drawn_stations(const std::string& svg) {
  std::vector<DrawnStation> out;
  for (std::size_t g = svg.find("<g id=\"station-"); g != std::string::npos;
       g = svg.find("<g id=\"station-", g + 1)) {
    if (!std::isdigit(static_cast<unsigned char>(svg[g + 15]))) continue;  // not "station-<n>"
    DrawnStation s;
    const std::string cls = attribute(svg, g, "class");
    s.side = cls.substr(cls.find(' ') + 1);
    const std::size_t end = svg.find("</g>", g);
    for (std::size_t p = svg.find("<polyline", g); p < end; p = svg.find("<polyline", p + 1)) {
      ++s.polylines;
      const std::string points = attribute(svg, p, "points");
      for (const char* c = points.c_str(); *c;) {
        char* next = nullptr;
        const double x = std::strtod(c, &next);
        const double y = std::strtod(next + 1, &next);  // skip the comma
        s.polyline.push_back({x, y});
        c = next;
        while (*c == ' ') ++c;
      }
    }
    for (std::size_t c = svg.find("<circle", g); c < end; c = svg.find("<circle", c + 1)) {
      s.circles.push_back({std::stod(attribute(svg, c, "cx")), std::stod(attribute(svg, c, "cy"))});
    }
    out.push_back(s);
  }
  return out;
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

void expect_close(double drawn, double expected, const std::string& what) {
  EXPECT_NEAR(drawn, expected, kRelative * std::max(1.0, std::abs(expected))) << what;
}

engine::Hull box_barge() {
  return load_hull_file(SEASWEEP_SOURCE_DIR "/configs/hulls/box-barge.toml").front().model.hull;
}

// A bulb forward of the FP (fully submerged, manual Fig. 5), then boxes; the middle box is at midship.
engine::Hull hull_with_a_bulb() {
  std::vector<engine::Station> s;
  s.push_back({-2.0, {}, engine::SectionKind::surface_piercing});
  s.push_back({-1.0, {{0.0, -1.0}, {0.5, -1.5}, {0.0, -2.0}}, engine::SectionKind::submerged});
  for (double x : {2.0, 5.0, 8.0})
    s.push_back({x, {{1.5, 0.0}, {1.5, -2.0}, {0.0, -2.0}}, engine::SectionKind::surface_piercing});
  s.push_back({10.0, {}, engine::SectionKind::surface_piercing});
  return engine::Hull("bulb", 10.0, 3.0, s);
}

TEST(BodyPlanSvg, IsOneSvgElementWithAStationGroupAndPolylinePerStation) {
  const engine::Hull hull = test::wigley_hull({}, 21, 9);
  const std::string svg = body_plan_svg(hull);
  EXPECT_EQ(svg.rfind("<svg ", 0), 0u);
  EXPECT_EQ(svg.substr(svg.find_last_not_of('\n') - 5, 6), "</svg>");
  EXPECT_EQ(count(svg, "<svg"), 1u);
  EXPECT_NE(svg.find("xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\""), std::string::npos);
  EXPECT_EQ(count(svg, "<g"), count(svg, "</g>"));
  EXPECT_EQ(count(svg, "<text"), count(svg, "</text>"));

  const auto drawn = drawn_stations(svg);
  ASSERT_EQ(drawn.size(), hull.stations().size());
  for (std::size_t i = 0; i < drawn.size(); ++i) {
    const auto& offsets = hull.stations()[i].offsets;
    // The extreme stations carry no offsets (Hull's rule): no polyline, no marker, only the group.
    EXPECT_EQ(drawn[i].polylines, offsets.empty() ? 0 : 1) << "station " << i + 1;
    EXPECT_EQ(drawn[i].polyline.size(), offsets.size()) << "station " << i + 1;
    EXPECT_EQ(drawn[i].circles.size(), offsets.size()) << "station " << i + 1;
  }
}

TEST(BodyPlanSvg, DrawsEveryInteriorStationOfTheBoxBargeAsOnePolyline) {
  const engine::Hull hull = box_barge();
  const std::string svg = body_plan_svg(hull);
  ASSERT_EQ(drawn_stations(svg).size(), hull.stations().size());
  EXPECT_EQ(count(svg, "<polyline"), hull.stations().size() - 2);
}

TEST(BodyPlanSvg, DrawsBoxBargeOffsetsAtPlusYForeAndMinusYAftWithZUp) {
  const engine::Hull hull = box_barge();
  const auto drawn = drawn_stations(body_plan_svg(hull));
  ASSERT_EQ(drawn.size(), hull.stations().size());
  int fore = 0, aft = 0;
  for (std::size_t i = 0; i < drawn.size(); ++i) {
    const engine::Station& s = hull.stations()[i];
    const bool is_fore = s.x_from_fp < 0.5 * hull.lpp();
    (is_fore ? fore : aft)++;
    EXPECT_EQ(drawn[i].side, is_fore ? "fore" : "aft") << "station " << i + 1;
    const double sign = is_fore ? 1.0 : -1.0;
    ASSERT_EQ(drawn[i].circles.size(), s.offsets.size());
    ASSERT_EQ(drawn[i].polyline.size(), s.offsets.size());
    for (std::size_t j = 0; j < s.offsets.size(); ++j) {
      const std::string where = "station " + std::to_string(i + 1) + " point " + std::to_string(j + 1);
      expect_close(drawn[i].circles[j].x, sign * s.offsets[j].y, where);
      expect_close(drawn[i].circles[j].y, -s.offsets[j].z, where);
      expect_close(drawn[i].polyline[j].x, sign * s.offsets[j].y, where);
      expect_close(drawn[i].polyline[j].y, -s.offsets[j].z, where);
    }
  }
  EXPECT_EQ(fore, 11);  // the FP end at x = -2.5 m and 10 stations to x = 47.5 m
  EXPECT_EQ(aft, 11);
}

TEST(BodyPlanSvg, IsTrueScaleSoDrawnBeamOverDraftIsBeamOverDraft) {
  const engine::Hull hull = box_barge();
  const std::string svg = body_plan_svg(hull, {.title = "", .width_px = 640.0});
  double x_min = 0.0, x_max = 0.0, y_min = 0.0, y_max = 0.0;
  for (const auto& s : drawn_stations(svg)) {
    for (const auto& c : s.circles) {
      x_min = std::min(x_min, c.x), x_max = std::max(x_max, c.x);
      y_min = std::min(y_min, c.y), y_max = std::max(y_max, c.y);
    }
  }
  const double beam = 20.0, draft = 5.0;  // configs/hulls/box-barge.toml
  expect_close(x_max - x_min, beam, "drawn beam");
  expect_close((x_max - x_min) / (y_max - y_min), beam / draft, "beam / draft");

  // The document's own aspect ratio is the viewBox's, so no viewer stretches one axis.
  EXPECT_EQ(svg.find("preserveAspectRatio"), std::string::npos);
  double vx = 0, vy = 0, vw = 0, vh = 0;
  ASSERT_EQ(std::sscanf(attribute(svg, 0, "viewBox").c_str(), "%lf %lf %lf %lf", &vx, &vy, &vw, &vh), 4);
  EXPECT_EQ(std::stod(attribute(svg, 0, "width")), 640.0);
  expect_close(std::stod(attribute(svg, 0, "width")) / std::stod(attribute(svg, 0, "height")), vw / vh,
               "aspect");
  EXPECT_LT(vx, x_min);
  EXPECT_GT(vx + vw, x_max);
  EXPECT_LT(vy, y_min);
  EXPECT_GT(vy + vh, y_max);
}

TEST(BodyPlanSvg, EscapesTheTitleItDrawsAndNames) {
  const std::string svg = body_plan_svg(box_barge(), {.title = "a <b> & \"c\" 'd'"});
  EXPECT_EQ(svg.find("<b>"), std::string::npos);
  EXPECT_EQ(svg.find("\"c\""), std::string::npos);
  EXPECT_EQ(count(svg, "a &lt;b&gt; &amp; &quot;c&quot; &apos;d&apos;"), 2u);  // <title> and the drawn title
}

TEST(XmlEscape, DropsForbiddenControlsAndReplacesInvalidUtf8) {
  EXPECT_EQ(xml_escape("x\x01y\tz"), "xy\tz");
  EXPECT_EQ(xml_escape("caf\xE9"), "caf\xEF\xBF\xBD");                            // a Latin-1 e-acute
  EXPECT_EQ(xml_escape("caf\xC3\xA9 \xE2\x86\x92"), "caf\xC3\xA9 \xE2\x86\x92");  // valid UTF-8 is kept
  EXPECT_EQ(xml_escape("\xED\xA0\x80"), "\xEF\xBF\xBD\xEF\xBF\xBD\xEF\xBF\xBD");  // a lone surrogate
}

TEST(BodyPlanSvg, TitlesTheDrawingWithTheParticularsAndTheLegend) {
  const std::string svg = body_plan_svg(box_barge(), {.title = "Box barge"});
  EXPECT_NE(svg.find(">Box barge</text>"), std::string::npos);
  EXPECT_NE(svg.find("Lpp 100 m, beam 20 m, draft 5 m, 22 stations"), std::string::npos);
  EXPECT_NE(svg.find("fore body \xE2\x86\x92 right"), std::string::npos);
  EXPECT_NE(svg.find("aft body \xE2\x86\x92 left"), std::string::npos);
  EXPECT_NE(body_plan_svg(box_barge()).find("<title>Body plan: box-barge</title>"), std::string::npos);
}

TEST(BodyPlanSvg, LabelsCoincidentStationsOnceWithTheirSmpNumbers) {
  const std::string svg = body_plan_svg(box_barge());
  // x_from_fp / (Lpp/20): 2.5 m is station 0.5, 47.5 m station 9.5; the identical boxes share a label.
  EXPECT_NE(svg.find(">0.5\xE2\x80\x93"
                     "9.5</text>"),
            std::string::npos);
  EXPECT_NE(svg.find(">10.5\xE2\x80\x93"
                     "19.5</text>"),
            std::string::npos);
  EXPECT_NE(svg.find(">-0.5</text>"), std::string::npos);
  EXPECT_NE(svg.find(">20.5</text>"), std::string::npos);
  EXPECT_NE(svg.find("<title>Station 9.5: x = 47.5 m aft of the FP, fore body, 8 offset points</title>"),
            std::string::npos);
}

TEST(BodyPlanSvg, DrawsASubmergedBulbAndPutsTheMidshipStationAft) {
  const engine::Hull hull = hull_with_a_bulb();
  const std::string svg = body_plan_svg(hull);
  const auto drawn = drawn_stations(svg);
  ASSERT_EQ(drawn.size(), 6u);
  EXPECT_EQ(drawn[1].side, "fore");
  ASSERT_EQ(drawn[1].polyline.size(), 3u);
  expect_close(drawn[1].polyline[1].x, 0.5, "bulb point y");
  expect_close(drawn[1].polyline[1].y, 1.5, "bulb point depth");
  EXPECT_NE(svg.find("3 offset points, fully submerged"), std::string::npos);
  EXPECT_EQ(drawn[3].side, "aft");  // x = 5 m = Lpp/2
  expect_close(drawn[3].circles[0].x, -1.5, "midship waterline point");
}

}  // namespace
}  // namespace seasweep::io
