#pragma once
// Fonts for Cairo drawing (graph pictures, the Text node): TrueType files loaded through
// FreeType, so the same file gives the same glyphs on every machine (no fontconfig matching).
#include <string>

typedef struct _cairo_font_face cairo_font_face_t;

namespace mm {

// Path of the default DejaVu Sans font (fonts-dejavu-core), or of its bold face; empty when
// it is not installed.
const std::string& default_font_path(bool bold = false);

// A Cairo font face for a TrueType/OpenType file, loaded once per path and kept for the life
// of the process (the caller does not destroy it). Throws UserError naming the file when it
// cannot be read as a font.
cairo_font_face_t* font_face_for_file(const std::string& path);

// The default UI font (DejaVu Sans, regular or bold); falls back to Cairo's "sans-serif" when
// the DejaVu files are missing.
cairo_font_face_t* ui_font(bool bold = false);

}  // namespace mm
