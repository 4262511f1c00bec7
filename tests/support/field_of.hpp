// Test helper: which field an mpcg::InputError names.
#pragma once

#include <exception>
#include <string>

#include "mpcg/common/input_error.hpp"

namespace mpcg::test {

/// Runs `f` and returns the field of the InputError it throws; any other
/// exception, or none, gives a text that no field is called.
template <typename F>
std::string field_of(const F& f) {
  try {
    f();
  } catch (const InputError& error) {
    return error.field();
  } catch (const std::exception& error) {
    return std::string("<not an InputError: ") + error.what() + ">";
  }
  return "<no InputError>";
}

}  // namespace mpcg::test
