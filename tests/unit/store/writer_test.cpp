#include "io/store/writer.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "io/config/hull_toml.hpp"
#include "io/store/reader.hpp"
#include "tests/store_fixture/store_test_support.hpp"
#include "tests/store_fixture/synthetic_store.hpp"

namespace seasweep::io {
namespace {

using testing::synthetic_result;
using testing::synthetic_spec;

WriterOptions every_condition_fsync() {
  WriterOptions o;
  o.fsync_interval = std::chrono::milliseconds(0);
  return o;
}

void expect_same(const StoredCondition& s, const engine::ConditionResult& r) {
  // Stored numbers are the written doubles, bit for bit: compare exactly.
  EXPECT_TRUE(s.done);
  EXPECT_EQ(s.status, r.status);
  EXPECT_EQ(s.message, r.message);
  EXPECT_EQ(s.condition, r.condition);
  EXPECT_EQ(s.motion, r.motion);
  EXPECT_EQ(s.load, r.load);
  EXPECT_EQ(s.pressure, r.pressure);
  EXPECT_EQ(s.encounter_frequency, r.encounter_frequency);
  EXPECT_EQ(s.wave_frequency, r.wave_frequency);
  EXPECT_EQ(s.wavenumber, r.wavenumber);
  EXPECT_EQ(s.low_encounter_frequency, r.low_encounter_frequency);
  EXPECT_EQ(s.roll_amplitude, r.roll.max_roll_amplitude);
  EXPECT_EQ(s.roll_damping_equivalent, r.roll.b44_equivalent);
  EXPECT_EQ(s.roll_iterations, r.roll.iterations);
  EXPECT_EQ(s.roll_converged, r.roll.converged);
}

TEST(StoreWriter, WritesEveryConditionAndTheReaderReadsItBackExactly) {
  testing::TempDir dir;
  const StoreSpec spec = synthetic_spec();
  const std::string path = dir.file("whole.h5");
  {
    StoreWriter w = StoreWriter::create(path, spec, false, every_condition_fsync());
    for (std::size_t id = 0; id < spec.grid().size(); ++id)
      w.write(spec.grid().index(id).hull, synthetic_result(spec, id));
    w.close();
  }
  StoreReader r(path);
  EXPECT_EQ(r.spec(), spec);
  for (std::size_t id = 0; id < spec.grid().size(); ++id) {
    SCOPED_TRACE("condition " + std::to_string(id));
    expect_same(r.condition(id), synthetic_result(spec, id));
  }
  const StoreSummary s = r.summary();
  EXPECT_EQ(s.conditions, 24u);
  EXPECT_EQ(s.done, 24u);
  EXPECT_EQ(s.pending, 0u);
  EXPECT_EQ(s.ok, 8u);  // statuses cycle ok, ok_with_warnings, numerical_failure
  EXPECT_EQ(s.warnings, 8u);
  EXPECT_EQ(s.failed, 8u);
  EXPECT_EQ(s.config_sha256, spec.config_sha256);
  EXPECT_EQ(s.hulls, (std::vector<std::string>{"wigley_I", "box barge"}));
}

TEST(StoreWriter, ConditionsOfManyHullsInterleavedReadBackExactly) {
  // More hulls than the writer keeps open (it reopens hull groups on demand) and more commits than
  // it writes between reopenings: every condition must still land in its own hull's slabs.
  testing::TempDir dir;
  StoreSpec spec = synthetic_spec();
  const std::vector<HullInfo> two = spec.hulls;
  for (int copy = 1; copy < 4; ++copy) {
    for (HullInfo h : two) {
      h.name += " " + std::to_string(copy);
      spec.hulls.push_back(h);
    }
  }
  const engine::ConditionGrid g = spec.grid();
  const std::size_t per_hull = g.size() / g.hulls();
  ASSERT_GT(g.size(), 64u);
  const std::string path = dir.file("interleaved.h5");
  {
    StoreWriter w = StoreWriter::create(path, spec, false, every_condition_fsync());
    for (std::size_t k = 0; k < per_hull; ++k)
      for (std::size_t h = 0; h < g.hulls(); ++h) w.write(h, synthetic_result(spec, h * per_hull + k));
    w.close();
  }
  StoreReader r(path);
  for (std::size_t id = 0; id < g.size(); ++id) {
    SCOPED_TRACE("condition " + std::to_string(id));
    ASSERT_EQ(g.index(id).hull, id / per_hull);
    const engine::ConditionResult expected = synthetic_result(spec, id);
    const StoredCondition stored = r.condition(id);
    expect_same(stored, expected);
    EXPECT_EQ(stored.point_motion, expected.point_motion);
    EXPECT_EQ(stored.relative_motion, expected.relative_motion);
  }
}

TEST(StoreWriter, StoresTheCoefficientsOutputAndReadsItBackExactly) {
  testing::TempDir dir;
  StoreSpec spec = synthetic_spec();
  spec.coefficients = true;
  const std::size_t nw = spec.wavelength_ratios.size(), n = engine::kDegreesOfFreedom;
  auto with_coefficients = [&](std::size_t id) {
    engine::ConditionResult r = synthetic_result(spec, id);
    const std::size_t hull = spec.grid().index(id).hull;
    for (std::size_t e = 0; e < nw * n * n; ++e) {
      r.added_mass.push_back(testing::synthetic_value(7, id, e));
      r.damping.push_back(testing::synthetic_value(8, id, e));
    }
    for (std::size_t e = 0; e < nw * n; ++e)
      r.excitation.push_back(
          {testing::synthetic_value(9, id, 2 * e), testing::synthetic_value(9, id, 2 * e + 1)});
    for (std::size_t w = 0; w < nw; ++w)
      r.viscous_roll_damping.push_back(testing::synthetic_value(10, id, w));
    // Hull constants: the same for every condition of the hull.
    for (std::size_t e = 0; e < n * n; ++e) {
      r.restoring.push_back(testing::synthetic_value(11, hull, e));
      r.mass_matrix.push_back(testing::synthetic_value(12, hull, e));
    }
    return r;
  };
  const std::string path = dir.file("coefficients.h5");
  {
    StoreWriter w = StoreWriter::create(path, spec, false, every_condition_fsync());
    for (std::size_t id = 0; id < spec.grid().size(); ++id)
      w.write(spec.grid().index(id).hull, with_coefficients(id));
    w.close();
  }
  StoreReader r(path);
  EXPECT_TRUE(r.spec().coefficients);
  EXPECT_TRUE(r.summary().coefficients);
  for (std::size_t id = 0; id < spec.grid().size(); ++id) {
    SCOPED_TRACE("condition " + std::to_string(id));
    const StoredCondition s = r.condition(id);
    const engine::ConditionResult expected = with_coefficients(id);
    expect_same(s, expected);
    EXPECT_EQ(s.added_mass, expected.added_mass);
    EXPECT_EQ(s.damping, expected.damping);
    EXPECT_EQ(s.excitation, expected.excitation);
    EXPECT_EQ(s.viscous_roll_damping, expected.viscous_roll_damping);
    EXPECT_EQ(s.restoring, expected.restoring);
    EXPECT_EQ(s.mass_matrix, expected.mass_matrix);
  }
}

TEST(StoreWriter, LeavesUncommittedConditionsAsFillWithDoneZero) {
  testing::TempDir dir;
  const StoreSpec spec = synthetic_spec();
  const std::string path = dir.file("part.h5");
  {
    StoreWriter w = StoreWriter::create(path, spec);
    w.write(0, synthetic_result(spec, 3));
  }  // the destructor closes
  StoreReader r(path);
  const std::vector<std::uint8_t> done = r.done();
  for (std::size_t id = 0; id < done.size(); ++id) EXPECT_EQ(done[id], id == 3 ? 1 : 0);
  const StoredCondition c = r.condition(5);
  EXPECT_FALSE(c.done);
  EXPECT_EQ(c.status, engine::ConditionStatus::not_computed);
  EXPECT_EQ(c.message, "");
  for (const auto& m : c.motion) EXPECT_TRUE(std::isnan(m.real()) && std::isnan(m.imag()));
  EXPECT_EQ(r.summary().pending, 23u);
}

TEST(StoreWriter, RefusesAResultOfTheWrongShapeWithoutTouchingTheStore) {
  testing::TempDir dir;
  const StoreSpec spec = synthetic_spec();
  const std::string path = dir.file("shape.h5");
  StoreWriter w = StoreWriter::create(path, spec);
  engine::ConditionResult bad = synthetic_result(spec, 1);
  bad.motion.pop_back();
  EXPECT_THROW(w.write(0, bad), StoreError);
  engine::ConditionResult wrong_hull = synthetic_result(spec, 1);
  EXPECT_THROW(w.write(1, wrong_hull), StoreError);
  EXPECT_EQ(w.done()[1], 0);
  // The writer still takes good results.
  w.write(0, synthetic_result(spec, 1));
  EXPECT_THROW(w.write(0, synthetic_result(spec, 1)), StoreError);  // already committed
  w.close();
  StoreReader r(path);
  expect_same(r.condition(1), synthetic_result(spec, 1));
}

TEST(StoreWriter, StoresAFailedConditionWithEmptyDataAsNaN) {
  testing::TempDir dir;
  const StoreSpec spec = synthetic_spec();
  const std::string path = dir.file("failed.h5");
  engine::ConditionResult failed;
  failed.condition_id = 2;
  failed.condition = synthetic_result(spec, 2).condition;
  failed.status = engine::ConditionStatus::numerical_failure;
  failed.message = "singular motion matrix";
  {
    StoreWriter w = StoreWriter::create(path, spec);
    w.write(0, failed);
    w.write(0, synthetic_result(spec, 3));  // same (hull, heading, Fn) triple as condition 2
  }
  StoreReader r(path);
  const StoredCondition c = r.condition(2);
  EXPECT_TRUE(c.done);
  EXPECT_EQ(c.message, "singular motion matrix");
  EXPECT_TRUE(std::isnan(c.motion[0].real()));
  // encounter_frequency comes from the first condition of the triple that carried data.
  EXPECT_EQ(c.encounter_frequency, synthetic_result(spec, 3).encounter_frequency);
}

TEST(StoreWriter, RefusesToOverwriteAnExistingStoreUnlessAsked) {
  testing::TempDir dir;
  const StoreSpec spec = synthetic_spec();
  const std::string path = dir.file("exists.h5");
  StoreWriter::create(path, spec).close();
  try {
    StoreWriter::create(path, spec);
    FAIL();
  } catch (const StoreError& e) {
    EXPECT_NE(std::string(e.what()).find("already exists"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(StoreWriter::create(path, spec, true).close());
}

TEST(StoreWriter, AddsAPerHullTableOfNamedArrays) {
  testing::TempDir dir;
  const StoreSpec spec = synthetic_spec();
  const std::string path = dir.file("tables.h5");
  HullTable sections;
  sections.group = "sections";
  sections.dims = {{"section", 4, {}, "", ""},
                   {"section_frequency", 3, {0.5, 1.0, 1.5}, "rad s-1", "grid frequency"}};
  sections.arrays = {{"a33",
                      {"section", "section_frequency"},
                      "kg m-1",
                      "heave added mass",
                      {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12}},
                     {"station_weight", {"station"}, "1", "per station", {1, 1, 1, 1, 1, 1}}};
  {
    StoreWriter w = StoreWriter::create(path, spec);
    w.add_hull_table(1, sections);
    EXPECT_EQ(w.spec().hulls[1].tables.size(), 1u);
  }
  StoreReader r(path);
  ASSERT_EQ(r.spec().hulls[1].tables.size(), 1u);
  EXPECT_EQ(r.spec().hulls[1].tables[0], sections);
  EXPECT_TRUE(r.spec().hulls[0].tables.empty());
}

TEST(StoreWriter, IgnoresAndReplacesATableLeftHalfWrittenByAKill) {
  testing::TempDir dir;
  const StoreSpec spec = synthetic_spec();
  const std::string path = dir.file("partial.h5");
  StoreWriter::create(path, spec).close();
  {
    // What a kill during add_hull_table leaves: the table under its temporary name.
    const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    const std::string g = "/hulls/" + group_name(spec.hulls[0].name) + "/sections.partial";
    const hid_t partial = H5Gcreate2(f, g.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    ASSERT_GE(partial, 0);
    H5Gclose(partial);
    H5Fclose(f);
  }
  EXPECT_TRUE(StoreReader(path).spec().hulls[0].tables.empty());
  HullTable t;
  t.group = "sections";
  t.dims = {{"section", 2, {}, "", ""}};
  t.arrays = {{"a33", {"section"}, "kg m-1", "heave added mass", {1.0, 2.0}}};
  {
    StoreWriter w = StoreWriter::resume(path, {spec.config_sha256, {}, true, ""});
    w.add_hull_table(0, t);
  }
  StoreReader r(path);
  ASSERT_EQ(r.spec().hulls[0].tables.size(), 1u);
  EXPECT_EQ(r.spec().hulls[0].tables[0], t);
}

TEST(StoreWriter, StoresAHullModelsAttributesAndPositions) {
  testing::TempDir dir;
  const std::string file = SEASWEEP_SOURCE_DIR "/configs/hulls/box-barge.toml";
  const engine::ShipModel m = read_hull_toml(file);
  const engine::Hydrostatics hs = engine::compute_hydrostatics(m.hull, m.mass);
  StoreSpec spec = synthetic_spec();
  spec.hulls.resize(1);
  spec.hulls[0] = make_hull_info("box-barge", "box barge", file, std::string(64, 'd'), m.hull, hs);
  spec.pressures = false;
  EXPECT_EQ(spec.hulls[0].station_x.size(), m.hull.stations().size());
  EXPECT_EQ(spec.hulls[0].cut_x.size(), m.hull.cuts_from_fp().size());
  EXPECT_EQ(spec.hulls[0].station_x.front(), m.hull.stations().front().x_from_fp - hs.origin_from_fp);
  const std::string path = dir.file("model.h5");
  StoreWriter::create(path, spec).close();
  StoreReader r(path);
  EXPECT_EQ(r.spec(), spec);
  double gm = 0.0;
  for (const NumericAttribute& a : r.spec().hulls[0].attributes)
    if (a.name == "GM") gm = a.value;
  EXPECT_EQ(gm, hs.gm_t);
}

}  // namespace
}  // namespace seasweep::io
