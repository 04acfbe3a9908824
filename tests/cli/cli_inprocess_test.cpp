// cli_main in-process: a subcommand registered from another file (as other developers add
// theirs), the option table, and how each kind of failure is reported.
#include <gtest/gtest.h>

#include <set>
#include <vector>

#include "cli/cli.h"
#include "cli/cli_util.h"
#include "core/diagnostic.h"

namespace mm {
namespace {

int run_probe(const CliOptions& o) {
  const std::string what = o.positional.empty() ? "" : o.positional[0];
  if (what == "internal") MM_INTERNAL_ASSERT(1 + 1 == 3);
  if (what == "logic") throw std::logic_error("unexpected state");
  if (what == "user") {
    Diagnostic d;
    d.file = "m.yaml";
    d.graph = "g";
    d.node = "n3";
    d.field = "params.opacity";
    d.message = "expected a number";
    throw UserError(d);
  }
  if (what == "usage") throw UsageError("probe needs a mode");
  return 0;
}

Subcommand make_probe() {
  Subcommand c;
  c.name = "zz-test-probe";
  c.summary = "test-only subcommand";
  c.usage = "MODE";
  c.example = "multimat zz-test-probe user";
  c.run = run_probe;
  return c;
}
MM_REGISTER_SUBCOMMAND(make_probe());

struct Result {
  int code;
  std::string out, err;
};

Result call(std::vector<std::string> args) {
  args.insert(args.begin(), "multimat");
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  ::testing::internal::CaptureStdout();
  ::testing::internal::CaptureStderr();
  int code = cli_main(static_cast<int>(args.size()), argv.data());
  Result r{code, ::testing::internal::GetCapturedStdout(),
           ::testing::internal::GetCapturedStderr()};
  return r;
}

TEST(CliInProcess, RegisteredSubcommandAppearsInHelp) {
  Result h = call({"help"});
  EXPECT_EQ(h.code, 0);
  EXPECT_NE(h.out.find("zz-test-probe"), std::string::npos);
  EXPECT_NE(h.out.find("test-only subcommand"), std::string::npos);
  Result s = call({"zz-test-probe", "--help"});
  EXPECT_EQ(s.code, 0);
  EXPECT_NE(s.out.find("usage: multimat zz-test-probe MODE"), std::string::npos);
  // Only options that apply to every command are listed for it.
  EXPECT_NE(s.out.find("--quiet"), std::string::npos);
  EXPECT_EQ(s.out.find("--size"), std::string::npos);
}

TEST(CliInProcess, ErrorFormatsAndExitCodes) {
  Result u = call({"zz-test-probe", "user"});
  EXPECT_EQ(u.code, kExitBadInput);
  EXPECT_EQ(u.err,
            "multimat: error: m.yaml: graph g: node n3: field params.opacity: expected a number\n");
  Result i = call({"zz-test-probe", "internal"});
  EXPECT_EQ(i.code, kExitInternal);
  EXPECT_NE(i.err.find("multimat: internal error: 1 + 1 == 3"), std::string::npos) << i.err;
  EXPECT_NE(i.err.find("this is a bug in multimat"), std::string::npos);
  Result l = call({"zz-test-probe", "logic"});
  EXPECT_EQ(l.code, kExitInternal);
  EXPECT_NE(l.err.find("unexpected state"), std::string::npos);
  Result g = call({"zz-test-probe", "usage"});
  EXPECT_EQ(g.code, kExitUsage);
  EXPECT_EQ(g.err.rfind("multimat: error: probe needs a mode\n", 0), 0u) << g.err;
  EXPECT_EQ(call({"zz-test-probe", "fine"}).code, 0);
}

TEST(CliInProcess, WarningFormat) {
  Diagnostic d;
  d.severity = Severity::Warning;
  d.file = "a.yaml";
  d.node = "n1";
  d.message = "unbound";
  EXPECT_EQ(cli::format_diagnostic(d), "multimat: warning: a.yaml: node n1: unbound");
  d.severity = Severity::Error;
  d.node.clear();
  EXPECT_EQ(cli::format_diagnostic(d), "multimat: error: a.yaml: unbound");
}

TEST(CliInProcess, OptionTableParsing) {
  char a0[] = "multimat", a1[] = "render", a2[] = "g.yaml", a3[] = "--size=1024", a4[] = "-i",
       a5[] = "albedo=a.png", a6[] = "--", a7[] = "-weird-name.yaml";
  char* argv[] = {a0, a1, a2, a3, a4, a5, a6, a7};
  CliOptions o;
  parse_cli_args("render", 8, argv, 2, o);
  EXPECT_EQ(o.size, 1024);
  ASSERT_EQ(o.inputs.size(), 1u);
  EXPECT_EQ(o.inputs[0].first, "albedo");
  EXPECT_EQ(o.inputs[0].second, "a.png");
  EXPECT_EQ(o.positional, (std::vector<std::string>{"g.yaml", "-weird-name.yaml"}));
  // Every row has a name, help and a setter; names are unique.
  std::set<std::string> names;
  for (const auto& opt : cli_option_table()) {
    ASSERT_FALSE(opt.names.empty());
    EXPECT_FALSE(opt.help.empty());
    EXPECT_TRUE(static_cast<bool>(opt.set));
    for (const auto& n : opt.names) EXPECT_TRUE(names.insert(n).second) << "duplicate " << n;
  }
  EXPECT_THROW(parse_int_option("--seed", "12x", 0, 10), UsageError);
  EXPECT_THROW(parse_int_option("--seed", "11", 0, 10), UsageError);
  EXPECT_EQ(parse_int_option("--seed", "10", 0, 10), 10);
  EXPECT_THROW(parse_float_option("--fail", "nan", 0, 1), UsageError);
}

}  // namespace
}  // namespace mm
