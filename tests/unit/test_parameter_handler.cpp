#include "bagnold/cli/parameter_handler.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <string>

namespace {

using bagnold::cli::ParameterError;
using bagnold::cli::ParameterHandler;
using bagnold::cli::Pattern;
using ::testing::HasSubstr;

constexpr double infinity = std::numeric_limits<double>::infinity();

// A small declaration shaped like a DEM command's: a top-level key, a section with a nested one.
ParameterHandler declared_handler() {
  ParameterHandler handler;
  handler.declare_entry("Output name", "run", Pattern::anything(), "Base name of output files.");
  handler.enter_subsection("Particles");
  handler.declare_entry("Density", "2500", Pattern::real(0, infinity, true), "Mass density.",
                        "kg/m^3");
  handler.declare_entry("Diameters", "0.001", Pattern::list_of_reals(0, 1),
                        "Particle diameters of the polydisperse mixture.", "m");
  handler.declare_entry("Max steps", "1000", Pattern::integer(1, 1000000000), "Step limit.");
  handler.enter_subsection("Contact model");
  handler.declare_entry("Law", "hertz", Pattern::selection({"hertz", "linear"}),
                        "Normal contact force law.");
  handler.declare_entry("Rolling friction", "false", Pattern::boolean(), "Resist rolling.");
  handler.leave_subsection();
  handler.leave_subsection();
  return handler;
}

// The ParameterError message thrown by an action; fails the test if none is thrown.
template <typename Action>
std::string error_message(Action action) {
  try {
    action();
  } catch (const ParameterError& error) {
    return error.what();
  }
  ADD_FAILURE() << "no ParameterError thrown";
  return {};
}

TEST(ParameterHandler, DefaultsApplyUntilSet) {
  const ParameterHandler handler = declared_handler();
  EXPECT_EQ(handler.get("Output name"), "run");
  EXPECT_DOUBLE_EQ(handler.get_double("Particles/Density"), 2500);
  EXPECT_FALSE(handler.was_set("Particles/Density"));
}

TEST(ParameterHandler, ParsesNestedSubsections) {
  ParameterHandler handler = declared_handler();
  handler.parse_string(R"(
set Output name = shear test
subsection Particles
  set Density = 2650
  subsection Contact model
    set Law = linear
  end
  set Max steps = 500
end
)");
  EXPECT_EQ(handler.get("Output name"), "shear test");
  EXPECT_DOUBLE_EQ(handler.get_double("Particles/Density"), 2650);
  EXPECT_EQ(handler.get("Particles/Contact model/Law"), "linear");
  EXPECT_EQ(handler.get_integer("Particles/Max steps"), 500);
  EXPECT_TRUE(handler.was_set("Particles/Density"));
  EXPECT_FALSE(handler.was_set("Particles/Diameters"));
}

TEST(ParameterHandler, SpacingInNamesIsNotSignificant) {
  ParameterHandler handler = declared_handler();
  handler.parse_string("subsection   Particles  \n\tsubsection Contact    model\n"
                       "set   Law=linear\nend\nset  Max \t steps   =   7   \nend\n");
  EXPECT_EQ(handler.get("Particles/Contact model/Law"), "linear");
  EXPECT_EQ(handler.get_integer("Particles/Max steps"), 7);
}

TEST(ParameterHandler, SkipsCommentsAndJoinsContinuationLines) {
  ParameterHandler handler = declared_handler();
  handler.parse_string(R"(# leading comment
subsection Particles # a comment after a subsection
  set Density = 2700 # kg/m^3, the '#' ends the value
  set Diameters = 0.001, \
                  0.002,\
0.003   \   # a comment after the continuation mark
  # a comment ending in a backslash does not swallow the next line \
  set Max steps = 10
end
)");
  EXPECT_DOUBLE_EQ(handler.get_double("Particles/Density"), 2700);
  EXPECT_EQ(handler.get_list_of_doubles("Particles/Diameters"),
            (std::vector<double>{0.001, 0.002, 0.003}));
  EXPECT_EQ(handler.get_integer("Particles/Max steps"), 10);
}

TEST(ParameterHandler, LastSettingWins) {
  ParameterHandler handler = declared_handler();
  handler.parse_string("subsection Particles\nset Density = 1\nset Density = 2\nend\n");
  EXPECT_DOUBLE_EQ(handler.get_double("Particles/Density"), 2);
}

TEST(ParameterHandler, OverrideSetsNestedPathWithSpacesAroundEquals) {
  ParameterHandler handler = declared_handler();
  handler.set_override("Particles/Contact model/Law = linear");
  handler.set_override(" Particles / Density=3000");
  EXPECT_EQ(handler.get("Particles/Contact model/Law"), "linear");
  EXPECT_DOUBLE_EQ(handler.get_double("Particles/Density"), 3000);
  EXPECT_TRUE(handler.was_set("Particles/Density"));
}

TEST(ParameterHandler, OverrideWinsOverFileParsedLater) {
  ParameterHandler handler = declared_handler();
  handler.set_override("Particles/Density=3000");
  handler.parse_string("subsection Particles\nset Density = 1\nend\n");
  EXPECT_DOUBLE_EQ(handler.get_double("Particles/Density"), 3000);
}

TEST(ParameterHandler, ParsesFile) {
  const std::string path = ::testing::TempDir() + "bagnold_parameter_handler_test.prm";
  std::ofstream(path) << "subsection Particles\n  set Density = 1200\nend\n";
  ParameterHandler handler = declared_handler();
  handler.parse_file(path);
  std::remove(path.c_str());
  EXPECT_DOUBLE_EQ(handler.get_double("Particles/Density"), 1200);
  EXPECT_THAT(error_message([&] { handler.parse_file(path); }), HasSubstr(path));
}

TEST(ParameterHandler, UnknownKeySuggestsClosestDeclaredKey) {
  ParameterHandler handler = declared_handler();
  const std::string message = error_message([&] {
    handler.parse_string("\n\nsubsection Particles\n\n\n\nset Densty = 3\nend\n", "a.prm");
  });
  EXPECT_THAT(message, HasSubstr("Unknown parameter \"Particles/Densty\" in file a.prm line 7 "
                                 "(did you mean \"Particles/Density\"?)"));
}

TEST(ParameterHandler, KeyInWrongSubsectionSuggestsWhereItIs) {
  ParameterHandler handler = declared_handler();
  const std::string message =
      error_message([&] { handler.parse_string("set Density = 3\n", "a.prm"); });
  EXPECT_THAT(message, HasSubstr("\"Density\""));
  EXPECT_THAT(message, HasSubstr("did you mean \"Particles/Density\"?"));
}

TEST(ParameterHandler, UnknownKeyWithoutCloseMatchListsSubsection) {
  ParameterHandler handler = declared_handler();
  const std::string message = error_message(
      [&] { handler.parse_string("subsection Particles\nset Youngs modulus = 1e9\nend\n"); });
  EXPECT_THAT(message, HasSubstr("\"Particles/Youngs modulus\""));
  EXPECT_THAT(message, HasSubstr("line 2"));
  EXPECT_THAT(message, HasSubstr("\"Density\", \"Diameters\", \"Max steps\""));
  EXPECT_THAT(message, HasSubstr("\"Contact model\""));
}

TEST(ParameterHandler, UnknownSubsectionIsReported) {
  ParameterHandler handler = declared_handler();
  const std::string misspelt = error_message(
      [&] { handler.parse_string("subsection Particles\nsubsection Contact modle\nend\nend\n",
                                 "a.prm"); });
  EXPECT_THAT(misspelt, HasSubstr("Unknown subsection \"Particles/Contact modle\" in file a.prm "
                                  "line 2 (did you mean \"Particles/Contact model\"?)"));
  const std::string unrelated =
      error_message([&] { handler.parse_string("subsection Walls\nend\n", "a.prm"); });
  EXPECT_THAT(unrelated, HasSubstr("Unknown subsection \"Walls\" in file a.prm line 1"));
  EXPECT_THAT(unrelated, HasSubstr("\"Particles\""));
}

TEST(ParameterHandler, OutOfRangeValueNamesPathValueRangeAndUnit) {
  ParameterHandler handler = declared_handler();
  const std::string message = error_message([&] {
    handler.parse_string("subsection Particles\n\n\n\n\n\nset Density = -3\nend\n", "a.prm");
  });
  EXPECT_THAT(message, HasSubstr("Parameter \"Particles/Density\" = \"-3\" (a.prm line 7) is not "
                                 "a real number in (0, inf) [kg/m^3]"));
}

TEST(ParameterHandler, WrongTypeNamesPathValueAndPattern) {
  ParameterHandler handler = declared_handler();
  const std::string integer = error_message(
      [&] { handler.parse_string("subsection Particles\nset Max steps = 2.5\nend\n", "a.prm"); });
  EXPECT_THAT(integer, HasSubstr("\"Particles/Max steps\" = \"2.5\" (a.prm line 2)"));
  EXPECT_THAT(integer, HasSubstr("an integer in [1, 1000000000]"));

  const std::string selection = error_message(
      [&] { handler.set_override("Particles/Contact model/Law=hooke"); });
  EXPECT_THAT(selection, HasSubstr("\"Particles/Contact model/Law\" = \"hooke\""));
  EXPECT_THAT(selection, HasSubstr("--set"));
  EXPECT_THAT(selection, HasSubstr("one of: hertz | linear"));
}

TEST(ParameterHandler, FailedParseChangesNothing) {
  ParameterHandler handler = declared_handler();
  EXPECT_THROW(handler.parse_string("subsection Particles\nset Density = 1\nset Densty = 2\nend\n"),
               ParameterError);
  EXPECT_DOUBLE_EQ(handler.get_double("Particles/Density"), 2500);
  EXPECT_FALSE(handler.was_set("Particles/Density"));
}

TEST(ParameterHandler, UnbalancedOrMissingEndNamesFileAndLine) {
  ParameterHandler handler = declared_handler();
  const std::string extra_end = error_message(
      [&] { handler.parse_string("subsection Particles\nend\nend\n", "a.prm"); });
  EXPECT_THAT(extra_end, HasSubstr("\"end\""));
  EXPECT_THAT(extra_end, HasSubstr("a.prm line 3"));

  const std::string missing_end = error_message(
      [&] { handler.parse_string("subsection Particles\nsubsection Contact model\nend\n", "a.prm"); });
  EXPECT_THAT(missing_end, HasSubstr("Missing \"end\" for subsection \"Particles\""));
  EXPECT_THAT(missing_end, HasSubstr("a.prm line 1"));
}

TEST(ParameterHandler, MalformedLinesNameFileAndLine) {
  ParameterHandler handler = declared_handler();
  for (const std::string line : {"Density = 3", "set Density", "set = 3", "subsection", "end now"}) {
    const std::string message =
        error_message([&] { handler.parse_string("# comment\n" + line + "\n", "a.prm"); });
    EXPECT_THAT(message, HasSubstr("a.prm line 2")) << line;
    EXPECT_THAT(message, HasSubstr(line)) << line;
  }
  EXPECT_THAT(error_message([&] { handler.set_override("Particles/Density"); }),
              HasSubstr("Section/Key=value"));
  EXPECT_THAT(error_message([&] { handler.set_override("Particles//Density=3"); }),
              HasSubstr("Section/Key=value"));
}

TEST(ParameterHandler, UnknownOverridePathIsReported) {
  ParameterHandler handler = declared_handler();
  EXPECT_THAT(error_message([&] { handler.set_override("Particles/Densty=3"); }),
              HasSubstr("Unknown parameter \"Particles/Densty\" in --set \"Particles/Densty=3\" "
                        "(did you mean \"Particles/Density\"?)"));
  EXPECT_THAT(error_message([&] { handler.set_override("Walls/Stiffness=3"); }),
              HasSubstr("no subsection \"Walls\""));
}

TEST(ParameterHandler, PrintedParametersParseBackToSameValues) {
  ParameterHandler handler = declared_handler();
  handler.parse_string("set Output name = long run, v2\nsubsection Particles\n"
                       "set Density = 2.5e3\nset Diameters = 0.001, 0.0015\n"
                       "subsection Contact model\nset Rolling friction = yes\nend\nend\n");
  handler.set_override("Particles/Max steps=1e6");
  const std::string printed = handler.print_parameters();

  ParameterHandler reparsed = declared_handler();
  reparsed.parse_string(printed, "printed");
  for (const std::string path :
       {"Output name", "Particles/Density", "Particles/Diameters", "Particles/Max steps",
        "Particles/Contact model/Law", "Particles/Contact model/Rolling friction"})
    EXPECT_EQ(reparsed.get(path), handler.get(path)) << path << "\n" << printed;
  EXPECT_THAT(printed, HasSubstr("subsection Contact model"));
}

TEST(ParameterHandler, DeclarationListingShowsDefaultUnitRangeAndDocumentation) {
  ParameterHandler handler = declared_handler();
  const std::string long_text(300, 'x');
  handler.declare_entry("Notes", "", Pattern::anything(),
                        "A documentation text long enough to need wrapping " + long_text);
  const std::string listing = handler.print_declarations();
  EXPECT_THAT(listing, HasSubstr("Particles:\n  Density\n      default: 2500\n"
                                 "      unit:    kg/m^3\n"
                                 "      allowed: a real number in (0, inf)\n"
                                 "      Mass density.\n"));
  EXPECT_THAT(listing, HasSubstr("Particles/Contact model:\n  Law\n"));
  EXPECT_THAT(listing, HasSubstr("one of: hertz | linear"));
  EXPECT_THAT(listing, HasSubstr("an integer in [1, 1000000000]"));
  EXPECT_THAT(listing, HasSubstr("      A documentation text long enough to need wrapping\n"));
}

TEST(ParameterHandler, ParsesListsOfReals) {
  ParameterHandler handler = declared_handler();
  handler.set_override("Particles/Diameters= 1e-3 ,2e-3,  +0.5");
  EXPECT_EQ(handler.get_list_of_doubles("Particles/Diameters"),
            (std::vector<double>{1e-3, 2e-3, 0.5}));
  handler.set_override("Particles/Diameters=");
  EXPECT_TRUE(handler.get_list_of_doubles("Particles/Diameters").empty());
  for (const std::string bad : {"0.1,", "0.1;0.2", "0.1, 2", "0.1 0.2"})
    EXPECT_THROW(handler.set_override("Particles/Diameters=" + bad), ParameterError) << bad;
  EXPECT_EQ(Pattern::list_of_reals(0, 1).description(),
            "a comma-separated list of real numbers in [0, 1]");
}

TEST(ParameterHandler, AcceptsExactlyTrueFalseYesNoAsBooleans) {
  ParameterHandler handler = declared_handler();
  const std::string path = "Particles/Contact model/Rolling friction";
  for (const auto& [text, value] : {std::pair{"true", true}, std::pair{"yes", true},
                                    std::pair{"false", false}, std::pair{"no", false}}) {
    handler.set_override(path + "=" + text);
    EXPECT_EQ(handler.get_bool(path), value) << text;
  }
  for (const std::string bad : {"on", "off", "1", "0", "True", "YES", ""})
    EXPECT_THROW(handler.set_override(path + "=" + bad), ParameterError) << bad;
}

TEST(ParameterHandler, SelectionAcceptsOnlyItsChoices) {
  const Pattern law = Pattern::selection({"hertz", "linear"});
  EXPECT_TRUE(law.matches("hertz"));
  EXPECT_TRUE(law.matches("linear"));
  EXPECT_FALSE(law.matches("Hertz"));
  EXPECT_FALSE(law.matches("hertz linear"));
  EXPECT_EQ(law.description(), "one of: hertz | linear");
}

TEST(ParameterHandler, IntegerAcceptsExactScientificNotation) {
  ParameterHandler handler = declared_handler();
  handler.set_override("Particles/Max steps=1e6");
  EXPECT_EQ(handler.get_integer("Particles/Max steps"), 1000000);
  handler.set_override("Particles/Max steps=+2.5E3");
  EXPECT_EQ(handler.get_integer("Particles/Max steps"), 2500);
  const Pattern any_integer = Pattern::integer(std::numeric_limits<long long>::min(),
                                               std::numeric_limits<long long>::max());
  EXPECT_TRUE(any_integer.matches("-9223372036854775808"));
  EXPECT_FALSE(any_integer.matches("1.5e0"));
  EXPECT_FALSE(any_integer.matches("1e20"));  // beyond what a double holds exactly
  EXPECT_FALSE(any_integer.matches("0x10"));
  EXPECT_FALSE(any_integer.matches("12 steps"));
  EXPECT_EQ(any_integer.description(), "an integer in (-inf, inf)");
  EXPECT_EQ(Pattern::integer(1, 1000000).description(), "an integer in [1, 1000000]");
}

TEST(ParameterHandler, RejectsNonFiniteAndPartialNumbers) {
  const Pattern any_real = Pattern::real(-infinity, infinity);
  EXPECT_EQ(any_real.description(), "a real number in (-inf, inf)");
  for (const std::string bad :
       {"nan", "inf", "-inf", "infinity", "NaN", "1e400", "", "1.5 m", "1,5", "+-1", "0x1p3"})
    EXPECT_FALSE(any_real.matches(bad)) << bad;
  EXPECT_TRUE(any_real.matches(" -1.5e-3 "));
  EXPECT_TRUE(any_real.matches("+2"));

  const Pattern unit_interval = Pattern::real(0, 1, false, true);
  EXPECT_TRUE(unit_interval.matches("0"));
  EXPECT_FALSE(unit_interval.matches("1"));
  EXPECT_EQ(unit_interval.description(), "a real number in [0, 1)");
}

TEST(ParameterHandler, BadDeclarationsAreProgrammingErrors) {
  ParameterHandler handler = declared_handler();
  EXPECT_THROW(handler.declare_entry("Bad", "-1", Pattern::real(0, 1), ""), std::logic_error);
  EXPECT_THROW(handler.declare_entry("Output name", "x", Pattern::anything(), ""),
               std::logic_error);
  EXPECT_THROW(handler.declare_entry("A/B", "x", Pattern::anything(), ""), std::logic_error);
  EXPECT_THROW(handler.leave_subsection(), std::logic_error);
  EXPECT_THROW(Pattern::real(1, 0), std::logic_error);
  EXPECT_THROW(handler.get("Particles/Densty"), std::logic_error);
  EXPECT_THROW(handler.get_double("Particles/Contact model/Law"), std::logic_error);
}

}  // namespace
