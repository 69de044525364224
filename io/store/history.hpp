#pragma once
// The store's resume history (docs/store-schema.md "Resume history"): one line per resume in the
// root attribute `history` (the CF audit-trail attribute), so a store that a forced resume or
// another SeaSweep version continued says so, and `inspect` can warn about it.
//   2026-12-17T03:45:00Z seasweep=0.1.0 resume force=1 config_sha256=<hex> computed=12 conditions=1-5,7
// `computed=unknown` marks a resume that did not close (killed): which conditions it committed is
// then not recorded (the done flags still say which conditions hold data).
#include <hdf5.h>

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "io/store/schema.hpp"

namespace seasweep::io {

inline constexpr const char* kHistoryAttribute = "history";

struct ResumeRecord {
  std::string time;  // UTC, ISO 8601
  std::string seasweep_version;
  bool force = false;
  std::string config_sha256;            // of the config the resume ran with
  std::optional<std::size_t> computed;  // conditions committed; empty: the resume did not close
  std::string conditions;               // their ids as ranges ("1-5,7"), empty if none or unknown
};

std::string format_record(const ResumeRecord& r);
// Lines that are not resume records (another tool's history) give nullopt.
std::optional<ResumeRecord> parse_record(const std::string& line);
// "1-5,7,9-10" for ascending ids.
std::string id_ranges(const std::vector<std::size_t>& ids);
// The current time as "YYYY-MM-DDTHH:MM:SSZ".
std::string utc_now();

// The lines of the root `history` attribute (empty if there is none), and writing them back.
std::vector<std::string> read_history(hid_t file, const std::string& path);
void write_history(hid_t file, const std::string& path, const std::vector<std::string>& lines);

// What `inspect` warns about: resumes by another version, or with another config, than the one
// that created the store.
std::vector<std::string> history_warnings(const StoreSpec& spec, const std::vector<std::string>& lines);

}  // namespace seasweep::io
