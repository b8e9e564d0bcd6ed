// What the fuzz targets share: bad input must end in an InputError (the CLI's one line and exit
// code 2), never in a crash, a hang or another exception; warnings are swallowed.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "base/error.h"
#include "base/warnings.h"

namespace pipediff::fuzz {

inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// Runs `parse`, accepting success or an InputError; anything else escapes to libFuzzer as a
// finding (std::bad_alloc included: every size is checked before allocating).
template <class Parse>
void expect_input_error_or_success(Parse&& parse) {
  static const bool quiet = [] {
    set_warning_sink([](const std::string&) {});
    return true;
  }();
  (void)quiet;
  try {
    parse();
  } catch (const InputError&) {
  }
}

}  // namespace pipediff::fuzz
