#include "io/config/points_table.hpp"

#include <algorithm>
#include <map>

#include "io/name_check.hpp"

namespace seasweep::io {
namespace {

constexpr const char* kMotion = "motion";
constexpr const char* kRelative = "relative";

}  // namespace

std::vector<engine::ShipPointRequest> read_points_table(TomlTable& root) {
  std::vector<engine::ShipPointRequest> points;
  std::map<std::string, std::size_t> seen;  // name -> index in the file
  std::size_t index = 0;
  for (TomlTable& t : root.tables("points", false)) {
    engine::ShipPointRequest p;
    p.name = t.string("name", true).value_or("");
    if (t.holds("name") && p.name.empty()) {
      t.problem("name", "is empty; expected the point's name");
    } else if (auto c = control_character(p.name)) {
      t.problem("name", "holds " + *c + "; expected printable text");
    } else if (!p.name.empty()) {
      if (auto [it, fresh] = seen.emplace(p.name, index); !fresh) {
        t.problem("name", "repeats \"" + p.name + "\" of points[" + std::to_string(it->second) +
                              "]; expected a name unique among the points");
      }
    }
    // TomlTable::number refuses inf and nan.
    p.x_from_fp = t.number("x_from_fp_m", true).value_or(0.0);
    p.y = t.number("y_m", true).value_or(0.0);
    p.z = t.number("z_m", true).value_or(0.0);
    p.motion = p.relative = false;
    const std::optional<std::vector<std::string>> roles = t.strings("roles", true);
    if (roles && roles->empty()) {
      t.problem("roles", "is empty; expected [\"motion\"], [\"relative\"] or [\"motion\", \"relative\"]");
    }
    for (const std::string& r : roles.value_or(std::vector<std::string>{})) {
      bool& flag = r == kMotion ? p.motion : p.relative;
      if (r != kMotion && r != kRelative) {
        t.problem("roles", "found '" + r + "'; expected \"motion\" or \"relative\"");
      } else if (flag) {
        t.problem("roles", "repeats '" + r + "'; expected each role once");
      } else {
        flag = true;
      }
    }
    t.reject_unknown_keys();
    points.push_back(std::move(p));
    ++index;
  }
  return points;
}

std::string write_points_table(const std::vector<engine::ShipPointRequest>& points) {
  std::string o;
  for (const engine::ShipPointRequest& p : points) {
    std::string roles;
    if (p.motion) roles += toml_string(kMotion);
    if (p.relative) roles += (roles.empty() ? "" : ", ") + toml_string(kRelative);
    o += "\n[[points]]\nname = " + toml_string(p.name) + "\nx_from_fp_m = " + toml_number(p.x_from_fp) +
         "\ny_m = " + toml_number(p.y) + "\nz_m = " + toml_number(p.z) + "\nroles = [" + roles + "]\n";
  }
  return o;
}

std::vector<engine::ShipPointRequest> merge_points(std::vector<engine::ShipPointRequest> hull,
                                                   const std::vector<engine::ShipPointRequest>& sweep) {
  for (const engine::ShipPointRequest& s : sweep) {
    auto it = std::find_if(hull.begin(), hull.end(),
                           [&](const engine::ShipPointRequest& h) { return h.name == s.name; });
    if (it != hull.end()) {
      *it = s;
    } else {
      hull.push_back(s);
    }
  }
  return hull;
}

}  // namespace seasweep::io
