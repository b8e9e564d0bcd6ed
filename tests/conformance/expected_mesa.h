// The Mesa version the conformance figures were measured on. Both conformance tests fail,
// naming the version they found, on any other: the figures are looked at again, not left to drift.
#pragma once

namespace pipediff::test {

inline constexpr const char* expected_mesa = "Mesa 22.3.6";

}  // namespace pipediff::test
