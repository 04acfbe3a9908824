#include "core/file_util.h"

#include <unistd.h>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "core/diagnostic.h"

namespace mm {

namespace fs = std::filesystem;

namespace {
[[noreturn]] void file_error(const fs::path& p, const std::string& why) {
  Diagnostic d;
  d.file = p.string();
  d.message = why;
  throw UserError(d);
}
}  // namespace

std::string read_file(const fs::path& path, uint64_t max_bytes) {
  std::error_code ec;
  auto st = fs::status(path, ec);
  if (ec || !fs::exists(st)) file_error(path, "no such file");
  if (fs::is_directory(st)) file_error(path, "is a directory, not a file");
  auto size = fs::file_size(path, ec);
  if (ec) file_error(path, "cannot read: " + ec.message());
  if (size > max_bytes)
    file_error(path, "file is " + std::to_string(size) + " bytes, over the limit of " +
                         std::to_string(max_bytes));
  std::ifstream in(path, std::ios::binary);
  if (!in) file_error(path, std::string("cannot open: ") + std::strerror(errno));
  std::string data(size, '\0');
  in.read(data.data(), static_cast<std::streamsize>(size));
  if (static_cast<uint64_t>(in.gcount()) != size) file_error(path, "short read");
  return data;
}

void write_atomic_with(const fs::path& path, const std::function<void(const fs::path&)>& writer) {
  static std::atomic<int> counter{0};
  fs::path dir = path.parent_path();
  if (!dir.empty()) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) file_error(dir, "cannot create directory: " + ec.message());
  }
  fs::path tmp = path;
  tmp += ".tmp" + std::to_string(::getpid()) + "_" + std::to_string(counter.fetch_add(1));
  try {
    writer(tmp);
  } catch (...) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw;
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    file_error(path, "cannot write: " + ec.message());
  }
}

void write_file_atomic(const fs::path& path, const std::string& bytes) {
  write_atomic_with(path, [&](const fs::path& tmp) {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) file_error(path, std::string("cannot write: ") + std::strerror(errno));
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.close();
    if (!out) file_error(path, "write failed (disk full?)");
  });
}

}  // namespace mm
