// The main() of every test binary: GoogleTest's, except that a binary whose tests were all
// skipped (GTEST_SKIP: a real system or a built program it needs is absent) exits with
// kSkipReturnCode, which CTest reports as "Skipped" (SKIP_RETURN_CODE in cmake/UnisonHelpers.cmake)
// instead of "Passed". A binary with passes and some skips passes; scripts/test_summary.py lists
// each skipped test with its reason.

#include <gtest/gtest.h>

namespace {
constexpr int kSkipReturnCode = 77;  // the Automake convention CTest users know
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  const int rc = RUN_ALL_TESTS();
  const testing::UnitTest& u = *testing::UnitTest::GetInstance();
  if (rc == 0 && u.skipped_test_count() > 0 && u.successful_test_count() == 0) return kSkipReturnCode;
  return rc;
}
