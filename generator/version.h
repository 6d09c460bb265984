#pragma once

namespace mpcgen {
inline constexpr const char* kMpcgenVersion = "0.1.0";
}
