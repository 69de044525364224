// seasweep inspect STORE [--json] [--verify] [--conditions] [--status NAME]
#include <cstdio>
#include <functional>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "apps/seasweep/commands.hpp"
#include "apps/seasweep/json.hpp"
#include "io/errors.hpp"
#include "io/store/history.hpp"
#include "io/store/reader.hpp"

namespace seasweep::apps {
namespace {

// The status a condition has before it is committed.
constexpr const char* kPendingStatus = "pending";
constexpr engine::ConditionStatus kStatuses[] = {
    engine::ConditionStatus::not_computed,      engine::ConditionStatus::ok,
    engine::ConditionStatus::ok_with_warnings,  engine::ConditionStatus::numerical_failure,
    engine::ConditionStatus::invalid_input,     engine::ConditionStatus::internal_error,
    engine::ConditionStatus::roll_not_converged};

// One condition of the store with its status ("pending" when not yet committed) and message.
struct ConditionLine {
  std::size_t id;
  std::string hull, status, message;
  double heading, froude, steepness;
};

using ConditionFilter = std::function<bool(bool done, std::int8_t status, const std::string& name)>;

std::vector<ConditionLine> condition_lines(const io::StoreReader& reader, const ConditionFilter& keep) {
  const io::StoreSpec& spec = reader.spec();
  const engine::ConditionGrid grid = reader.grid();
  const std::vector<std::uint8_t> done = reader.done();
  const std::vector<std::int8_t> status = reader.status();
  std::vector<ConditionLine> out;
  for (std::size_t id = 0; id < done.size(); ++id) {
    const std::string name = done[id] ? engine::status_name(static_cast<engine::ConditionStatus>(status[id]))
                                      : std::string(kPendingStatus);
    if (!keep(done[id] != 0, status[id], name)) continue;
    const engine::ConditionIndex i = grid.index(id);
    out.push_back({id, spec.hulls[i.hull].name, name, done[id] ? reader.text("message", id) : std::string(),
                   spec.headings_deg[i.heading], spec.froude_numbers[i.froude],
                   spec.wave_steepness[i.steepness]});
  }
  return out;
}

// The committed conditions without data (a negative status, e.g. roll_not_converged), with their
// messages: "failed" in the summary must not hide why.
std::vector<ConditionLine> failed_conditions(const io::StoreReader& reader) {
  return condition_lines(
      reader, [](bool done, std::int8_t status, const std::string&) { return done && status < 0; });
}

Json json_condition(const ConditionLine& f) {
  return {{"condition_id", f.id},          {"hull", f.hull},
          {"heading_deg", f.heading},      {"froude_number", f.froude},
          {"wave_steepness", f.steepness}, {"status", f.status},
          {"message", f.message}};
}

Json json_conditions(const std::vector<ConditionLine>& lines) {
  Json a = Json::array();
  for (const ConditionLine& f : lines) a.push_back(json_condition(f));
  return a;
}

void print_condition(const ConditionLine& f) {
  std::printf("    %zu: hull %s, heading %g deg, Fn %g, lambda/H %g: %s%s%s\n", f.id, f.hull.c_str(),
              f.heading, f.froude, f.steepness, f.status.c_str(), f.message.empty() ? "" : ": ",
              f.message.c_str());
}

// Lines of failed conditions the summary prints before "... and N more".
constexpr std::size_t kFailedLinesShown = 20;

struct InspectOptions {
  std::string path;
  bool json = false;
  bool verify = false;
  bool conditions = false;
  std::string status;  // empty: every status
};

void run(const InspectOptions& o) {
  const io::StoreReader reader(o.path);
  const bool json = o.json;
  if (o.verify) {
    // Every chunk is read, so each Fletcher32 checksum is checked; corruption is exit 3.
    const std::vector<std::string> problems = reader.verify();
    for (const std::string& p : problems) std::cerr << p << "\n";
    if (!problems.empty()) {
      throw io::StoreError(o.path, "",
                           std::to_string(problems.size()) +
                               " part(s) of the store cannot be read (listed above); the store is damaged: "
                               "rerun the affected conditions into a new store");
    }
    if (!json) std::printf("verified: every chunk of %s passed its checksum\n", o.path.c_str());
  }
  std::optional<std::vector<ConditionLine>> listed;
  if (o.conditions || !o.status.empty())
    listed = condition_lines(reader, [&o](bool, std::int8_t, const std::string& name) {
      return o.status.empty() || name == o.status;
    });
  const io::StoreSummary s = reader.summary();
  const io::StoreSpec& spec = reader.spec();
  const std::vector<std::string> history = reader.history();
  const std::vector<std::string> warnings = io::history_warnings(spec, history);
  for (const std::string& w : warnings) std::cerr << "warning: " << w << "\n";
  const std::vector<ConditionLine> failed = failed_conditions(reader);
  if (json) {
    Json j = {{"path", s.path},
              {"config_sha256", s.config_sha256},
              {"seasweep_version", s.seasweep_version},
              {"schema_version", s.schema_version},
              {"hulls", s.hulls},
              {"headings_deg", spec.headings_deg},
              {"froude_numbers", spec.froude_numbers},
              {"wave_steepness", spec.wave_steepness},
              {"wavelength_ratios", spec.wavelength_ratios},
              {"loads", s.loads},
              {"pressures", s.pressures},
              {"coefficients", s.coefficients},
              {"conditions", s.conditions},
              {"done", s.done},
              {"ok", s.ok},
              {"warnings", s.warnings},
              {"failed", s.failed},
              {"pending", s.pending},
              {"shard", spec.shard_count ? Json(std::to_string(spec.shard_index + 1) + "/" +
                                                std::to_string(spec.shard_count))
                                         : Json()},
              {"failed_conditions", json_conditions(failed)},
              {"history", history},
              {"history_warnings", warnings}};
    if (listed) j["condition_list"] = json_conditions(*listed);
    print_json(std::cout, j);
    return;
  }
  std::printf("%s\n  SeaSweep %s, schema %lld, config sha256 %s\n", s.path.c_str(),
              s.seasweep_version.c_str(), static_cast<long long>(s.schema_version), s.config_sha256.c_str());
  std::printf("  hulls (%zu):", s.hulls.size());
  for (const std::string& h : s.hulls) std::printf(" %s", h.c_str());
  std::printf(
      "\n  axes: %zu headings x %zu Froude numbers x %zu wave steepnesses, %zu wavelength ratios%s%s%s\n",
      s.headings, s.froude_numbers, s.steepnesses, s.wavelength_ratios, s.loads ? ", loads" : "",
      s.pressures ? ", pressures" : "", s.coefficients ? ", coefficients" : "");
  std::printf("  conditions: %zu in all, %zu done (%zu ok, %zu with warnings, %zu failed), %zu pending\n",
              s.conditions, s.done, s.ok, s.warnings, s.failed, s.pending);
  if (spec.shard_count)
    std::printf("  shard %zu/%zu (a resume continues this slice)\n", spec.shard_index + 1, spec.shard_count);
  if (!history.empty()) {
    std::printf("  history (%zu resume(s)):\n", history.size());
    for (const std::string& h : history) std::printf("    %s\n", h.c_str());
  }
  if (listed) {
    std::printf("  conditions%s%s (id: condition: status: message): %zu\n",
                o.status.empty() ? "" : " with status ", o.status.c_str(), listed->size());
    for (const ConditionLine& f : *listed) print_condition(f);
    return;
  }
  if (!failed.empty()) std::printf("  failed conditions (id: condition: status: message):\n");
  for (std::size_t k = 0; k < failed.size() && k < kFailedLinesShown; ++k) print_condition(failed[k]);
  if (failed.size() > kFailedLinesShown)
    std::printf("    ... and %zu more (--conditions --status NAME or --json lists all)\n",
                failed.size() - kFailedLinesShown);
}

}  // namespace

void add_inspect_command(CLI::App& app) {
  auto o = std::make_shared<InspectOptions>();
  CLI::App* cmd = app.add_subcommand(
      "inspect", "Summarise a store: hulls, axes, conditions done / failed / pending, config hash");
  cmd->add_option("store", o->path, "SeaSweep store (HDF5)")->required();
  cmd->add_flag("--json", o->json, "Print JSON");
  cmd->add_flag("--verify", o->verify,
                "Read every chunk and check its checksum; exit 3 naming each damaged variable and condition");
  cmd->add_flag("--conditions", o->conditions, "List every condition with its status and message");
  std::vector<std::string> names{kPendingStatus};
  for (const engine::ConditionStatus s : kStatuses) names.emplace_back(engine::status_name(s));
  cmd->add_option("--status", o->status, "List only the conditions with this status (implies --conditions)")
      ->check(CLI::IsMember(names));
  cmd->footer(
      "Examples:\n  seasweep inspect configs/sweeps/quickstart.h5 --json\n"
      "  seasweep inspect configs/sweeps/quickstart.h5 --conditions --status roll_not_converged\n"
      "  seasweep inspect configs/sweeps/quickstart.h5 --verify");
  cmd->callback([o] { run(*o); });
}

}  // namespace seasweep::apps
