// Test helper for tests/python/test_store_*.py: writes, verifies and merges synthetic stores
// (synthetic_store.hpp) with the real writer.
//   store_fixture write PATH [--shard K/N] [--variant V] [--delay-ms MS]
//       creates PATH and commits the conditions with id % N == K, printing "committed ID" after
//       each one (flushed), sleeping MS between conditions.
//   store_fixture resume PATH   resumes PATH (same synthetic config) and commits the pending conditions
//   store_fixture verify PATH   checks every done condition's data against the synthetic values
//   store_fixture merge OUT materialised|virtual SHARD...
#include <chrono>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include "io/store/merge.hpp"
#include "io/store/reader.hpp"
#include "io/store/writer.hpp"
#include "tests/store_fixture/synthetic_store.hpp"

using namespace seasweep;

namespace {

int write_command(int argc, char** argv) {
  const std::string path = argv[2];
  std::size_t k = 0, n = 1;
  int variant = 0, delay_ms = 0;
  for (int i = 3; i + 1 < argc; i += 2) {
    const std::string opt = argv[i];
    if (opt == "--shard") {
      std::sscanf(argv[i + 1], "%zu/%zu", &k, &n);
    } else if (opt == "--variant") {
      variant = std::stoi(argv[i + 1]);
    } else if (opt == "--delay-ms") {
      delay_ms = std::stoi(argv[i + 1]);
    }
  }
  const io::StoreSpec spec = testing::synthetic_spec(variant);
  io::WriterOptions options;
  options.fsync_interval = std::chrono::milliseconds(0);
  io::StoreWriter writer = io::StoreWriter::create(path, spec, true, options);
  const engine::ConditionGrid g = spec.grid();
  for (std::size_t id = 0; id < g.size(); ++id) {
    if (id % n != k) continue;
    writer.write(g.index(id).hull, testing::synthetic_result(spec, id));
    std::cout << "committed " << id << std::endl;
    if (delay_ms > 0) std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
  }
  writer.close();
  return 0;
}

int resume_command(const std::string& path) {
  const io::StoreSpec spec = testing::synthetic_spec();
  io::ResumeExpectation expected;
  expected.config_sha256 = spec.config_sha256;
  for (const io::HullInfo& h : spec.hulls) expected.hull_sha256.emplace_back(h.name, h.input_sha256);
  io::StoreWriter writer = io::StoreWriter::resume(path, expected);
  const std::vector<std::size_t> pending = writer.pending();
  for (std::size_t id : pending)
    writer.write(writer.grid().index(id).hull, testing::synthetic_result(spec, id));
  writer.close();
  std::cout << "resumed " << pending.size() << std::endl;
  return 0;
}

int verify_command(const std::string& path) {
  io::StoreReader reader(path);
  const io::StoreSpec& spec = reader.spec();
  int bad = 0, done = 0;
  for (std::size_t id = 0; id < reader.grid().size(); ++id) {
    const io::StoredCondition s = reader.condition(id);
    if (!s.done) continue;
    ++done;
    const engine::ConditionResult r = testing::synthetic_result(spec, id);
    if (s.motion != r.motion || s.load != r.load || s.pressure != r.pressure ||
        s.encounter_frequency != r.encounter_frequency || s.message != r.message || s.status != r.status) {
      std::cerr << "condition " << id << " is done but its data differ\n";
      ++bad;
    }
  }
  std::cout << "done " << done << " bad " << bad << std::endl;
  return bad == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << "usage: store_fixture write|verify|merge ...\n";
    return 2;
  }
  const std::string command = argv[1];
  try {
    if (command == "write") return write_command(argc, argv);
    if (command == "verify") return verify_command(argv[2]);
    if (command == "resume") return resume_command(argv[2]);
    if (command == "merge" && argc >= 5) {
      const std::string mode = argv[3];
      std::vector<std::string> shards(argv + 4, argv + argc);
      io::merge_stores(shards, argv[2],
                       mode == "virtual" ? io::MergeMode::virtual_master : io::MergeMode::materialised, true);
      return 0;
    }
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  std::cerr << "unknown command " << command << "\n";
  return 2;
}
