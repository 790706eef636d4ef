// The only file that talks to Graphviz's C library.
#include <graphviz/gvc.h>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "llmbt/render/graphviz.hpp"

namespace llmbt::render {
std::string render_graphviz(const std::string& dot, const std::string& format) {
  if (format != "svg" && format != "png")
    throw std::invalid_argument("Graphviz output must be svg or png, not " + format);

  // One context for the whole process, never freed: Graphviz 2.42's pango plugin keeps a
  // pointer to the last font name, which lives in the context's font table, and reads it at
  // the next layout. Freeing the context per call made that a use-after-free.
  static GVC_t* const context = gvContext();
  if (!context) throw std::runtime_error("Graphviz: cannot create a context");
  agseterr(AGMAX);  // report through return codes, not on stderr
  std::unique_ptr<Agraph_t, decltype(&agclose)> graph(agmemread(dot.c_str()), &agclose);
  if (!graph) throw std::runtime_error("Graphviz: cannot read the DOT text");
  if (gvLayout(context, graph.get(), "dot") != 0)
    throw std::runtime_error("Graphviz: layout failed");

  // cairo's bitmaps are at most 32767 pixels a side (Graphviz lays out at 72 points an inch
  // and draws PNGs at 96 dots an inch); past it Graphviz shrinks the picture to nothing and
  // says so on stderr.
  const boxf box = GD_bb(graph.get());
  const double wide = (box.UR.x - box.LL.x) * 96 / 72, high = (box.UR.y - box.LL.y) * 96 / 72;
  if (format == "png" && (wide > 32767 || high > 32767)) {
    gvFreeLayout(context, graph.get());
    throw std::runtime_error("the picture would be " + std::to_string(std::lround(wide)) + " x " +
                             std::to_string(std::lround(high)) + " pixels, more than a PNG holds");
  }
  char* data = nullptr;
  unsigned int length = 0;
  const int rc = gvRenderData(context, graph.get(), format.c_str(), &data, &length);
  std::string out = rc == 0 && data ? std::string(data, length) : std::string();
  gvFreeRenderData(data);
  gvFreeLayout(context, graph.get());
  if (rc != 0 || out.empty())
    throw std::runtime_error("Graphviz: cannot render " + format +
                             (format == "png" ? " (too large a picture, or no cairo plugin)" : ""));
  return out;
}

}  // namespace llmbt::render
