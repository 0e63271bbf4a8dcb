#pragma once
// Text labels. Glyphs come from a TrueType font (DejaVu Sans, Debian's fonts-dejavu-core,
// rasterised by stb_truetype from libstb-dev) so small labels stay readable; $PCMDM_FONT picks
// another .ttf ("builtin": the fallback below). When no font file is found the labels fall back
// to stb_easy_font's built-in stroke font (ASCII only, blockier), so rendering never fails for
// want of a font.
#include <string>
#include <vector>

#include "render/image.h"

namespace pcmdm::render {

bool truetype_font_available();
double text_width(const std::string& utf8, double size_px, bool bold = false);
double line_height(double size_px);
// Draws one line whose box starts at (x, y_top); returns its width in pixels.
double draw_text(Image& img, double x, double y_top, const std::string& utf8, double size_px, const Color& color,
                 bool bold = false);
// The text cut to `max_width` pixels, ending in "..." when it had to be cut.
std::string fit_text(const std::string& utf8, double size_px, double max_width, bool bold = false);
// Word-wrapped into at most `max_lines` lines of `max_width`; the last line is cut with "...".
std::vector<std::string> wrap_text(const std::string& utf8, double size_px, double max_width, int max_lines,
                                   bool bold = false);

}  // namespace pcmdm::render
