#include "flags/flag_parser.h"

#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "flags/environment.h"
#include "flags/flag_values.h"

namespace clawplan::flags {
namespace {

// A parser of the shape the tools declare: value flags, one repeatable,
// one switch; --listen and --workers bound to variables.
FlagParser ToolFlags() {
  FlagParser f;
  f.AddValue("listen", "ADDR", "address to listen on");
  f.AddValue("workers", "N", "analyses at once");
  f.AddValue("direction", "X,Y,Z", "drag direction", /*repeatable=*/true);
  f.AddSwitch("help", "print this text");
  f.BindEnv("listen", "CLAWPLAN_LISTEN");
  f.BindEnv("workers", "CLAWPLAN_WORKERS");
  return f;
}

std::string Error(const Status& s) { return s.ok() ? "(ok)" : s.message(); }

auto WorkersIn1To1024() {
  return [](const std::string& flag, const std::string& text) {
    return ParseIntFlag(flag, text, 1, 1024);
  };
}

TEST(FlagParser, ReadsBothSpellingsSwitchesAndPositionals) {
  FlagParser f = ToolFlags();
  ASSERT_TRUE(
      f.Parse({"in.xyz", "--listen", "h:1", "--workers=3", "--help", "-x"}, FixedEnvironment())
          .ok());
  EXPECT_EQ(f.Get("listen"), "h:1");
  EXPECT_EQ(f.Get("workers"), "3");
  EXPECT_TRUE(f.Has("help"));
  EXPECT_FALSE(f.Has("direction"));
  EXPECT_EQ(f.Get("direction"), std::nullopt);
  EXPECT_EQ(f.positional(), (std::vector<std::string>{"in.xyz", "-x"}));
  EXPECT_EQ(f.Source("listen"), ValueSource::kCommandLine);
  EXPECT_EQ(f.Source("direction"), ValueSource::kUnset);
}

TEST(FlagParser, UnknownFlagIsAnErrorNamingIt) {
  FlagParser f = ToolFlags();
  const Status s = f.Parse({"--listne", "h:1"}, FixedEnvironment());
  EXPECT_EQ(s.code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(Error(s), "unknown flag --listne (see --help)");
}

TEST(FlagParser, MissingValueIsAnError) {
  FlagParser f = ToolFlags();
  const Status s = f.Parse({"--workers"}, FixedEnvironment());
  EXPECT_EQ(s.code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(Error(s), "flag --workers needs a value (N)");
  // "--workers=" is an empty value, not a missing one.
  FlagParser g = ToolFlags();
  ASSERT_TRUE(g.Parse({"--workers="}, FixedEnvironment()).ok());
  EXPECT_EQ(g.Get("workers"), "");
}

TEST(FlagParser, RepeatedFlagIsAnErrorUnlessRepeatable) {
  FlagParser f = ToolFlags();
  const Status s = f.Parse({"--workers", "1", "--workers=2"}, FixedEnvironment());
  EXPECT_EQ(s.code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(Error(s), "flag --workers given more than once");

  FlagParser g = ToolFlags();
  ASSERT_TRUE(g.Parse({"--direction", "1,0,0", "--direction=0,1,0"}, FixedEnvironment()).ok());
  EXPECT_EQ(g.GetAll("direction"), (std::vector<std::string>{"1,0,0", "0,1,0"}));
  EXPECT_EQ(g.Get("direction"), "0,1,0");
}

TEST(FlagParser, SwitchWithValueIsAnError) {
  FlagParser f = ToolFlags();
  const Status s = f.Parse({"--help=yes"}, FixedEnvironment());
  EXPECT_EQ(s.code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(Error(s), "flag --help takes no value");
}

TEST(FlagParser, EnvironmentGivesTheValueOfABoundFlag) {
  FlagParser f = ToolFlags();
  ASSERT_TRUE(f.Parse({}, FixedEnvironment({{"CLAWPLAN_LISTEN", "0.0.0.0:1"}})).ok());
  EXPECT_TRUE(f.Has("listen"));
  EXPECT_EQ(f.Get("listen"), "0.0.0.0:1");
  EXPECT_EQ(f.GetAll("listen"), (std::vector<std::string>{"0.0.0.0:1"}));
  EXPECT_EQ(f.Source("listen"), ValueSource::kEnvironment);
  EXPECT_EQ(f.Origin("listen"), "CLAWPLAN_LISTEN (--listen)");
  EXPECT_FALSE(f.Has("workers"));
}

TEST(FlagParser, CommandLineWinsOverEnvironment) {
  FlagParser f = ToolFlags();
  ASSERT_TRUE(f.Parse({"--workers", "3"},
                      FixedEnvironment({{"CLAWPLAN_WORKERS", "9"}, {"CLAWPLAN_LISTEN", "e:1"}}))
                  .ok());
  EXPECT_EQ(f.Get("workers"), "3");
  EXPECT_EQ(f.Source("workers"), ValueSource::kCommandLine);
  EXPECT_EQ(f.Origin("workers"), "--workers");
  EXPECT_EQ(f.Get("listen"), "e:1");  // the other variable still applies
}

TEST(FlagParser, EmptyVariableIsSet) {
  FlagParser f = ToolFlags();
  ASSERT_TRUE(f.Parse({}, FixedEnvironment({{"CLAWPLAN_WORKERS", ""}})).ok());
  EXPECT_EQ(f.Get("workers"), "");
  EXPECT_EQ(f.Source("workers"), ValueSource::kEnvironment);
}

TEST(FlagParser, OnlyBoundFlagsReadTheEnvironment) {
  int lookups = 0;
  std::vector<std::string> names;
  const EnvLookup counting = [&](const char* name) -> const char* {
    ++lookups;
    names.push_back(name);
    return "from-env";
  };
  FlagParser unbound;
  unbound.AddValue("listen", "ADDR", "address");
  unbound.AddSwitch("help", "help");
  unbound.BindEnv("help", "CLAWPLAN_HELP");  // a switch: no effect
  unbound.BindEnv("nope", "CLAWPLAN_NOPE");  // undeclared: no effect
  ASSERT_TRUE(unbound.Parse({}, counting).ok());
  EXPECT_EQ(lookups, 0);
  EXPECT_FALSE(unbound.Has("listen"));
  EXPECT_FALSE(unbound.Has("help"));

  FlagParser bound = ToolFlags();
  ASSERT_TRUE(bound.Parse({"--listen", "h:1"}, counting).ok());
  EXPECT_EQ(names, (std::vector<std::string>{"CLAWPLAN_WORKERS"}));  // --listen was given
}

TEST(FlagParser, SyntaxErrorsComeBeforeTheEnvironment) {
  FlagParser f = ToolFlags();
  EXPECT_FALSE(f.Parse({"--bogus"}, FixedEnvironment({{"CLAWPLAN_WORKERS", "2"}})).ok());
}

TEST(FlagParser, ReadParsesAValueOrKeepsTheDefault) {
  FlagParser f = ToolFlags();
  ASSERT_TRUE(f.Parse({"--workers", "12"}, FixedEnvironment()).ok());
  int workers = 1;
  ASSERT_TRUE(f.Read("workers", WorkersIn1To1024(), &workers).ok());
  EXPECT_EQ(workers, 12);
  int unset = 7;
  FlagParser g = ToolFlags();
  ASSERT_TRUE(g.Parse({}, FixedEnvironment()).ok());
  ASSERT_TRUE(g.Read("workers", WorkersIn1To1024(), &unset).ok());
  EXPECT_EQ(unset, 7);
}

TEST(FlagParser, BadValueNamesTheFlag) {
  FlagParser f = ToolFlags();
  ASSERT_TRUE(f.Parse({"--workers", "nan"}, FixedEnvironment()).ok());
  int workers = 5;
  const Status s = f.Read("workers", WorkersIn1To1024(), &workers);
  EXPECT_EQ(s.code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(Error(s), "--workers: expected a whole number in [1, 1024] (got 'nan')");
  EXPECT_EQ(workers, 5);  // unchanged on error
}

TEST(FlagParser, BadEnvironmentValueNamesTheVariableAndTheFlag) {
  FlagParser f = ToolFlags();
  ASSERT_TRUE(f.Parse({}, FixedEnvironment({{"CLAWPLAN_WORKERS", "x"}})).ok());
  int workers = 5;
  const Status s = f.Read("workers", WorkersIn1To1024(), &workers);
  EXPECT_EQ(s.code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(Error(s),
            "CLAWPLAN_WORKERS (--workers): expected a whole number in [1, 1024] (got 'x')");
  EXPECT_EQ(workers, 5);
}

TEST(FlagParser, NameOriginPrefixesOtherMessagesAndKeepsOk) {
  FlagParser f = ToolFlags();
  ASSERT_TRUE(f.Parse({"--listen", "h:1"}, FixedEnvironment({{"CLAWPLAN_WORKERS", "0"}})).ok());
  EXPECT_TRUE(f.NameOrigin("workers", Status::Ok()).ok());
  const Status other = f.NameOrigin("workers", OutOfRange("too many"));
  EXPECT_EQ(other.code(), StatusCode::kOutOfRange);
  EXPECT_EQ(other.message(), "CLAWPLAN_WORKERS (--workers): too many");
  // "--workersX" is not "--workers": prefixed, not rewritten.
  EXPECT_EQ(f.NameOrigin("workers", InvalidArgument("--workersX: y")).message(),
            "CLAWPLAN_WORKERS (--workers): --workersX: y");
  // A command-line value's message stays as it is.
  EXPECT_EQ(f.NameOrigin("listen", InvalidArgument("--listen: bad")).message(), "--listen: bad");
}

TEST(FlagParser, HelpShowsVariablesAndDefaults) {
  FlagParser f = ToolFlags();
  f.DescribeDefault("workers", "4 (the cores)");
  f.DescribeDefault("direction", "0,-1,0");
  EXPECT_EQ(f.Help(),
            "  --listen ADDR      address to listen on\n"
            "                     env CLAWPLAN_LISTEN\n"
            "  --workers N        analyses at once\n"
            "                     env CLAWPLAN_WORKERS, default 4 (the cores)\n"
            "  --direction X,Y,Z  drag direction (repeatable)\n"
            "                     default 0,-1,0\n"
            "  --help             print this text\n");
}

TEST(FlagParser, HelpWithoutVariablesIsOneLineAFlag) {
  FlagParser f;
  f.AddValue("out", "FILE", "write here");
  f.AddSwitch("json", "JSON output");
  EXPECT_EQ(f.Help(),
            "  --out FILE  write here\n"
            "  --json      JSON output\n");
}

TEST(Environment, FixedEnvironmentHoldsExactlyItsVariables) {
  const EnvLookup env = FixedEnvironment({{"A", "1"}, {"EMPTY", ""}});
  ASSERT_NE(env("A"), nullptr);
  EXPECT_STREQ(env("A"), "1");
  ASSERT_NE(env("EMPTY"), nullptr);
  EXPECT_STREQ(env("EMPTY"), "");
  EXPECT_EQ(env("B"), nullptr);
  const EnvLookup copy = env;  // copies share the values
  EXPECT_STREQ(copy("A"), "1");
  EXPECT_EQ(FixedEnvironment()("A"), nullptr);
}

TEST(Environment, ProcessEnvironmentReadsGetenv) {
  // PATH is set in every environment the tests run in; no variable is set.
  const char* path = std::getenv("PATH");
  ASSERT_NE(path, nullptr);
  EXPECT_STREQ(ProcessEnvironment()("PATH"), path);
  EXPECT_EQ(ProcessEnvironment()("CLAWPLAN_FLAGS_TEST_SURELY_UNSET_7f3a"), nullptr);
}

}  // namespace
}  // namespace clawplan::flags
