// Every function graph of the .sbs corpus: text round trip, type check and compilation.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <set>

#include "core/diagnostic.h"
#include "fn/fn_dynamic.h"
#include "fn/fn_program.h"
#include "fn/fn_text.h"
#include "fn/fn_typecheck.h"
#include "sbs/sbs_reader.h"

namespace mm {
namespace {

struct Found {
  std::string where;
  const FunctionGraph* fn;
  const Graph* graph;  // null for package functions
  const Package* pkg;
  std::vector<std::pair<std::string, ValueType>> lanes;
  const FunctionDef* def = nullptr;
};

TEST(FnCorpus, EveryFunctionRoundTripsTypeChecksAndCompiles) {
  std::filesystem::path dir = std::filesystem::path(MM_SHARED_DIR) / "corpus" / "sbs";
  if (!std::filesystem::exists(dir)) GTEST_SKIP() << "no corpus at " << dir;
  std::vector<Package> pkgs;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir)) {
    if (e.path().extension() != ".sbs") continue;
    try {
      pkgs.push_back(read_sbs_file(e.path()));
    } catch (const UserError&) {
      // Unreadable packages are the reader's tests' business.
    }
  }
  ASSERT_GT(pkgs.size(), 50u);
  std::vector<Found> all;
  for (const Package& p : pkgs) {
    for (const FunctionDef& f : p.functions)
      all.push_back({p.identifier + ": function " + f.identifier, &f.body, nullptr, &p, {}, &f});
    for (const Graph& g : p.graphs)
      for (const Node& n : g.nodes) {
        for (const auto& [name, param] : n.params)
          if (param.function) {
            std::vector<std::pair<std::string, ValueType>> lanes;
            if (name == "perpixel") lanes = {{"$pos", ValueType::Float2}};
            all.push_back({p.identifier + "/" + g.name + "/" + n.id + "." + name,
                           param.function.get(), &g, &p, lanes});
          }
        if (n.fxmap)
          for (const FxNode& fx : n.fxmap->nodes)
            for (const auto& [name, fn] : fx.dynamic)
              all.push_back({p.identifier + "/" + g.name + "/" + n.id + " fx." + name,
                             fn.get(),
                             &g,
                             &p,
                             {{"$pos", ValueType::Float2},
                              {"$depth", ValueType::Float},
                              {"$depthpow2", ValueType::Float},
                              {"$number", ValueType::Float}}});
      }
  }
  ASSERT_GT(all.size(), 200u);
  int round_trip = 0, typed = 0, compiled = 0;
  // Functions reading a variable nothing defines (read as 0): a graph parameter that is not
  // declared, apart from `#name` value inputs (defined by a connection at execution).
  int reading_undefined = 0;
  std::set<std::string> undefined_names;
  std::map<std::string, int> type_errors, compile_errors;
  std::map<std::string, std::string> examples;
  for (const Found& f : all) {
    std::string text = format_function(*f.fn);
    FunctionGraph back = parse_function(text);
    if (format_function(back) == text && back.nodes.size() == f.fn->nodes.size()) ++round_trip;
    try {
      typecheck_function(*f.fn, &f.pkg->functions);
      ++typed;
    } catch (const UserError& e) {
      std::string m = e.diagnostic().message;
      std::string key = m.substr(m.find(':') + 2).substr(0, 60);
      ++type_errors[key];
      examples[key] = f.where + ": " + m;
      continue;
    }
    FnEnv env;
    env.lane_vars = f.lanes;
    env.functions = &f.pkg->functions;
    FnLookup params = exposed_param_lookup(f.graph, nullptr);
    if (f.def) {
      // A package function reads its inputs: their defaults stand in for a call.
      const FunctionDef* def = f.def;
      params = [def](std::string_view name) -> std::optional<Value> {
        for (const GraphParam& q : def->inputs)
          if (q.id == name) return q.default_value;
        return std::nullopt;
      };
    }
    env.lookup = builtin_lookup({9, 9}, 3, 0, params);
    std::vector<std::string> undefined;
    env.undefined_vars = &undefined;
    try {
      FunctionGraph body = *f.fn;
      compile_function(body, env);
      ++compiled;
      bool plain = false;
      for (const std::string& u : undefined)
        if (u.empty() || u[0] != '#') {
          plain = true;
          undefined_names.insert(u);
        }
      reading_undefined += plain;
    } catch (const UserError& e) {
      std::string m = e.diagnostic().message;
      std::string key = m.substr(m.find(':') + 2).substr(0, 40);
      ++compile_errors[key];
      examples["c " + key] = f.where + ": " + m;
    }
  }
  std::string report;
  for (const auto& [k, c] : type_errors)
    report += "type  " + std::to_string(c) + "x " + examples[k] + "\n";
  for (const auto& [k, c] : compile_errors)
    report += "compile " + std::to_string(c) + "x " + examples["c " + k] + "\n";
  std::cout << all.size() << " functions, " << round_trip << " round trips, " << typed
            << " type-checked, " << compiled << " compiled, " << reading_undefined
            << " read undefined variables (" << undefined_names.size() << " names)\n"
            << report;
  EXPECT_EQ(round_trip, int(all.size()));
  // What is left: 5 library functions multimat does not implement (HSVtoRGB, RGBtoHSV, clamp,
  // temperature_to_rgb), `#name` value connections and reads of
  // parameters a graph never declares. Raise these bounds as support grows.
  EXPECT_GE(typed, 635);
  EXPECT_GE(compiled, 580);
  // Real graphs do read variables nothing defines (parameters deleted after the function was
  // written): the reason they read as 0 rather than fail.
  EXPECT_GT(reading_undefined, 0);
}

}  // namespace
}  // namespace mm
