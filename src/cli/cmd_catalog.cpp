// `multimat catalog`: the node types multimat knows.
#include <algorithm>
#include <cstdio>

#include "catalog/catalog.h"
#include "catalog/catalog_versions.h"
#include "cli/cli.h"
#include "core/file_util.h"
#include "viz/contact_sheet.h"

namespace mm {
namespace {

std::string ports(const std::vector<PortDef>& ps) {
  std::string s;
  for (const auto& p : ps) {
    if (!s.empty()) s += ",";
    s += p.name + ":" + std::string(port_type_name(p.type));
  }
  return s.empty() ? "-" : s;
}

int run_catalog(const CliOptions& o) {
  if (!o.positional.empty()) throw UsageError("catalog takes no arguments");
  const Catalog& cat = Catalog::builtin();
  if (!o.contact_sheet.empty()) {
    // Every node at its defaults: DIR/contact_sheet.md and DIR/images/contact_sheet_<cat>.png.
    const auto files = build_contact_sheet(render_contact_entries(cat));
    for (const auto& f : files)
      write_file_atomic(std::filesystem::path(o.contact_sheet) / f.name, f.bytes);
    std::printf("wrote %s/contact_sheet.md and %zu images\n", o.contact_sheet.c_str(),
                files.size() - 1);
    return kExitOk;
  }
  if (o.versions) {
    const std::string md = versions_markdown(cat);
    std::fwrite(md.data(), 1, md.size(), stdout);
    return kExitOk;
  }
  if (o.json) {
    std::printf("%s\n", catalog_to_json(cat).c_str());
    return kExitOk;
  }
  std::vector<std::vector<std::string>> rows = {
      {"NAME", "KIND", "LABEL", "INPUTS", "OUTPUTS", "DOC"}};
  for (const auto& n : cat.nodes())
    rows.push_back({n->name, std::string(node_kind_name(n->kind)), n->label, ports(n->inputs),
                    ports(n->outputs), n->doc});
  std::vector<size_t> width(6, 0);
  for (const auto& r : rows)
    for (size_t k = 0; k + 1 < r.size(); ++k) width[k] = std::max(width[k], r[k].size());
  for (const auto& r : rows) {
    std::string line;
    for (size_t k = 0; k < r.size(); ++k) {
      line += r[k];
      if (k + 1 < r.size()) line += std::string(width[k] - r[k].size() + 2, ' ');
    }
    std::printf("%s\n", line.c_str());
  }
  return kExitOk;
}

Subcommand make_catalog() {
  Subcommand c;
  c.name = "catalog";
  c.summary = "list the node types (name, kind, label, ports, doc), or their JSON";
  c.usage = "[--json] [--versions] [--contact-sheet DIR]";
  c.example = "multimat catalog --json > catalog.json";
  c.run = run_catalog;
  return c;
}

}  // namespace

Subcommand catalog_subcommand() {
  return make_catalog();
}

}  // namespace mm
