#pragma once
// File helpers: whole-file reads with a size limit, and atomic writes (temporary file + rename)
// so an interrupted or failed command never leaves a half-written output.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>

namespace mm {

// Default read limit for graph files (bytes).
inline constexpr uint64_t kMaxInputFileBytes = 256ull << 20;

// Reads a whole file; throws UserError naming the file when missing, unreadable or too large.
std::string read_file(const std::filesystem::path& path, uint64_t max_bytes = kMaxInputFileBytes);

// Writes bytes to `path` atomically; throws UserError on failure.
void write_file_atomic(const std::filesystem::path& path, const std::string& bytes);

// Calls writer(tmp_path) to produce the file at a temporary path next to `path`, then renames it
// into place. On exception the temporary file is removed and the exception rethrown.
void write_atomic_with(const std::filesystem::path& path,
                       const std::function<void(const std::filesystem::path&)>& writer);

}  // namespace mm
