#include "io/store/resume_rules.hpp"

#include <cstddef>

namespace seasweep::io {
namespace {

std::string shown_hash(const std::string& h) { return h.empty() ? "(none)" : h; }

std::string listed(const std::vector<double>& values) {
  std::string s;
  for (double v : values) s += (s.empty() ? "" : ", ") + std::to_string(v);
  return "[" + s + "]";
}

void compare_axis(const char* name, const std::vector<double>& stored, const std::vector<double>& now,
                  std::vector<std::string>& out) {
  if (stored != now)
    out.push_back(std::string(name) + " differ (store " + listed(stored) + ", config " + listed(now) + ")");
}

}  // namespace

ResumeDifferences resume_differences(const StoreSpec& stored, const ResumeExpectation& expected) {
  ResumeDifferences d;
  if (expected.axes) {
    compare_axis("the headings", stored.headings_deg, expected.axes->headings_deg, d.layout);
    compare_axis("the Froude numbers", stored.froude_numbers, expected.axes->froude_numbers, d.layout);
    compare_axis("the wave steepnesses", stored.wave_steepness, expected.axes->wave_steepness, d.layout);
    compare_axis("the wavelength ratios", stored.wavelength_ratios, expected.axes->wavelength_ratios,
                 d.layout);
    bool same_hulls = stored.hulls.size() == expected.hull_sha256.size();
    for (std::size_t i = 0; same_hulls && i < stored.hulls.size(); ++i)
      same_hulls = stored.hulls[i].name == expected.hull_sha256[i].first;
    if (!same_hulls) {
      std::string store_names, config_names;
      for (const HullInfo& h : stored.hulls)
        store_names += (store_names.empty() ? "'" : ", '") + h.name + "'";
      for (const auto& h : expected.hull_sha256)
        config_names += (config_names.empty() ? "'" : ", '") + h.first + "'";
      d.layout.push_back("the hulls differ (store " + store_names + "; config " + config_names + ")");
    }
  }
  if (!expected.config_sha256.empty() && expected.config_sha256 != stored.config_sha256) {
    d.inputs.push_back(
        "the sweep config differs from the one the store was made with (config_sha256 stored " +
        shown_hash(stored.config_sha256) + ", now " + expected.config_sha256 + ")");
  }
  for (const auto& [name, sha] : expected.hull_sha256) {
    const HullInfo* found = nullptr;
    for (const HullInfo& h : stored.hulls)
      if (h.name == name) found = &h;
    if (found == nullptr) {
      if (!expected.axes) d.layout.push_back("hull '" + name + "' is not in the store");
    } else if (!sha.empty() && sha != found->input_sha256) {
      d.inputs.push_back("hull '" + name + "': its input file " + found->input_file +
                         " changed (sha256 stored " + shown_hash(found->input_sha256) + ", now " + sha + ")");
    }
  }
  return d;
}

std::string resume_refusal(const ResumeDifferences& differences, bool force) {
  if (differences.layout.empty() && (differences.inputs.empty() || force)) return "";
  std::string message = "refusing to resume:";
  for (const std::string& m : differences.layout) message += "\n  " + m;
  for (const std::string& m : differences.inputs) message += "\n  " + m;
  if (!differences.layout.empty()) {
    message +=
        "\n  (the store's conditions cannot be continued with other axes or hulls, not even with --force; "
        "start a new store: --overwrite instead of --resume, or another --out)";
  } else {
    message +=
        "\n  (--force resumes anyway, keeping the store's axes and hulls, and records that in its history; "
        "or rerun "
        "with --overwrite instead of --resume to start a new store)";
  }
  return message;
}

}  // namespace seasweep::io
