// The exit code of an exception that reaches seasweep's main(): the project's own errors are the
// user's problem (2, or 3 for the store), anything else is an internal error (4).
#include "apps/seasweep/exit_codes.hpp"

#include <gtest/gtest.h>

#include <new>
#include <stdexcept>

namespace seasweep::apps {
namespace {

TEST(ExitCodeFor, InputConfigModelOutputAndNumericalErrorsAreInputErrors) {
  EXPECT_EQ(exit_code_for(io::InputError({"deck.dck", 5, 5, "NSTA", 1, 5}, "x", "an integer")),
            kExitInputError);
  EXPECT_EQ(exit_code_for(io::ConfigError("sweep.toml: bad")), kExitInputError);
  EXPECT_EQ(exit_code_for(io::OutputError("out.csv: cannot write")), kExitInputError);
  EXPECT_EQ(exit_code_for(engine::ModelError("mass", "negative")), kExitInputError);
  EXPECT_EQ(exit_code_for(engine::NumericalError("singular")), kExitInputError);
}

TEST(ExitCodeFor, AStoreErrorIsAStoreError) {
  EXPECT_EQ(exit_code_for(io::StoreError("s.h5", "/hulls", "missing")), kExitStoreError);
}

TEST(ExitCodeFor, OutOfMemoryLogicAndOtherStandardErrorsAreInternalErrors) {
  EXPECT_EQ(exit_code_for(std::bad_alloc()), kExitInternalError);
  EXPECT_EQ(exit_code_for(std::logic_error("broken invariant")), kExitInternalError);
  EXPECT_EQ(exit_code_for(std::out_of_range("index")), kExitInternalError);
  EXPECT_EQ(exit_code_for(std::runtime_error("unexpected")), kExitInternalError);
}

TEST(ExitCodes, AreDistinct) {
  EXPECT_NE(kExitInternalError, kExitInputError);
  EXPECT_NE(kExitInternalError, kExitStoreError);
  EXPECT_NE(kExitInternalError, kExitConditionsFailed);
  EXPECT_NE(kExitInternalError, kExitOk);
}

}  // namespace
}  // namespace seasweep::apps
