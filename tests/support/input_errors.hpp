// Helper shared by the tests of bad input: the item an InputError names.
#pragma once

#include <string>

#include "roadvib/common/error.hpp"

namespace roadvib::test {

/// Runs f; the item of the InputError it throws, or "no error".
template <class F>
std::string item_of(F&& f) {
  try {
    f();
  } catch (const roadvib::InputError& e) {
    return e.item();
  }
  return "no error";
}

}  // namespace roadvib::test
