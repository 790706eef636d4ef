// `llmbt map check FILE` and `llmbt map render FILE [-o OUT.svg|.png] [--width PX]`.
#include <filesystem>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "llmbt/error.hpp"
#include "llmbt/map/extents.hpp"
#include "llmbt/map/map_xml.hpp"
#include "llmbt/render/map_picture.hpp"

namespace llmbt::app {
namespace {

struct RenderArgs {
  std::string path, out;
  int width = 1000;
};

// No -o: the SVG on stdout. The output's extension says the format, checked before any work.
void render(const RenderArgs& args) {
  const std::string ext = std::filesystem::path(args.out).extension().string();
  if (!args.out.empty() && ext != ".svg" && ext != ".png")
    throw InputError(args.out, 0,
                     (ext.empty() ? "no format extension" : "unknown output format '" + ext + "'") +
                         " (use .svg or .png)");
  if (args.width < 100 || args.width > 10000)
    throw InputError("--width", 0, "expected 100 to 10000 pixels");
  const map::SemanticMap m = map::read_map_file(args.path);
  const std::string title = m.scene.empty() ? std::filesystem::path(args.path).stem().string() : "";
  const std::string svg = render::map_svg(m, resources().extent_rules(), title);
  if (args.out.empty()) {
    std::cout << svg;
    return;
  }
  std::string content = svg;
  if (ext == ".png") {
    try {
      content = render::svg_to_png(svg, args.width);
    } catch (const std::exception& e) {  // too tall a bitmap, or librsvg refusing to draw it
      throw InputError(args.path, 0, std::string("cannot draw the map as a PNG: ") + e.what());
    }
  }
  write_file_atomically(args.out, content);
  std::cout << "wrote " << args.out << " (" << m.locations.size() << " locations, "
            << m.objects.size() << " objects)\n";
}

}  // namespace

void add_map_commands(CLI::App& app) {
  CLI::App* map = app.add_subcommand("map", "Semantic maps (schema v1 XML)");
  map->require_subcommand(1);
  auto* check_cmd = map->add_subcommand(
      "check", "Validate a semantic map, summarise it and say what extents are inferred");
  auto path = std::make_shared<std::string>();
  check_cmd->add_option("FILE", *path, "semantic map XML file")->required();
  check_cmd->callback([path] {
    map::SemanticMap m = map::read_map_file(*path);
    std::cout << *path << ": valid semantic map v1\n" << map::summarize(m);
    // Notes, not errors: what a world or camera will assume where the map says nothing.
    for (const map::Inference& i : map::complete_extents(m, resources().extent_rules()))
      std::cout << "note: " << i.text << "\n";
  });

  auto args = std::make_shared<RenderArgs>();
  auto* render_cmd = map->add_subcommand(
      "render", "Draw a map from above, with shelves from the side (no -o: SVG on stdout)");
  render_cmd->add_option("FILE", args->path, "semantic map XML file")->required();
  render_cmd->add_option("-o,--output", args->out, "OUT.svg | OUT.png");
  render_cmd->add_option("--width", args->width, "width of a PNG in pixels")->capture_default_str();
  render_cmd->callback([args] { render(*args); });
}

}  // namespace llmbt::app
