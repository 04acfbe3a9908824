#include "support/corpus_binding.h"

#include <gtest/gtest.h>

#include "core/diagnostic.h"
#include "sbs/sbs_reader.h"

namespace mm::test {

namespace fs = std::filesystem;

fs::path corpus_dir() {
  return fs::path(MM_SHARED_DIR) / "corpus" / "sbs";
}

CorpusBinding corpus_binding(const CorpusBindingQuery& q) {
  CorpusBinding out;
  const fs::path dir = corpus_dir();
  std::vector<std::string> files = q.files;
  if (files.empty() && fs::exists(dir)) {
    for (const auto& e : fs::recursive_directory_iterator(dir))
      if (e.path().extension() == ".sbs") files.push_back(fs::relative(e.path(), dir).string());
  }
  for (const std::string& f : files) {
    if (!fs::exists(dir / f)) {
      out.missing.push_back(f);
      continue;
    }
    Package p;
    try {
      p = read_sbs_file(dir / f);
    } catch (const UserError& err) {
      out.unread.push_back(f + ": " + err.what());
      continue;
    }
    for (const Graph& g : p.graphs)
      for (const Node& n : g.nodes)
        for (const std::string& type : q.types) {
          if (n.type == type && !n.custom_def) {
            ++out.bound[type];
            if (q.on_bound) q.on_bound(f, n);
          }
          auto it = q.graph_of.find(type);
          const std::string suffix = "/" + (it == q.graph_of.end() ? type : it->second);
          if (n.custom_def && n.type.size() > suffix.size() && n.type.ends_with(suffix))
            out.unbound.push_back(f + ": " + n.type);
        }
  }
  return out;
}

void expect_bound(const CorpusBinding& b, const std::map<std::string, size_t>& at_least) {
  EXPECT_TRUE(b.missing.empty()) << b.missing.size() << " missing, first " << b.missing[0];
  EXPECT_TRUE(b.unread.empty()) << b.unread.size() << " unread, first " << b.unread[0];
  for (const auto& [type, count] : at_least) EXPECT_GE(b.bound_count(type), count) << type;
  EXPECT_TRUE(b.unbound.empty()) << b.unbound.size() << " unbound, first "
                                 << (b.unbound.empty() ? "" : b.unbound[0]);
}

}  // namespace mm::test
