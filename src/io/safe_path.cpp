#include "io/safe_path.h"

#include "core/diagnostic.h"

namespace mm {

namespace fs = std::filesystem;

namespace {
[[noreturn]] void refuse(const std::string& path, const std::string& why) {
  Diagnostic d;
  d.message = "path '" + path + "' " + why;
  throw UserError(d);
}

// True when `p` is `base` or below it (both absolute and normalized).
bool is_within(const fs::path& base, const fs::path& p) {
  auto b = base.begin(), e = base.end();
  auto q = p.begin();
  for (; b != e; ++b, ++q) {
    if (b->empty()) continue;  // trailing separator of a directory path
    if (q == p.end() || *b != *q) return false;
  }
  return true;
}
}  // namespace

fs::path resolve_inside(const fs::path& base, const std::string& relative) {
  if (relative.empty()) refuse(relative, "is empty");
  if (relative.find('\0') != std::string::npos) refuse(relative, "contains a NUL character");
  // Windows-style separators would hide '..' components from the POSIX path parser.
  std::string norm = relative;
  for (char& c : norm)
    if (c == '\\') c = '/';
  fs::path rel(norm);
  if (rel.is_absolute() || rel.has_root_name() || rel.has_root_directory())
    refuse(relative, "is absolute; only paths relative to the graph's folder are allowed");
  for (const auto& part : rel)
    if (part == "..") refuse(relative, "escapes the graph's folder ('..' is not allowed)");
  std::error_code ec;
  fs::path abs_base = fs::weakly_canonical(fs::absolute(base, ec), ec);
  if (ec) abs_base = fs::absolute(base).lexically_normal();
  fs::path joined = abs_base / rel;
  // Symbolic links inside the folder may still point outside it.
  fs::path real = fs::weakly_canonical(joined, ec);
  if (!ec && !is_within(abs_base, real))
    refuse(relative, "escapes the graph's folder through a symbolic link");
  return joined;
}

}  // namespace mm
