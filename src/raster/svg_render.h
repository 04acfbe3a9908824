#pragma once
// Rasterising the filled shapes of an SVG document with Cairo (the SVG node). Substance's SVG
// node draws filled shapes only (no strokes), so this renders: path (all commands, arcs
// included), rect, circle, ellipse, polygon, polyline; fill colours (#rgb, #rrggbb, rgb(),
// basic names), fill-opacity, opacity, fill-rule, style="fill:...", transforms (matrix,
// translate, scale, rotate, skewX, skewY) on shapes and groups. Gradients, text, images,
// <use> and CSS classes are not drawn.
#include <string>

#include "core/image.h"

namespace mm {

// Renders `svg` into a width x height RGBA image, straight alpha, transparent where nothing is
// drawn. The viewBox (else width/height, else the shapes' own units) is fitted into the image
// keeping its aspect ratio, centred (SVG's default xMidYMid meet). Throws UserError (field
// "svg") when the text is not an SVG document.
Image render_svg(const std::string& svg, int width, int height);

}  // namespace mm
