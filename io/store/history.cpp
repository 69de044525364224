#include "io/store/history.hpp"

#include <ctime>
#include <set>
#include <sstream>

#include "io/store/hdf5.hpp"

namespace seasweep::io {

std::string format_record(const ResumeRecord& r) {
  std::string s = r.time + " seasweep=" + r.seasweep_version + " resume force=" + (r.force ? "1" : "0") +
                  " config_sha256=" + r.config_sha256 + " computed=";
  s += r.computed ? std::to_string(*r.computed) : std::string("unknown");
  if (!r.conditions.empty()) s += " conditions=" + r.conditions;
  return s;
}

std::optional<ResumeRecord> parse_record(const std::string& line) {
  std::istringstream in(line);
  ResumeRecord r;
  std::string token;
  in >> r.time;
  bool resume = false, version = false;
  while (in >> token) {
    if (token == "resume") {
      resume = true;
      continue;
    }
    const std::size_t eq = token.find('=');
    if (eq == std::string::npos) return std::nullopt;
    const std::string key = token.substr(0, eq), value = token.substr(eq + 1);
    if (key == "seasweep") {
      r.seasweep_version = value;
      version = true;
    } else if (key == "force") {
      r.force = value == "1";
    } else if (key == "config_sha256") {
      r.config_sha256 = value;
    } else if (key == "computed") {
      if (value != "unknown") r.computed = static_cast<std::size_t>(std::stoull(value));
    } else if (key == "conditions") {
      r.conditions = value;
    }
  }
  if (!resume || !version) return std::nullopt;
  return r;
}

std::string id_ranges(const std::vector<std::size_t>& ids) {
  std::string s;
  for (std::size_t i = 0; i < ids.size();) {
    std::size_t j = i;
    while (j + 1 < ids.size() && ids[j + 1] == ids[j] + 1) ++j;
    s += (s.empty() ? "" : ",") + std::to_string(ids[i]);
    if (j > i) s += "-" + std::to_string(ids[j]);
    i = j + 1;
  }
  return s;
}

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buffer[32];
  std::strftime(buffer, sizeof(buffer), "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buffer;
}

std::vector<std::string> read_history(hid_t file, const std::string& path) {
  const h5::Where w{path, "/"};
  std::vector<std::string> lines;
  if (!h5::has_attribute(file, kHistoryAttribute, w)) return lines;
  std::istringstream in(h5::read_text_attribute(file, kHistoryAttribute, w));
  std::string line;
  while (std::getline(in, line))
    if (!line.empty()) lines.push_back(line);
  return lines;
}

void write_history(hid_t file, const std::string& path, const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& l : lines) text += l + "\n";
  h5::write_attribute(file, kHistoryAttribute, text, {path, "/"});
}

std::vector<std::string> history_warnings(const StoreSpec& spec, const std::vector<std::string>& lines) {
  std::set<std::string> versions, configs;
  bool forced = false;
  for (const std::string& line : lines) {
    const std::optional<ResumeRecord> r = parse_record(line);
    if (!r) continue;
    if (r->seasweep_version != spec.seasweep_version) versions.insert(r->seasweep_version);
    if (!r->config_sha256.empty() && r->config_sha256 != spec.config_sha256) configs.insert(r->config_sha256);
    forced = forced || r->force;
  }
  std::vector<std::string> out;
  if (!versions.empty()) {
    std::string v;
    for (const std::string& x : versions) v += (v.empty() ? "" : ", ") + x;
    out.push_back("the store mixes SeaSweep versions: created by " + spec.seasweep_version + ", resumed by " +
                  v + "; conditions computed by different versions may differ");
  }
  if (!configs.empty()) {
    out.push_back("the store mixes sweep configs: " + std::to_string(configs.size()) +
                  " forced resume(s) ran with a config other than the stored one (config_sha256 " +
                  spec.config_sha256 + "); the stored config and section tables describe the first run only");
  } else if (forced) {
    out.push_back("the store was resumed with --force (a hull file changed); see the history");
  }
  return out;
}

}  // namespace seasweep::io
