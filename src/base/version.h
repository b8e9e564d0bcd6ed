// pipediff's version, as --version prints it and every JSON report names it.
#pragma once

namespace pipediff {

inline constexpr const char* pipediff_version = "pipediff 0.1";

}  // namespace pipediff
