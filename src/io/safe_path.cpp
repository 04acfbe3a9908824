#include "io/safe_path.h"

#include <cctype>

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

// The path with its symbolic links resolved as far as it exists, absolute and normalized.
fs::path real_path(const fs::path& p) {
  std::error_code ec;
  fs::path abs = fs::absolute(p, ec);
  if (ec) abs = p;
  fs::path real = fs::weakly_canonical(abs, ec);
  return ec ? abs.lexically_normal() : real;
}
}  // namespace

void ReadPolicy::add_root(const fs::path& dir) {
  fs::path r = real_path(dir);
  for (const auto& have : roots)
    if (have == r) return;
  roots.push_back(std::move(r));
}

bool ReadPolicy::allows(const fs::path& path) const {
  if (roots.empty()) return true;
  const fs::path real = real_path(path);
  for (const auto& r : roots)
    if (is_within(r, real)) return true;
  return false;
}

void ReadPolicy::check(const fs::path& path, const std::string& what) const {
  if (allows(path)) return;
  std::string list;
  for (const auto& r : roots) list += (list.empty() ? "" : ", ") + r.string();
  Diagnostic d;
  d.message = what + " '" + path.string() + "' resolves to '" + real_path(path).string() +
              "', outside the sandbox folder" + (roots.size() > 1 ? "s" : "") + " (" + list +
              "); refused; add " + flag + " for its folder to allow it";
  throw UserError(d);
}

bool is_foreign_path(const std::string& w) {
  if (w.size() >= 2 && std::isalpha(static_cast<unsigned char>(w[0])) && w[1] == ':') return true;
  return w.rfind("\\\\", 0) == 0 || w.rfind("//", 0) == 0;
}

fs::path resolve_package_path(const fs::path& base, const std::string& written,
                              const ReadPolicy& policy, const std::string& what) {
  if (written.empty()) refuse(written, "is empty");
  if (written.find('\0') != std::string::npos) refuse(written, "contains a NUL character");
  std::string p = written.rfind("file://", 0) == 0 ? written.substr(7) : written;
  for (char& c : p)
    if (c == '\\') c = '/';
  fs::path full = fs::path(p).is_absolute() ? fs::path(p) : base / p;
  full = full.lexically_normal();
  policy.check(full, what);
  return full;
}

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
