#pragma once
// The catalog YAML files, embedded at build time (generated catalog_data.cpp).
#include <span>

namespace mm {

struct EmbeddedFile {
  const char* name;
  const char* text;
};

std::span<const EmbeddedFile> embedded_catalog_files();

}  // namespace mm
