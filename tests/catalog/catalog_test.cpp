#include "catalog/catalog.h"

#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>

#include "catalog/catalog_versions.h"
#include "engine/node_registry.h"

namespace mm {
namespace {

TEST(Catalog, BuiltinLoads) {
  const Catalog& c = Catalog::builtin();
  EXPECT_NE(c.find("output"), nullptr);
  EXPECT_FALSE(c.common_params().empty());
}

// Every catalog entry has an implementation, and every implementation has an entry.
TEST(Catalog, EntriesAndImplementationsMatch) {
  const Catalog& c = Catalog::builtin();
  std::set<std::string> impls;
  for (const auto& n : registered_node_names()) impls.insert(n);
  for (const auto& n : c.nodes())
    EXPECT_TRUE(impls.count(n->name)) << "catalog entry without implementation: " << n->name;
  for (const auto& n : impls)
    EXPECT_NE(c.find(n), nullptr) << "implementation without catalog entry: " << n;
}

TEST(Catalog, EveryNodeIsDocumented) {
  for (const auto& n : Catalog::builtin().nodes()) {
    EXPECT_FALSE(n->doc.empty()) << n->name;
    EXPECT_FALSE(n->label.empty()) << n->name;
    for (const auto& p : n->params) EXPECT_FALSE(p.doc.empty()) << n->name << "." << p.name;
  }
}

TEST(Catalog, CommonParamsOnAtomicNodes) {
  for (const auto& n : Catalog::builtin().nodes()) {
    if (n->kind != NodeKind::Atomic) continue;
    for (const char* p : {"outputsize", "format", "tiling", "randomseed"})
      EXPECT_NE(n->find_param(p), nullptr) << n->name << " lacks " << p;
  }
}

TEST(Catalog, CollectsAllErrors) {
  std::string bad = R"(
- {name: a, kind: atomic, doc: x}
- {name: b, kind: weird, doc: y, filter: b}
- {name: c, kind: atomic, filter: c, params: [{name: p, type: nosuch}]}
)";
  try {
    Catalog::from_yaml({{"bad.yaml", bad}});
    FAIL() << "expected an error";
  } catch (const UserError& e) {
    std::string m = e.what();
    EXPECT_NE(m.find("node a"), std::string::npos) << m;
    EXPECT_NE(m.find("unknown kind 'weird'"), std::string::npos) << m;
    EXPECT_NE(m.find("unknown type 'nosuch'"), std::string::npos) << m;
    EXPECT_NE(m.find("needs a one-line doc"), std::string::npos) << m;
  }
}

// `generate:` (catalog.h, Generate): the one source of the generable node set.
TEST(Catalog, GenerateField) {
  const Catalog& c = Catalog::builtin();
  for (const auto& n : c.nodes())
    if (n->kind == NodeKind::Input) EXPECT_EQ(n->generate, Generate::No) << n->name;
  EXPECT_EQ(c.find("blend")->generate, Generate::Yes);  // the default
  Catalog ok = Catalog::from_yaml({{"ok.yaml", R"(
- {name: a, kind: atomic, filter: a, doc: x, generate: no}
- {name: b, kind: atomic, filter: b, doc: x, generate: allowed}
- {name: c, kind: atomic, filter: c, doc: x, generate: yes}
- {name: d, kind: input, doc: x, generate: no}
)"}});
  EXPECT_EQ(ok.find("a")->generate, Generate::No);
  EXPECT_EQ(ok.find("b")->generate, Generate::Allowed);
  EXPECT_EQ(ok.find("c")->generate, Generate::Yes);
  EXPECT_NE(catalog_to_json(ok).find("\"generate\": \"allowed\""), std::string::npos);
  try {
    Catalog::from_yaml({{"bad.yaml", R"(
- {name: a, kind: atomic, filter: a, doc: x, generate: maybe}
- {name: i, kind: input, doc: y}
)"}});
    FAIL() << "expected an error";
  } catch (const UserError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("generate is yes, allowed or no (got 'maybe')"), std::string::npos) << m;
    EXPECT_NE(m.find("a graph input is never generated"), std::string::npos) << m;
  }
}

TEST(Catalog, MalformedYamlIsAnError) {
  EXPECT_THROW(Catalog::from_yaml({{"x.yaml", "name: [unclosed"}}), UserError);
}

// docs/library_versions.md is generated from the catalog: it must be current.
TEST(Catalog, LibraryVersionsPageIsCurrent) {
  const std::string path = std::string(MM_SOURCE_DIR) + "/docs/library_versions.md";
  std::ifstream in(path);
  ASSERT_TRUE(in) << path;
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), versions_markdown(Catalog::builtin()))
      << "regenerate it: build/release/multimat catalog --versions > docs/library_versions.md";
}

}  // namespace
}  // namespace mm
