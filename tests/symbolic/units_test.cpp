#include "symbolic/units.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace mpcgen::symbolic {
namespace {

constexpr double kPi = 3.141592653589793;  // nearest double to pi

UnitResult parse_ok(const std::string& text) {
  const UnitResult result = parse_quantity(text);
  EXPECT_TRUE(result.ok()) << "'" << text << "': " << (result.error ? result.error->message : "");
  return result;
}

SourceError parse_error(const std::string& text) {
  const UnitResult result = parse_quantity(text);
  EXPECT_FALSE(result.ok()) << "'" << text << "' parsed as " << result.value;
  return result.error.value_or(SourceError{});
}

TEST(UnitsTest, DegreesBecomeCorrectlyRoundedRadians) {
  EXPECT_EQ(parse_ok("180 deg").value, kPi);
  EXPECT_EQ(parse_ok("90 deg").value, kPi / 2);
  EXPECT_EQ(parse_ok("-360 deg").value, -2 * kPi);
  const UnitResult fifty = parse_ok("50 deg");
  EXPECT_DOUBLE_EQ(fifty.value, 50.0 * kPi / 180.0);
  EXPECT_EQ(fifty.si_unit, "rad");
  const UnitResult rate = parse_ok("40 deg/s");
  EXPECT_DOUBLE_EQ(rate.value, 40.0 * kPi / 180.0);
  EXPECT_EQ(rate.si_unit, "rad/s");
}

TEST(UnitsTest, TimeAndSpeedConversionsAreRoundedOnce) {
  EXPECT_EQ(parse_ok("0.01 s").value, 0.01);
  const UnitResult ten_ms = parse_ok("10 ms");
  EXPECT_EQ(ten_ms.value, 0.01);
  EXPECT_EQ(ten_ms.si_unit, "s");
  const UnitResult speed = parse_ok("100 km/h");
  EXPECT_EQ(speed.value, 250.0 / 9.0);  // exactly 100/3.6 rounded once
  EXPECT_EQ(speed.si_unit, "m/s");
}

TEST(UnitsTest, SiUnitsKeepTheirValue) {
  struct Case {
    const char* text;
    double value;
    const char* si_unit;
  };
  const Case cases[] = {
      {"-5 m/s^2", -5.0, "m/s^2"}, {"2.4e3 N/rad", 2400.0, "N/rad"}, {"1500 kg", 1500.0, "kg"},
      {"2500 kg*m^2", 2500.0, "kg*m^2"}, {"0.3 rad", 0.3, "rad"},   {"2 rad/s", 2.0, "rad/s"},
      {"4.5 m", 4.5, "m"},           {"3 m/s", 3.0, "m/s"},        {"10 N", 10.0, "N"},
      {"20 1/s", 20.0, "1/s"},       {"1.5", 1.5, ""},             {"+3 m", 3.0, "m"},
      {"10ms", 0.01, "s"},           {"  50 kg  ", 50.0, "kg"},
  };
  for (const Case& c : cases) {
    const UnitResult result = parse_ok(c.text);
    EXPECT_EQ(result.value, c.value) << c.text;
    EXPECT_EQ(result.si_unit, c.si_unit) << c.text;
  }
}

// Engineering units against their definitions (g_n = 9.80665 m/s^2 by the CGPM 1901, rpm = 2 pi
// rad per 60 s), each converted exactly and rounded once.
TEST(UnitsTest, EngineeringUnitsConvertToSi) {
  struct Case {
    const char* text;
    double value;
    const char* si_unit;
  };
  const Case cases[] = {
      {"25 cm", 0.25, "m"},           {"4 mm", 0.004, "m"},         {"3 kN", 3000.0, "N"},
      {"1.5 kN", 1500.0, "N"},        {"500 N/s", 500.0, "N/s"},    {"2 rad/s^2", 2.0, "rad/s^2"},
      {"1 g", 9.80665, "m/s^2"},      {"0.5 g", 4.903325, "m/s^2"}, {"60 rpm", 2 * kPi, "rad/s"},
      {"30 rpm", kPi, "rad/s"},       {"-7 mm", -0.007, "m"},
  };
  for (const Case& c : cases) {
    const UnitResult result = parse_ok(c.text);
    EXPECT_EQ(result.value, c.value) << c.text;
    EXPECT_EQ(result.si_unit, c.si_unit) << c.text;
  }
  EXPECT_DOUBLE_EQ(parse_ok("1000 rpm").value, 1000.0 * 2.0 * kPi / 60.0);
  EXPECT_EQ(parse_ok("36 km/h").value, 10.0);
}

TEST(UnitsTest, UnknownUnitListsTheKnownOnes) {
  const SourceError error = parse_error("50 degs");
  EXPECT_EQ(error.offset, 3u);
  EXPECT_EQ(error.message,
            "unknown unit 'degs' (known: rad, deg, s, ms, m, cm, mm, m/s, km/h, m/s^2, g, rad/s, "
            "deg/s, rpm, rad/s^2, kg, kg*m^2, N, kN, N/s, N/rad, 1/s)");
  EXPECT_EQ(parse_error("5 m / s").offset, 2u);  // units are written without inner spaces
}

TEST(UnitsTest, MalformedQuantities) {
  SourceError error = parse_error("");
  EXPECT_EQ(error.offset, 0u);
  EXPECT_EQ(error.message, "empty quantity: expected a number with an optional unit");
  error = parse_error("  deg");
  EXPECT_EQ(error.offset, 2u);
  EXPECT_EQ(error.message, "expected a number, e.g. '50 deg' or '1.5'");
  EXPECT_EQ(parse_error("- 5 m").offset, 1u);
  error = parse_error("1e m");
  EXPECT_EQ(error.offset, 1u);
  EXPECT_EQ(error.message, "expected digits after exponent 'e'");
  error = parse_error("1e400 m");
  EXPECT_EQ(error.offset, 0u);
  EXPECT_EQ(error.message, "number '1e400' is out of the range of double");
}

TEST(UnitsTest, MessagesDoNotMentionOffsets) {
  for (const char* text : {"", "  deg", "- 5 m", "1e m", "1e400 m", "5 m / s", "50 degs", "5 (m)", "x"}) {
    const SourceError error = parse_error(text);
    EXPECT_EQ(error.message.find("offset"), std::string::npos) << "'" << text << "': " << error.message;
  }
}

}  // namespace
}  // namespace mpcgen::symbolic
