// The software version, recorded in every output file.
#pragma once

namespace boresight::apps {

inline constexpr const char* kVersion = BORESIGHT_VERSION;

}  // namespace boresight::apps
