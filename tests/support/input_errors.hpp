// Helpers shared by the tests of bad input: the InputError a call throws, and the item it names.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "roadvib/common/error.hpp"

namespace roadvib::test {

/// Runs f; the InputError it throws (a test failure if it throws none).
template <class F>
roadvib::InputError input_error(F&& f) {
  try {
    f();
  } catch (const roadvib::InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError";
  return roadvib::InputError("", "");
}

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
