#pragma once
// The corpus walk shared by `multimat prep` and `multimat coverage`: the .sbs files of the
// inputs (files or folders searched recursively), the packages read from them (each read once,
// cached with its error), and the resolution of local dependencies, through the package search
// path when the file a package names is absent or compiled (.sbsar).
#include <filesystem>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "dataset/prep.h"
#include "sbs/sbs_package_path.h"
#include "sbs/sbs_reader.h"

namespace mm {

struct CorpusFile {
  std::filesystem::path path;
  std::string shown;  // relative to the input folder it was found in, or the file name
};

class PackageSet {
 public:
  // Throws UserError for an input that is neither a file nor a folder. Input folders are
  // search paths of the reader (dependencies between them are allowed).
  PackageSet(const std::vector<std::filesystem::path>& inputs,
             std::vector<std::filesystem::path> package_paths, const Catalog* catalog = nullptr,
             ReadPolicy policy = {});

  const std::vector<CorpusFile>& files() const { return files_; }
  const SbsReadOptions& read_options() const { return ro_; }
  const PackageSearchPath& package_path() const { return search_; }

  // The package of `file` (read on first use); null with `error` set when it cannot be read.
  const PrepPackage* load(const std::filesystem::path& file, std::string& error);
  // Takes `package`, already read from `file`, as that file's package (it is not read again).
  const PrepPackage* adopt(const std::filesystem::path& file, Package package);
  // Resolves and loads dependency `path` of `from` (see PackageSearchPath::resolve).
  const PrepPackage* load_dependency(const PrepPackage& from, const std::string& path,
                                     std::string& error);
  PrepLoader loader();

  // The package's own functions, then those of its local dependencies that resolve (first
  // definition of an identifier wins), for `instance` calls to other packages' functions.
  const std::vector<FunctionDef>& functions_with_dependencies(const PrepPackage& pkg);
  // The same, following from `pkg` only the dependencies whose uid is in `uids` (those a graph
  // uses), then all dependencies of the packages reached.
  std::vector<FunctionDef> functions_with_dependencies(const PrepPackage& pkg,
                                                       const std::set<std::string>& uids);

 private:
  std::vector<CorpusFile> files_;
  SbsReadOptions ro_;
  PackageSearchPath search_;
  std::map<std::filesystem::path, std::pair<std::unique_ptr<Package>, std::unique_ptr<PrepPackage>>>
      cache_;
  std::map<std::filesystem::path, std::string> errors_;
  std::map<const PrepPackage*, std::vector<FunctionDef>> functions_;
  std::vector<FunctionDef> collect_functions(const PrepPackage& pkg,
                                             const std::set<std::string>* uids);
};

}  // namespace mm
