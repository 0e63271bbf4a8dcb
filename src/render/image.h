#pragma once
// An RGB canvas and the 2D primitives the renderer needs: anti-aliased thick lines and filled
// discs (coverage from the exact distance to the shape, so edges are smooth without
// supersampling), rectangles, gradients and pasting one image into another.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace pcmdm::render {

struct Color {
  float r = 0, g = 0, b = 0;  // sRGB, 0..255
};
Color mix(const Color& a, const Color& b, float t);  // a + (b - a) t
Color hex_color(uint32_t rgb);                       // 0xRRGGBB

struct Vec2 {
  double x = 0, y = 0;
};

struct Image {
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;  // row-major, 3 bytes per pixel

  Image() = default;
  Image(int w, int h, const Color& fill = {255, 255, 255});
  bool contains(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }
  const uint8_t* pixel(int x, int y) const { return &rgb[(size_t(y) * width + x) * 3]; }
  uint8_t* pixel(int x, int y) { return &rgb[(size_t(y) * width + x) * 3]; }
  Color color_at(int x, int y) const;
  void set(int x, int y, const Color& c);
  void blend(int x, int y, const Color& c, float alpha);  // alpha in [0, 1]
};

void fill_rect(Image& img, int x0, int y0, int x1, int y1, const Color& c, float alpha = 1.f);
void vertical_gradient(Image& img, const Color& top, const Color& bottom);
// A line of `width` pixels with round caps between two points (pixel centres at +0.5).
void draw_line(Image& img, Vec2 a, Vec2 b, double width, const Color& c, float alpha = 1.f);
void draw_disc(Image& img, Vec2 centre, double radius, const Color& c, float alpha = 1.f);
void draw_polyline(Image& img, const std::vector<Vec2>& pts, double width, const Color& c, float alpha = 1.f);
void paste(Image& dst, const Image& src, int x, int y);

}  // namespace pcmdm::render
