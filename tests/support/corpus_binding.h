#pragma once
// How the corpus's instances of library graphs were read: bound to their catalog entries, or kept
// as custom nodes (then the catalog's identifiers or slot names missed them). Shared by the
// library-node tests that check their nodes bind in real files.
#include <cstddef>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "graph/graph.h"

namespace mm::test {

// The corpus of real .sbs files (../shared/corpus/sbs); may not exist.
std::filesystem::path corpus_dir();

struct CorpusBinding {
  std::map<std::string, size_t> bound;  // wanted type -> instances bound to the catalog
  std::vector<std::string> unbound;     // "file: type" of custom nodes named like a wanted graph
  std::vector<std::string> unread;      // "file: error" of files that could not be read
  std::vector<std::string> missing;     // listed files that are not in the corpus

  size_t bound_count(const std::string& type) const {
    auto it = bound.find(type);
    return it == bound.end() ? 0 : it->second;
  }
};

struct CorpusBindingQuery {
  std::vector<std::string> types;  // catalog node types
  // Corpus-relative files to read; empty: every .sbs file of the corpus.
  std::vector<std::string> files;
  // The library graph's name where it differs from the type (e.g. a "_2" catalog variant).
  std::map<std::string, std::string> graph_of;
  // Called for every bound instance, with the corpus-relative file.
  std::function<void(const std::string& file, const Node&)> on_bound;
};

// Reads the files (resource paths outside a package allowed: only node types are looked at).
CorpusBinding corpus_binding(const CorpusBindingQuery& q);

// gtest expectations: every listed file was read, each type has at least its count of bound
// instances, and no instance of the wanted graphs stayed custom.
void expect_bound(const CorpusBinding& b, const std::map<std::string, size_t>& at_least);

}  // namespace mm::test
