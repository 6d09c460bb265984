#include "units.h"

#include "exact_to_double.h"
#include "number_scanner.h"

#include <ginac/ginac.h>

#include <exception>

namespace mpcgen::symbolic {
namespace {

struct Unit {
  const char* name;
  const char* si_unit;
  GiNaC::ex (*factor)();  // exact factor to SI; a function because GiNaC::Pi is a runtime object
};

GiNaC::ex one() { return 1; }
GiNaC::ex degree() { return GiNaC::Pi / 180; }
GiNaC::ex kilometre_per_hour() { return GiNaC::numeric(1000, 3600); }
GiNaC::ex centi() { return GiNaC::numeric(1, 100); }
GiNaC::ex milli() { return GiNaC::numeric(1, 1000); }
GiNaC::ex kilo() { return 1000; }
GiNaC::ex revolution_per_minute() { return 2 * GiNaC::Pi / 60; }
GiNaC::ex standard_gravity() { return GiNaC::numeric(980665, 100000); }  // g_n = 9.80665 m/s^2 exactly

// A plain array: its size is the number of entries, so adding a unit cannot leave an empty slot.
const Unit kUnits[] = {
    {"rad", "rad", one},
    {"deg", "rad", degree},
    {"s", "s", one},
    {"ms", "s", milli},
    {"m", "m", one},
    {"cm", "m", centi},
    {"mm", "m", milli},
    {"m/s", "m/s", one},
    {"km/h", "m/s", kilometre_per_hour},
    {"m/s^2", "m/s^2", one},
    {"g", "m/s^2", standard_gravity},  // standard gravity, as in "0.8 g" of lateral acceleration
    {"rad/s", "rad/s", one},
    {"deg/s", "rad/s", degree},
    {"rpm", "rad/s", revolution_per_minute},
    {"rad/s^2", "rad/s^2", one},
    {"kg", "kg", one},
    {"kg*m^2", "kg*m^2", one},
    {"N", "N", one},
    {"kN", "N", kilo},
    {"N/s", "N/s", one},
    {"N/rad", "N/rad", one},
    {"1/s", "1/s", one},
};

const Unit* find_unit(const std::string& name) {
  for (const Unit& unit : kUnits) {
    if (name == unit.name) return &unit;
  }
  return nullptr;
}

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

UnitResult fail(std::size_t offset, std::string message) {
  UnitResult result;
  result.error = SourceError{offset, std::move(message)};
  return result;
}

UnitResult parse_quantity_or_throw(const std::string& text) {
  std::size_t pos = 0;
  while (pos < text.size() && is_space(text[pos])) ++pos;
  std::size_t end = text.size();
  while (end > pos && is_space(text[end - 1])) --end;
  if (pos == end) return fail(0, "empty quantity: expected a number with an optional unit");

  bool negative = false;
  if (text[pos] == '+' || text[pos] == '-') negative = text[pos++] == '-';
  if (!starts_number(text, pos)) return fail(pos, "expected a number, e.g. '50 deg' or '1.5'");
  const ScannedNumber number = scan_number(text, pos);
  if (number.error) return fail(number.error->offset, number.error->message);
  pos = number.end;
  while (pos < end && is_space(text[pos])) ++pos;

  const std::string unit_name = text.substr(pos, end - pos);
  const Unit* unit = unit_name.empty() ? nullptr : find_unit(unit_name);
  if (!unit_name.empty() && unit == nullptr) {
    return fail(pos, "unknown unit '" + unit_name + "' (known: " + known_units() + ")");
  }

  GiNaC::ex exact = negative ? -number.value : GiNaC::ex(number.value);
  if (unit != nullptr) exact *= unit->factor();
  const std::optional<double> value = exact_to_double(exact);
  if (!value) return fail(0, "'" + text.substr(0, end) + "' is out of the range of double");

  UnitResult result;
  result.value = *value;
  if (unit != nullptr) result.si_unit = unit->si_unit;
  return result;
}

}  // namespace

UnitResult parse_quantity(const std::string& text) {
  try {
    return parse_quantity_or_throw(text);
  } catch (const std::exception& e) {
    return fail(0, std::string("internal error while parsing a quantity: ") + e.what());
  } catch (...) {
    return fail(0, "internal error while parsing a quantity");
  }
}

std::string known_units() {
  std::string names;
  for (const Unit& unit : kUnits) {
    if (!names.empty()) names += ", ";
    names += unit.name;
  }
  return names;
}

}  // namespace mpcgen::symbolic
