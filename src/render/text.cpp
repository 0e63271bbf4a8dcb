#include "render/text.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>

#define STB_TRUETYPE_IMPLEMENTATION
#define STBTT_STATIC
#include <stb/stb_truetype.h>
#include <stb/stb_easy_font.h>

namespace pcmdm::render {
namespace {

std::vector<char32_t> decode_utf8(const std::string& s) {
  std::vector<char32_t> out;
  for (size_t i = 0; i < s.size();) {
    unsigned char c = s[i];
    int extra = c < 0x80 ? 0 : (c >> 5) == 6 ? 1 : (c >> 4) == 14 ? 2 : (c >> 3) == 30 ? 3 : -1;
    if (extra < 0 || (extra > 0 && i + extra >= s.size())) {  // stray byte: show as '?'
      out.push_back(U'?');
      ++i;
      continue;
    }
    char32_t cp = extra == 0 ? c : c & (0x3F >> extra);
    for (int k = 1; k <= extra; ++k) cp = (cp << 6) | (static_cast<unsigned char>(s[i + k]) & 0x3F);
    out.push_back(cp);
    i += extra + 1;
  }
  return out;
}

std::string encode_utf8(const std::vector<char32_t>& cps) {
  std::string s;
  for (char32_t c : cps) {
    if (c < 0x80) {
      s += char(c);
    } else if (c < 0x800) {
      s += char(0xC0 | (c >> 6)), s += char(0x80 | (c & 0x3F));
    } else if (c < 0x10000) {
      s += char(0xE0 | (c >> 12)), s += char(0x80 | ((c >> 6) & 0x3F)), s += char(0x80 | (c & 0x3F));
    } else {
      s += char(0xF0 | (c >> 18)), s += char(0x80 | ((c >> 12) & 0x3F));
      s += char(0x80 | ((c >> 6) & 0x3F)), s += char(0x80 | (c & 0x3F));
    }
  }
  return s;
}

struct Glyph {
  int x0 = 0, y0 = 0, w = 0, h = 0;  // bitmap box relative to the pen on the baseline
  std::vector<unsigned char> alpha;
};

class TrueTypeFont {
 public:
  static std::unique_ptr<TrueTypeFont> load(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return nullptr;
    std::ostringstream ss;
    ss << in.rdbuf();
    auto f = std::unique_ptr<TrueTypeFont>(new TrueTypeFont);
    f->bytes_ = ss.str();
    const auto* data = reinterpret_cast<const unsigned char*>(f->bytes_.data());
    if (f->bytes_.empty() || !stbtt_InitFont(&f->info_, data, stbtt_GetFontOffsetForIndex(data, 0))) return nullptr;
    return f;
  }

  double scale(double size_px) const { return stbtt_ScaleForPixelHeight(&info_, float(size_px)); }
  double ascent(double size_px) const {
    int asc, desc, gap;
    stbtt_GetFontVMetrics(&info_, &asc, &desc, &gap);
    return asc * scale(size_px);
  }
  double advance(char32_t c, char32_t next, double size_px) const {
    int adv, lsb;
    stbtt_GetCodepointHMetrics(&info_, int(c), &adv, &lsb);
    int kern = next ? stbtt_GetCodepointKernAdvance(&info_, int(c), int(next)) : 0;
    return (adv + kern) * scale(size_px);
  }
  const Glyph& glyph(char32_t c, double size_px) {
    std::lock_guard<std::mutex> lock(mutex_);  // renders may run on several threads (serve)
    auto key = std::make_pair(int(std::lround(size_px * 4)), c);
    auto it = cache_.find(key);
    if (it != cache_.end()) return it->second;
    Glyph g;
    float s = float(scale(size_px));
    int x1, y1;
    stbtt_GetCodepointBitmapBox(&info_, int(c), s, s, &g.x0, &g.y0, &x1, &y1);
    g.w = std::max(0, x1 - g.x0), g.h = std::max(0, y1 - g.y0);
    g.alpha.resize(size_t(g.w) * g.h);
    if (g.w > 0 && g.h > 0) stbtt_MakeCodepointBitmap(&info_, g.alpha.data(), g.w, g.h, g.w, s, s, int(c));
    return cache_.emplace(key, std::move(g)).first->second;
  }

 private:
  std::string bytes_;
  stbtt_fontinfo info_{};
  std::map<std::pair<int, char32_t>, Glyph> cache_;  // node-based: references stay valid
  std::mutex mutex_;
};

struct Fonts {
  std::unique_ptr<TrueTypeFont> regular, bold;
  Fonts() {
    const std::string dir = "/usr/share/fonts/truetype/dejavu/";
    const char* env = std::getenv("PCMDM_FONT");
    if (env && std::string(env) == "builtin") return;  // the stroke font, e.g. to test it
    if (env && *env) regular = TrueTypeFont::load(env);
    if (!regular) regular = TrueTypeFont::load(dir + "DejaVuSans.ttf");
    if (!(env && *env)) bold = TrueTypeFont::load(dir + "DejaVuSans-Bold.ttf");
  }
};

TrueTypeFont* font(bool bold) {
  static const Fonts fonts;  // loaded once, thread-safe
  return bold && fonts.bold ? fonts.bold.get() : fonts.regular.get();
}

// stb_easy_font draws a 12-unit-high line out of rectangles; we scale it to size_px.
constexpr double kEasyLine = 12.0;

std::string ascii_only(const std::string& s) {
  std::string out;
  for (char32_t c : decode_utf8(s)) out += (c >= 32 && c < 127) ? char(c) : '?';
  return out;
}

double easy_width(const std::string& s, double size_px) {
  std::string a = ascii_only(s);
  return stb_easy_font_width(a.data()) * size_px / kEasyLine;
}

double easy_draw(Image& img, double x, double y_top, const std::string& s, double size_px, const Color& color) {
  std::string a = ascii_only(s);
  std::vector<float> buf(a.size() * 4 * 4 * 20 + 64);  // at most ~20 quads a character
  int quads = stb_easy_font_print(0, 0, a.data(), nullptr, buf.data(), int(buf.size() * sizeof(float)));
  const double k = size_px / kEasyLine;
  const double dy = size_px * 0.1;  // centre the 10-unit glyph body in the line box
  int w = int(std::ceil(easy_width(s, size_px))) + 2, h = int(std::ceil(size_px)) + 2;
  std::vector<float> mask(size_t(w) * h, 0.f);
  for (int q = 0; q < quads; ++q) {
    const float* v = &buf[size_t(q) * 16];  // 4 vertices of (x, y, z, rgba) = 16 floats
    double qx0 = v[0] * k, qy0 = v[1] * k + dy, qx1 = v[8] * k, qy1 = v[9] * k + dy;
    for (int py = std::max(0, int(qy0)); py < std::min(h, int(std::ceil(qy1))); ++py)
      for (int px = std::max(0, int(qx0)); px < std::min(w, int(std::ceil(qx1))); ++px) {
        double ox = std::min(px + 1.0, qx1) - std::max(double(px), qx0);
        double oy = std::min(py + 1.0, qy1) - std::max(double(py), qy0);
        if (ox > 0 && oy > 0) mask[size_t(py) * w + px] += float(ox * oy);
      }
  }
  int ix = int(std::lround(x)), iy = int(std::lround(y_top));
  for (int py = 0; py < h; ++py)
    for (int px = 0; px < w; ++px) img.blend(ix + px, iy + py, color, std::min(1.f, mask[size_t(py) * w + px]));
  return easy_width(s, size_px);
}

}  // namespace

bool truetype_font_available() { return font(false) != nullptr; }

double line_height(double size_px) { return std::ceil(size_px * 1.25); }

double text_width(const std::string& utf8, double size_px, bool bold) {
  TrueTypeFont* f = font(bold);
  if (!f) return easy_width(utf8, size_px);
  auto cps = decode_utf8(utf8);
  double w = 0;
  for (size_t i = 0; i < cps.size(); ++i) w += f->advance(cps[i], i + 1 < cps.size() ? cps[i + 1] : 0, size_px);
  return w;
}

double draw_text(Image& img, double x, double y_top, const std::string& utf8, double size_px, const Color& color,
                 bool bold) {
  TrueTypeFont* f = font(bold);
  if (!f) return easy_draw(img, x, y_top, utf8, size_px, color);
  auto cps = decode_utf8(utf8);
  const double baseline = std::round(y_top + f->ascent(size_px) + (line_height(size_px) - size_px) / 2);
  double pen = x;
  for (size_t i = 0; i < cps.size(); ++i) {
    const Glyph& g = f->glyph(cps[i], size_px);
    int gx = int(std::lround(pen)) + g.x0, gy = int(baseline) + g.y0;
    for (int py = 0; py < g.h; ++py)
      for (int px = 0; px < g.w; ++px) img.blend(gx + px, gy + py, color, g.alpha[size_t(py) * g.w + px] / 255.f);
    pen += f->advance(cps[i], i + 1 < cps.size() ? cps[i + 1] : 0, size_px);
  }
  return pen - x;
}

std::string fit_text(const std::string& utf8, double size_px, double max_width, bool bold) {
  if (text_width(utf8, size_px, bold) <= max_width) return utf8;
  auto cps = decode_utf8(utf8);
  while (!cps.empty()) {
    cps.pop_back();
    while (!cps.empty() && cps.back() == U' ') cps.pop_back();
    std::string s = encode_utf8(cps) + "...";
    if (text_width(s, size_px, bold) <= max_width) return s;
  }
  return "";
}

std::vector<std::string> wrap_text(const std::string& utf8, double size_px, double max_width, int max_lines,
                                   bool bold) {
  std::vector<std::string> words, lines;
  std::istringstream ss(utf8);
  for (std::string w; ss >> w;) words.push_back(w);
  std::string line;
  size_t i = 0;
  for (; i < words.size() && int(lines.size()) < max_lines - 1; ++i) {
    std::string trial = line.empty() ? words[i] : line + " " + words[i];
    if (line.empty() || text_width(trial, size_px, bold) <= max_width) {
      line = trial;
    } else {
      lines.push_back(line);
      line = words[i];
    }
  }
  for (; i < words.size(); ++i) line += (line.empty() ? "" : " ") + words[i];
  if (!line.empty()) lines.push_back(fit_text(line, size_px, max_width, bold));
  for (auto& l : lines) l = fit_text(l, size_px, max_width, bold);
  return lines;
}

}  // namespace pcmdm::render
