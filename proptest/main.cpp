// main() of the property-test binaries: the number of random cases of every
// property is this binary's LANEPLAN_PROP_CASES (proptest/CMakeLists.txt) times
// the environment's LANEPLAN_PROPTEST_SCALE (a whole number, default 1), given to
// RapidCheck as RC_PARAMS max_success, unless RC_PARAMS already sets max_success.
// So ctest and a direct run use the same counts, and a long local run is
// `LANEPLAN_PROPTEST_SCALE=20 ctest -L property`.
#include <cstdlib>
#include <iostream>
#include <string>

#include <gtest/gtest.h>

#ifndef LANEPLAN_PROP_CASES
#error "LANEPLAN_PROP_CASES must be defined (proptest/CMakeLists.txt)"
#endif

namespace {

constexpr long kMaxScale = 100000;

/// LANEPLAN_PROPTEST_SCALE, or 0 when it is set but not a whole number in
/// [1, kMaxScale].
long scale_from_environment() {
  const char* text = std::getenv("LANEPLAN_PROPTEST_SCALE");
  if (text == nullptr || *text == '\0') return 1;
  char* end = nullptr;
  const long scale = std::strtol(text, &end, 10);
  return (*end == '\0' && scale >= 1 && scale <= kMaxScale) ? scale : 0;
}

}  // namespace

int main(int argc, char** argv) {
  const long scale = scale_from_environment();
  if (scale == 0) {
    std::cerr << "LANEPLAN_PROPTEST_SCALE=\"" << std::getenv("LANEPLAN_PROPTEST_SCALE")
              << "\": expected a whole number from 1 to " << kMaxScale << "\n";
    return 2;
  }
  const char* given = std::getenv("RC_PARAMS");
  std::string params = given != nullptr ? given : "";
  if (params.find("max_success") == std::string::npos) {
    const long cases = static_cast<long>(LANEPLAN_PROP_CASES) * scale;
    params += (params.empty() ? "" : " ") + std::string("max_success=") + std::to_string(cases);
    setenv("RC_PARAMS", params.c_str(), 1);  // RapidCheck reads it on first use
  }
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
