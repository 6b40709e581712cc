#include "mrta/render/renderer.hpp"

#include "frame_band.hpp"
#include "map_layer.hpp"
#include "offscreen_context.hpp"
#include "scene_painter.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace mrta::render {

namespace {

constexpr std::array<Rgb, 8> kPalette = {{
    {220, 40, 40},   // red
    {40, 90, 220},   // blue
    {245, 140, 20},  // orange
    {140, 70, 180},  // purple
    {0, 150, 150},   // teal
    {140, 90, 50},   // brown
    {210, 50, 170},  // magenta
    {130, 130, 20},  // olive
}};

}  // namespace

Rgb agent_colour(int index) {
  const int n = int(kPalette.size());
  return kPalette[std::size_t(((index % n) + n) % n)];
}

struct Renderer::Impl {
  Impl(int map_w, int map_h, const RenderStyle& s)
      : map_width(map_w),
        map_height(map_h),
        style(s),
        scene(scene_style_for(map_w, map_h)),
        band(layout_band(map_w * s.scale, map_h * s.scale, s.step_counter, s.legend)),
        context(map_w * s.scale, map_h * s.scale + band.height(), s.supersample) {}

  int map_width;
  int map_height;
  RenderStyle style;
  SceneStyle scene;
  BandLayout band;
  OffscreenContext context;
  MapLayer map_layer;
};

std::string frame_size_problem(int map_width, int map_height, const RenderStyle& style) {
  const std::int64_t w = std::int64_t(map_width) * style.scale;
  const std::int64_t h = std::int64_t(map_height) * style.scale +
                         layout_band(int(std::min<std::int64_t>(w, INT32_MAX)),
                                     int(std::min<std::int64_t>(std::int64_t(map_height) * style.scale, INT32_MAX)),
                                     style.step_counter, style.legend)
                             .height();
  const std::int64_t ss = style.supersample;
  if (w * ss * h * ss <= kMaxDrawnPixels) return {};
  return "the frame would be " + std::to_string(w) + " x " + std::to_string(h) + " px, drawn " +
         std::to_string(w * ss) + " x " + std::to_string(h * ss) + " at supersample " + std::to_string(ss) +
         ": more than the " + std::to_string(kMaxDrawnPixels) + " drawn px the renderer can draw";
}

Renderer::Renderer(int map_width, int map_height, const RenderStyle& style) {
  if (map_width <= 0 || map_height <= 0 || style.scale <= 0 ||
      (style.supersample != 1 && style.supersample != 2 && style.supersample != 4)) {
    throw std::runtime_error("Renderer: bad map size " + std::to_string(map_width) + "x" + std::to_string(map_height) +
                             ", scale " + std::to_string(style.scale) + " or supersample " +
                             std::to_string(style.supersample));
  }
  if (const std::string problem = frame_size_problem(map_width, map_height, style); !problem.empty())
    throw std::runtime_error("Renderer: " + problem);
  impl_ = std::make_unique<Impl>(map_width, map_height, style);
}

Renderer::~Renderer() = default;

int Renderer::width() const { return impl_->context.width(); }

int Renderer::height() const { return impl_->context.height(); }

Image Renderer::draw(const WorldSnapshot& snapshot) {
  Impl& r = *impl_;
  if (snapshot.map != nullptr && (snapshot.map->width() != r.map_width || snapshot.map->height() != r.map_height)) {
    throw std::runtime_error("Renderer: snapshot map is " + std::to_string(snapshot.map->width()) + "x" +
                             std::to_string(snapshot.map->height()) + ", renderer was made for " +
                             std::to_string(r.map_width) + "x" + std::to_string(r.map_height));
  }
  r.context.make_current();
  const int ss = r.context.supersample();
  const int w = r.context.width() * ss;  // drawing size
  const int h = r.context.height() * ss;
  const double ppu = r.style.scale * ss;
  const int band = r.band.height() * ss;
  begin_frame(w, h, r.map_width, r.map_height, r.scene);
  if (band > 0) {
    set_pixel_projection(w, h);
    draw_band_backdrop(r.band, ss, r.context.width(), r.scene);
    use_map_area(w, h - band, r.map_width, r.map_height);
  }
  if (snapshot.map != nullptr) r.map_layer.draw(*snapshot.map, r.scene.obstacle);
  draw_tasks(snapshot.completed_tasks, true, r.scene, ppu);
  draw_expired_tasks(snapshot.expired_tasks, r.scene, ppu);
  draw_paths(snapshot.agents, r.scene, ppu);
  draw_changed_cells(snapshot.changed, r.scene);  // over the paths: a path into new rock shows it
  draw_tasks(snapshot.open_tasks, false, r.scene, ppu);
  draw_agents(snapshot.agents, r.scene, ppu);
  if (band > 0) {
    set_pixel_projection(w, h);
    draw_band(r.band, ss, "t = " + std::to_string(snapshot.time), r.scene);
  }
  return r.context.read_image();
}

int Renderer::map_uploads() const { return impl_->map_layer.uploads(); }

}  // namespace mrta::render
