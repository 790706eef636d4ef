#pragma once
// Where the labels of a map picture go (map_picture.cpp): each label is tried at a few places
// near what it names and takes the first that covers no other label and no drawn object. Text
// is measured by estimate, not with a font, so that the SVG is the same on every machine.

#include <string>
#include <vector>

namespace llmbt::render::picture {

// A rectangle in picture coordinates (pixels, y down).
struct Box {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  double width() const { return x1 - x0; }
  double height() const { return y1 - y0; }
  double cx() const { return (x0 + x1) / 2; }
  double cy() const { return (y0 + y1) / 2; }
};

Box grow(const Box& b, double by);
double overlap(const Box& a, const Box& b);   // the area both cover
double distance(const Box& a, const Box& b);  // 0 when they touch or overlap

// The width of `text` in DejaVu Sans (the font the PNG is drawn with) of `size` px, from the
// font's advances rounded up a little: the estimate errs towards room.
double text_width(const std::string& text, double size);
// `id` broken after its underscores into lines of at most `width` px ("work_", "bench_", "12");
// a part wider than that stays whole.
std::vector<std::string> wrap_id(const std::string& id, double width, double size);
// `text` broken at spaces into lines of at most `width` px.
std::vector<std::string> wrap_words(const std::string& text, double width, double size);

// A label: its lines, font size and, once placed, its box.
struct Label {
  std::string for_id;
  std::vector<std::string> lines;
  double size = 10;
  std::string color = "#222";
  bool bold = false;
  Box box;
  bool leader = false;  // placed away from what it names: a line joins them
  Box anchor;           // what it names
  double width() const;
  double height() const { return size * 1.2 * static_cast<double>(lines.size()); }
};

// Candidate boxes for a label of w x h beside `anchor`: below, above, right, left, then the
// corners, each at the gaps given, nearest first.
std::vector<Box> beside(const Box& anchor, double w, double h, const std::vector<double>& gaps);
// The label's box at the top of `area`, centred, `inset` px down.
Box inside_top(const Box& area, double w, double h, double inset);
// ... at the top left of `area`.
Box inside_top_left(const Box& area, double w, double h, double inset);
// Candidate boxes in a column beside `area` (right or left of it), from the anchor's height
// outwards: callouts, for what is too small to carry its label.
std::vector<Box> column(const Box& anchor, const Box& area, double w, double h, bool right);

class LabelPlacer {
 public:
  explicit LabelPlacer(Box bounds) : bounds_(bounds) {}
  // Something drawn that labels should not cover.
  void block(const Box& b) { things_.push_back(b); }
  // Places `label` at the first candidate inside the bounds that covers no other label and
  // nothing blocked, else at the one that covers least. The first `own` candidates are places
  // that show by themselves what the label names (inside it, level with it): there the label
  // may cover a fifth of its area of something blocked, its halo keeps it readable. Elsewhere,
  // a label apart from its anchor gets a leader.
  void place(Label& label, const std::vector<Box>& candidates, std::size_t own = 0);

 private:
  struct Cost {
    double outside = 0, labels = 0, things = 0;
  };
  Cost cost(const Box& b) const;
  Box bounds_;
  std::vector<Box> labels_, things_;
};

}  // namespace llmbt::render::picture
