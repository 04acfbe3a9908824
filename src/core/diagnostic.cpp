#include "core/diagnostic.h"

#include <sstream>

namespace mm {

std::string Diagnostic::to_string() const {
  std::string out;
  auto part = [&out](const std::string& prefix, const std::string& v) {
    if (v.empty()) return;
    out += prefix;
    out += v;
    out += ": ";
  };
  part("", file);
  part("graph ", graph);
  part("node ", node);
  part("field ", field);
  if (severity == Severity::Warning) out += "warning: ";
  if (severity == Severity::Note) out += "note: ";
  out += message;
  return out;
}

bool has_errors(const Diagnostics& d) {
  for (const auto& x : d)
    if (x.severity == Severity::Error) return true;
  return false;
}

std::string to_string(const Diagnostics& d) {
  std::string out;
  for (const auto& x : d) {
    out += x.to_string();
    out += '\n';
  }
  return out;
}

UserError::UserError(Diagnostic d) : std::runtime_error(d.to_string()), diag_(std::move(d)) {}

UserError::UserError(std::string node, std::string field, std::string message)
    : UserError(Diagnostic{
          Severity::Error, {}, {}, std::move(node), std::move(field), std::move(message)}) {}

void rethrow_with(const UserError& e, const std::string& file, const std::string& graph,
                  const std::string& node) {
  Diagnostic d = e.diagnostic();
  if (d.file.empty()) d.file = file;
  if (d.graph.empty()) d.graph = graph;
  if (d.node.empty()) d.node = node;
  throw UserError(std::move(d));
}

void internal_fail(const char* cond, const char* file, int line) {
  std::ostringstream os;
  os << "internal error (a bug in multimat): " << cond << " at " << file << ':' << line;
  throw InternalError(os.str());
}

}  // namespace mm
