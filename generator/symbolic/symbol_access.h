// How the emitted C++ reads each GiNaC symbol, e.g. X -> "z[0]", a -> "p[0]".
#pragma once

#include <ginac/ginac.h>

#include <map>
#include <string>

namespace mpcgen::symbolic {

// Keys are GiNaC symbols; values must be C++ postfix expressions (a name,
// "z[0]", "in.x0[3]") so they can be used as operands without parentheses.
using SymbolAccess = std::map<GiNaC::ex, std::string, GiNaC::ex_is_less>;

}  // namespace mpcgen::symbolic
