#pragma once
// Where the sweep hands finished conditions: the one serial writer (io/store implements it).
#include "engine/strip/condition_result.hpp"

namespace seasweep::engine {

struct PreparedHull;

class ResultSink {
 public:
  virtual ~ResultSink() = default;
  // Called from one thread at a time, in any order of condition ids. `hull_index` is the hull's
  // position in the sweep. Must not return before the result is committed (or throw).
  virtual void write(std::size_t hull_index, const ConditionResult& result) = 0;
  // Called on the writer's thread, like write(), once for each hull whose section table this run
  // built (before, between or after its results). Sinks that keep no per-hull data ignore it.
  virtual void hull_prepared(std::size_t /*hull_index*/, const PreparedHull& /*hull*/) {}
};

}  // namespace seasweep::engine
