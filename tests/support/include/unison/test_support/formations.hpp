#pragma once
// TEST-ONLY: the shipped formations/ of this checkout, loaded once per test binary. Header-only:
// the test links unison::formation itself (test_support stays below the agent libraries).

#include <stdexcept>
#include <string>

#include "unison/formation/formation.hpp"

namespace unison::test_support {

inline const FormationSet& shipped_formations() {
  static const FormationSet f = [] {
    auto r = load_formation_set(std::string(UNISON_SOURCE_DIR) + "/formations");
    if (!r) throw std::runtime_error(r.error().to_string());
    return std::move(*r);
  }();
  return f;
}

}  // namespace unison::test_support
