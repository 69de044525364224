#include "io/sweep/sweep_runner.hpp"

#include <cstdlib>
#include <filesystem>

#include "engine/condition/prepared_hull.hpp"
#include "engine/errors.hpp"
#include "engine/hull/hydrostatics.hpp"
#include "engine/loads/hull_pressure.hpp"
#include "engine/strip/strip_model.hpp"
#include "io/config/condition_inputs.hpp"
#include "io/errors.hpp"
#include "io/store/writer.hpp"
#include "io/sweep/section_cache.hpp"
#include "io/sweep/sweep_estimate.hpp"

namespace seasweep::io {
namespace {

// The store first, then the observer: an observer never sees a result the store did not commit.
class TeeSink : public engine::ResultSink {
 public:
  TeeSink(engine::ResultSink* first, engine::ResultSink* second) : first_(first), second_(second) {}
  void write(std::size_t hull, const engine::ConditionResult& r) override {
    if (first_) first_->write(hull, r);
    if (second_) second_->write(hull, r);
  }
  void hull_prepared(std::size_t hull, const engine::PreparedHull& p) override {
    if (first_) first_->hull_prepared(hull, p);
    if (second_) second_->hull_prepared(hull, p);
  }

 private:
  engine::ResultSink* first_;
  engine::ResultSink* second_;
};

std::optional<long> env_number(const char* name) {
  const char* v = std::getenv(name);
  if (!v || !*v) return std::nullopt;
  char* end = nullptr;
  const long n = std::strtol(v, &end, 10);
  if (*end != '\0')
    throw ConfigError(std::string("environment variable ") + name + " = '" + v + "': expected an integer");
  return n;
}

}  // namespace

Shard parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  try {
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    std::size_t used_k = 0, used_n = 0;
    const long k = std::stol(text.substr(0, slash), &used_k), n = std::stol(text.substr(slash + 1), &used_n);
    if (used_k != slash || used_n != text.size() - slash - 1 || n < 1 || k < 1 || k > n)
      throw std::invalid_argument("range");
    return {static_cast<std::size_t>(k - 1), static_cast<std::size_t>(n)};
  } catch (const std::logic_error&) {
    throw ConfigError("--shard '" + text + "': expected K/N with 1 <= K <= N, e.g. --shard 2/3");
  }
}

std::optional<Shard> shard_from_slurm_environment() {
  const auto id = env_number("SLURM_ARRAY_TASK_ID"), count = env_number("SLURM_ARRAY_TASK_COUNT");
  if (!id || !count) return std::nullopt;
  const long first = env_number("SLURM_ARRAY_TASK_MIN").value_or(0);
  const long k = *id - first;
  if (*count < 1 || k < 0 || k >= *count) {
    throw ConfigError("SLURM_ARRAY_TASK_ID = " + std::to_string(*id) + " with SLURM_ARRAY_TASK_MIN = " +
                      std::to_string(first) + " and SLURM_ARRAY_TASK_COUNT = " + std::to_string(*count) +
                      " does not name a shard; use a contiguous --array range");
  }
  return Shard{static_cast<std::size_t>(k), static_cast<std::size_t>(*count)};
}

std::vector<ShipRecord> ship_records(const SweepConfig& config, const std::vector<engine::ShipModel>& ships) {
  std::vector<ShipRecord> records;
  for (const engine::ShipModel& m : ships) {
    ShipRecord r;
    r.hydrostatics = engine::compute_hydrostatics(m.hull, m.mass, m.model);
    if (config.outputs.pressures)
      r.pressure_points =
          engine::pressure_points(engine::make_strip_model(m), m.hull, m.options.pressure_sections);
    records.push_back(std::move(r));
  }
  return records;
}

StoreSpec store_spec(const SweepConfig& config, const std::vector<engine::ShipModel>& ships,
                     const std::vector<ShipRecord>& records) {
  StoreSpec spec;
  spec.config_text = config.text;
  spec.config_sha256 = config.sha256;
  spec.seasweep_version = SEASWEEP_VERSION;
  spec.headings_deg = config.matrix.headings_deg;
  spec.froude_numbers = config.matrix.froude_numbers;
  spec.wave_steepness = config.matrix.wave_steepness;
  spec.wavelength_ratios = config.matrix.wavelength_ratios;
  if (!config.user_axes.speeds.empty())
    spec.user_axes.emplace_back(axis_key(config.user_axes.speed), config.user_axes.speeds);
  if (!config.user_axes.wavelengths.empty())
    spec.user_axes.emplace_back(axis_key(config.user_axes.wavelength), config.user_axes.wavelengths);
  spec.loads = config.outputs.loads;
  spec.pressures = config.outputs.pressures;
  spec.coefficients = config.outputs.coefficients;
  for (std::size_t i = 0; i < ships.size(); ++i) {
    const engine::ShipModel& m = ships[i];
    spec.hulls.push_back(make_hull_info(config.hulls[i].name, m.title, config.hulls[i].file,
                                        config.hulls[i].file_sha256, m.hull, records.at(i).hydrostatics,
                                        m.model));
    HullInfo& info = spec.hulls.back();
    const std::vector<engine::PreparedPoint> points =
        engine::prepared_points(m.points, records.at(i).hydrostatics.origin_from_fp);
    for (std::size_t p = 0; p < points.size(); ++p) {
      info.point_name.push_back(m.points[p].name);
      info.point_x.push_back(points[p].at.x);
      info.point_y.push_back(points[p].at.y);
      info.point_z.push_back(points[p].at.z);
      info.point_roles.push_back(points[p].motion && points[p].relative ? "motion relative"
                                 : points[p].motion                     ? "motion"
                                                                        : "relative");
    }
    if (config.outputs.pressures) {
      for (const engine::PressurePoint& p : records.at(i).pressure_points) {
        spec.hulls.back().pressure_point_x.push_back(p.x);
        spec.hulls.back().pressure_point_y.push_back(p.y);
        spec.hulls.back().pressure_point_z.push_back(p.z);
      }
    }
  }
  if (!ships.empty()) {
    spec.gravity = ships.front().hull.gravity();
    spec.water_density = ships.front().hull.water_density();
  }
  return spec;
}

SweepOutcome run_sweep_to_store(const SweepConfig& config, const SweepRequest& request) {
  check_sweep_limits(config, request.threads);  // before any store or work
  const std::vector<engine::ShipModel> ships = sweep_ships(config);
  const std::vector<ShipRecord> records = ship_records(config, ships);
  SweepOutcome outcome;
  outcome.store = request.store;

  // Every hull's shared section table, read before the store is touched, so that a missing or
  // mismatched cache stops the sweep with its message and changes nothing.
  std::vector<std::shared_ptr<const std::vector<engine::SectionCell>>> section_cells;
  if (!request.sections_cache.empty()) {
    section_cells.resize(ships.size());
    for (std::size_t h = 0; h < ships.size(); ++h) {
      std::optional<engine::SectionTableBuilder> builder;
      try {
        builder.emplace(engine::section_table_builder(ships[h], config.section_options));
      } catch (const engine::ModelError&) {
        continue;  // no table to share: the graph records the hull's conditions as invalid input
      }
      section_cells[h] = std::make_shared<const std::vector<engine::SectionCell>>(read_section_cache(
          section_cache_path(request.sections_cache, config.hulls[h].name), config.hulls[h].name,
          section_cache_key(ships[h], config.hulls[h].file_sha256, config.section_options),
          builder->section_count() * builder->frequency_count()));
    }
  }

  std::optional<StoreWriter> writer;
  std::optional<Shard> shard = request.shard;
  if (request.store.empty()) {
    // No store: every condition of the slice is computed and only observed.
  } else if (request.resume && !holds_no_store(request.store)) {
    ResumeExpectation expected;
    expected.config_sha256 = config.sha256;
    for (const SweepHull& h : config.hulls) expected.hull_sha256.emplace_back(h.name, h.file_sha256);
    expected.axes = ResumeAxes{config.matrix.headings_deg, config.matrix.froude_numbers,
                               config.matrix.wave_steepness, config.matrix.wavelength_ratios};
    expected.force = request.force;
    expected.seasweep_version = SEASWEEP_VERSION;
    writer.emplace(StoreWriter::resume(request.store, expected));
    outcome.notes = writer->forced_mismatches();
    for (const std::string& w : writer->warnings()) outcome.notes.push_back("warning: " + w);
    const StoreSpec& stored = writer->spec();
    // A shard's store knows its slice: a resume without --shard continues that slice, and one
    // with another slice is refused (its store could no longer be merged).
    if (stored.shard_count > 0) {
      const Shard recorded{stored.shard_index, stored.shard_count};
      if (!shard) {
        shard = recorded;
      } else if (shard->index != recorded.index || shard->count != recorded.count) {
        throw StoreError(request.store, "",
                         "the store is shard " + std::to_string(recorded.index + 1) + "/" +
                             std::to_string(recorded.count) + " but --shard " +
                             std::to_string(shard->index + 1) + "/" + std::to_string(shard->count) +
                             " was asked for; resume it with --shard " + std::to_string(recorded.index + 1) +
                             "/" + std::to_string(recorded.count) + " (or without --shard)");
      }
    }
    // The points shape and fill point_motion and relative_motion: a changed point would mix two sets.
    const StoreSpec fresh = store_spec(config, ships, records);
    for (std::size_t i = 0; i < config.hulls.size(); ++i) {
      const HullInfo &a = stored.hulls[i], &b = fresh.hulls[i];
      if (a.point_name != b.point_name || a.point_x != b.point_x || a.point_y != b.point_y ||
          a.point_z != b.point_z || a.point_roles != b.point_roles) {
        throw StoreError(
            request.store, "",
            "hull '" + a.name +
                "': the config's [[points]] differ from the store's, so its "
                "conditions cannot be resumed even with --force; start a new store (another --out, "
                "or delete this one)");
      }
    }
  } else {
    bool replace = request.overwrite;
    if (request.resume) {
      std::error_code ec;
      if (!std::filesystem::exists(request.store, ec)) {
        outcome.notes.push_back("no store at " + request.store + " to resume: starting a new one");
      } else {
        // The stub of a creation that was killed (store_file.hpp): nothing in it to keep.
        outcome.notes.push_back(request.store + " holds no store yet (" +
                                std::to_string(std::filesystem::file_size(request.store, ec)) +
                                " bytes, left by an interrupted creation): starting a new one");
        replace = true;
      }
    }
    StoreSpec spec = store_spec(config, ships, records);
    if (shard) {
      spec.shard_index = shard->index;
      spec.shard_count = shard->count;
    }
    writer.emplace(StoreWriter::create(request.store, spec, replace));
  }

  // Physically doubtful hulls (negative GM, mass or beam mismatches) are computed, with a note.
  for (std::size_t i = 0; i < ships.size(); ++i) {
    for (const std::string& w : records[i].hydrostatics.warnings)
      outcome.notes.push_back("hull '" + ships[i].hull.name() + "': " + w);
  }

  engine::SweepPlan plan;
  for (const engine::ShipModel& s : ships) plan.hulls.push_back(&s);
  plan.matrix = config.matrix;
  plan.section_options = config.section_options;
  plan.solve_options = config.solve_options;
  plan.section_cells = section_cells;
  for (const SweepHull& h : config.hulls)
    plan.condition_inputs.push_back(condition_inputs(h.ship, config.matrix));
  plan.solve_options.loads = config.outputs.loads;
  plan.solve_options.pressures = config.outputs.pressures;
  plan.solve_options.coefficients = config.outputs.coefficients;
  const engine::ConditionGrid grid = plan.grid();
  outcome.total_conditions = grid.size();
  const std::vector<std::uint8_t> done = writer ? writer->done() : std::vector<std::uint8_t>(grid.size(), 0);
  for (std::size_t id = 0; id < grid.size(); ++id) {
    if (shard && id % shard->count != shard->index) continue;
    ++outcome.shard_conditions;
    if (done[id]) {
      ++outcome.already_done;
      continue;
    }
    plan.conditions.push_back(id);
  }

  engine::SweepControl control;
  control.threads = request.threads;
  control.stop_requested = request.stop;
  control.progress = request.progress;
  TeeSink sink(writer ? &*writer : nullptr, request.observer);
  outcome.summary = engine::run_sweep(plan, sink, control);
  if (writer) writer->close();
  outcome.shard = shard;
  return outcome;
}

}  // namespace seasweep::io
