// The Input of one solver handed to its twin: the same description emitted again under another
// name and another QP method, whose generated Input is the same struct in
// another namespace. The horizon sweep and the stage-wise twin tests solve one problem with both.
#pragma once

#include <cstring>
#include <type_traits>

namespace mpcbench {

template <class To, class From>
void copy_twin_input(const From& from, To& to) {
  static_assert(sizeof(From) == sizeof(To) && std::is_trivially_copyable_v<From> && std::is_trivially_copyable_v<To>,
                "twins must have the same Input");
  std::memcpy(static_cast<void*>(&to), static_cast<const void*>(&from), sizeof(To));
}

}  // namespace mpcbench
