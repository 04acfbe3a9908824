#include "raster/fonts.h"

#include <cairo-ft.h>
#include <cairo.h>
#include <ft2build.h>
#include FT_FREETYPE_H

#include <filesystem>
#include <map>
#include <mutex>

#include "core/diagnostic.h"

namespace mm {
namespace {

std::mutex& font_mutex() {
  static std::mutex m;
  return m;
}

FT_Library ft_library() {
  static FT_Library lib = [] {
    FT_Library l = nullptr;
    if (FT_Init_FreeType(&l) != 0) throw InternalError("FreeType could not be initialised");
    return l;
  }();
  return lib;
}

std::string find_font(const char* file) {
  // fonts-dejavu-core installs here on Debian; MM_FONT_DIR overrides it.
  std::vector<std::filesystem::path> dirs;
  if (const char* d = std::getenv("MM_FONT_DIR")) dirs.emplace_back(d);
  dirs.emplace_back("/usr/share/fonts/truetype/dejavu");
  dirs.emplace_back("/usr/share/fonts/dejavu");
  for (const auto& d : dirs) {
    std::error_code ec;
    if (std::filesystem::is_regular_file(d / file, ec)) return (d / file).string();
  }
  return {};
}

}  // namespace

const std::string& default_font_path(bool bold) {
  static const std::string regular = find_font("DejaVuSans.ttf");
  static const std::string bold_path = find_font("DejaVuSans-Bold.ttf");
  return bold ? bold_path : regular;
}

cairo_font_face_t* font_face_for_file(const std::string& path) {
  std::lock_guard<std::mutex> lock(font_mutex());
  static std::map<std::string, cairo_font_face_t*> faces;
  auto it = faces.find(path);
  if (it != faces.end()) return it->second;
  FT_Face face = nullptr;
  if (FT_New_Face(ft_library(), path.c_str(), 0, &face) != 0 || !face) {
    Diagnostic d;
    d.file = path;
    d.message = "cannot read the file as a TrueType or OpenType font";
    throw UserError(d);
  }
  cairo_font_face_t* cf = cairo_ft_font_face_create_for_ft_face(face, 0);
  // Cairo owns the FreeType face from here: it is released with the font face.
  static const cairo_user_data_key_t key{};
  cairo_font_face_set_user_data(cf, &key, face,
                                [](void* f) { FT_Done_Face(static_cast<FT_Face>(f)); });
  faces[path] = cf;
  return cf;
}

cairo_font_face_t* ui_font(bool bold) {
  const std::string& p = default_font_path(bold);
  if (!p.empty()) return font_face_for_file(p);
  static cairo_font_face_t* regular =
      cairo_toy_font_face_create("sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  static cairo_font_face_t* heavy =
      cairo_toy_font_face_create("sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
  return bold ? heavy : regular;
}

}  // namespace mm
