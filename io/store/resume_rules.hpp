#pragma once
// The rules for continuing a store, in one place: StoreWriter::resume applies them, and every
// caller (`seasweep sweep --resume`, `seasweep run --resume`) reaches them only through it, so the
// advice a refusal gives is the advice the next run follows.
//
// | difference from the store                          | resume | with --force          |
// | -------------------------------------------------- | ------ | --------------------- |
// | condition axes (headings, Froude numbers, λ/H, λ/L) | no     | no: a new store       |
// | hull names or their order                          | no     | no: a new store       |
// | the sweep config's sha256 (same axes and hulls)     | no     | yes, recorded         |
// | a hull input file's sha256                         | no     | yes, recorded         |
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "io/store/schema.hpp"

namespace seasweep::io {

// The condition axes a resume continues, in sweep order.
struct ResumeAxes {
  std::vector<double> headings_deg;
  std::vector<double> froude_numbers;
  std::vector<double> wave_steepness;
  std::vector<double> wavelength_ratios;
};

// What a resumed store must match. Empty config_sha256 / hull hashes and no axes are not checked.
struct ResumeExpectation {
  std::string config_sha256;
  // (hull name, sha256 of its input file), in the config's order.
  std::vector<std::pair<std::string, std::string>> hull_sha256;
  bool force = false;  // --force: accept the differences it may (the store's own axes and hulls are kept)
  // The program resuming, recorded in the store's history; another version than the store's
  // gives a warning. Empty: not checked, recorded as "unknown".
  std::string seasweep_version;
  // The config's axes; given, the hull names of hull_sha256 must also be the store's, in order.
  std::optional<ResumeAxes> axes = std::nullopt;
};

// The differences between a store and what a resume expects, by the table above.
struct ResumeDifferences {
  std::vector<std::string> layout;  // axes or hulls: the store's conditions cannot be continued
  std::vector<std::string> inputs;  // config or hull-file hashes: --force may accept them
};
ResumeDifferences resume_differences(const StoreSpec& stored, const ResumeExpectation& expected);

// The refusal for `differences`, with the advice that applies ("" if the resume may go on:
// no differences, or only input differences with force).
std::string resume_refusal(const ResumeDifferences& differences, bool force);

}  // namespace seasweep::io
