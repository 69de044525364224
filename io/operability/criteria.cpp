#include "io/operability/criteria.hpp"

#include <array>
#include <cctype>
#include <utility>

#include "io/config/toml_fields.hpp"

namespace seasweep::io {
namespace {

constexpr std::array<std::pair<CriterionQuantity, const char*>, 8> kQuantities{{
    {CriterionQuantity::rms_roll_deg, "rms_roll_deg"},
    {CriterionQuantity::rms_pitch_deg, "rms_pitch_deg"},
    {CriterionQuantity::rms_vertical_acceleration_g, "rms_vertical_acceleration_g"},
    {CriterionQuantity::rms_lateral_acceleration_g, "rms_lateral_acceleration_g"},
    {CriterionQuantity::slamming_probability, "slamming_probability"},
    {CriterionQuantity::deck_wetness_probability, "deck_wetness_probability"},
    {CriterionQuantity::slamming_per_hour, "slamming_per_hour"},
    {CriterionQuantity::deck_wetness_per_hour, "deck_wetness_per_hour"},
}};

bool is_slamming(CriterionQuantity q) {
  return q == CriterionQuantity::slamming_probability || q == CriterionQuantity::slamming_per_hour;
}

// One coordinate given as `<metres_key>` or `<scaled_key>` (exactly one of them).
void coordinate(TomlTable& t, const std::string& metres_key, const std::string& scaled_key, double& value,
                CriteriaPoint::Scale& scale) {
  const auto m = t.number(metres_key, false);
  const auto h = t.number(scaled_key, false);
  if (m && h) t.problem(scaled_key, "give either " + metres_key + " or " + scaled_key + ", not both");
  if (!m && !h) t.problem(metres_key, "missing: expected " + metres_key + " (m) or " + scaled_key);
  value = m ? *m : h.value_or(0.0);
  scale = m || !h ? CriteriaPoint::Scale::metres : CriteriaPoint::Scale::hull;
}

bool needs_point(CriterionQuantity q) {
  return q != CriterionQuantity::rms_roll_deg && q != CriterionQuantity::rms_pitch_deg;
}

std::string quantity_list() {
  std::string s;
  for (const auto& [q, name] : kQuantities) s += (s.empty() ? "" : ", ") + std::string(name);
  return s;
}

}  // namespace

std::string quantity_name(CriterionQuantity q) {
  for (const auto& [k, name] : kQuantities)
    if (k == q) return name;
  return "?";
}

CriteriaPoint CriteriaPoint::resolved(double lpp, double beam, double draft) const {
  CriteriaPoint p = *this;
  if (x_scale == Scale::hull) p.x_from_fp *= lpp;
  if (y_scale == Scale::hull) p.y *= beam;
  if (z_scale == Scale::hull) p.z *= draft;
  p.x_scale = p.y_scale = p.z_scale = Scale::metres;
  return p;
}

std::string Criterion::label() const { return quantity_name(quantity) + (point.empty() ? "" : "@" + point); }

Criteria parse_criteria(const std::string& text, const std::string& file) {
  const toml::table doc = parse_toml_text(text, file);
  TomlProblems problems(file);
  TomlTable root(doc, "", problems);
  Criteria c;
  c.file = file;
  if (auto schema = root.string("schema", true); schema && *schema != "seasweep-criteria-1")
    root.problem("schema", "is \"" + *schema + "\"; expected \"seasweep-criteria-1\"");
  c.name = root.string("name", true).value_or("");
  for (char ch : c.name)
    if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-' || ch == '.')) {
      root.problem("name", "\"" + c.name +
                               "\" may hold only letters, digits, '_', '-' and '.' (it names a store group)");
      break;
    }
  c.source = root.string("source", false).value_or("");
  for (TomlTable& p : root.tables("points", false)) {
    CriteriaPoint pt;
    pt.name = p.string("name", true).value_or("");
    coordinate(p, "x_from_fp_m", "x_from_fp_lpp", pt.x_from_fp, pt.x_scale);
    coordinate(p, "y_m", "y_beam", pt.y, pt.y_scale);
    coordinate(p, "z_m", "z_draft", pt.z, pt.z_scale);
    for (const CriteriaPoint& q : c.points)
      if (q.name == pt.name) p.problem("name", "point \"" + pt.name + "\" is defined twice");
    p.reject_unknown_keys();
    c.points.push_back(pt);
  }
  auto tables = root.tables("criteria", true);
  if (tables.empty()) root.problem("criteria", "no [[criteria]]: expected at least one limit");
  for (TomlTable& t : tables) {
    Criterion k;
    const std::string q = t.string("quantity", true).value_or("");
    bool known = false;
    for (const auto& [key, name] : kQuantities)
      if (q == name) k.quantity = key, known = true;
    if (!known && !q.empty())
      t.problem("quantity", "\"" + q + "\" is not a criterion; expected one of " + quantity_list());
    const auto limit = t.number("limit", true);
    if (limit && !(*limit > 0.0)) t.problem("limit", "must be positive");
    k.limit = limit.value_or(0.0);
    if (known && needs_point(k.quantity)) {
      // `stored_point` names a point of the store's [[points]], checked per hull by evaluate_operability.
      const auto stored = t.string("stored_point", false);
      if (stored && t.holds("point")) {
        t.problem("stored_point",
                  "give either point (the file's [[points]]) or stored_point (the store's), not both");
      } else if (stored) {
        k.point = *stored;
        k.stored = true;
        if (k.point.empty())
          t.problem("stored_point", "is empty; expected the name of a point stored with the motions");
      } else {
        k.point = t.string("point", true).value_or("");
        bool found = k.point.empty();
        for (const CriteriaPoint& p : c.points) found = found || p.name == k.point;
        if (!found) t.problem("point", "\"" + k.point + "\" is not one of the file's [[points]]");
      }
    } else if (known) {
      if (auto p = t.string("point", false))
        t.problem("point", quantity_name(k.quantity) + " takes no point");
      if (auto p = t.string("stored_point", false))
        t.problem("stored_point", quantity_name(k.quantity) + " takes no point");
    }
    if (known && is_slamming(k.quantity)) {
      if (auto v = t.number("threshold_velocity_m_s", false)) {
        if (!(*v >= 0.0)) t.problem("threshold_velocity_m_s", "must be >= 0");
        k.threshold_velocity = *v;
      }
    }
    if (known &&
        (k.quantity == CriterionQuantity::slamming_probability ||
         k.quantity == CriterionQuantity::deck_wetness_probability) &&
        limit && *limit > 1.0)
      t.problem("limit", "a probability must be at most 1");
    t.reject_unknown_keys();
    c.criteria.push_back(k);
  }
  root.reject_unknown_keys();
  problems.throw_if_any();
  return c;
}

Criteria load_criteria(const std::string& path) { return parse_criteria(read_text_file(path), path); }

}  // namespace seasweep::io
