// `llmbt map render`: the picture of a semantic map. The SVG is read back as XML and searched
// by the data-id / data-label-for attributes the picture gives every element it draws.
#include <tinyxml2.h>

#include <cstdint>
#include <cstdio>
#include <map>
#include <set>

#include "cli_fixture.hpp"
#include "llmbt/map/map_xml.hpp"

namespace {

namespace fs = std::filesystem;

// A desk, a table, a sofa and an open fridge with things directly on and in them: no slot and
// no size anywhere, so every extent is inferred.
const char* kSlotless = R"(<?xml version="1.0" encoding="UTF-8"?>
<semantic_map version="1" scene="flat" frame="world" unit="m">
  <robot id="robot" kind="mobile_manipulator" x="0.5" y="-0.8" z="0" at="study"/>
  <location id="study" name="study" kind="room" x="0" y="0" z="0"/>
  <location id="desk" name="desk" kind="furniture" parent="study" x="-1.2" y="1.1" z="0"/>
  <location id="table" name="table" kind="furniture" parent="study" x="0.8" y="0.9" z="0"/>
  <location id="sofa" name="sofa" kind="furniture" parent="study" x="-1" y="-1.2" z="0"/>
  <location id="fridge" name="fridge" kind="container" parent="study" x="1.6" y="-1.3" z="0" open="true"/>
  <object id="laptop" name="laptop" color="black" shape="box" x="-1.3" y="1.1" z="0.76" on="desk"/>
  <object id="mug" name="mug" color="chartreuse" shape="mug" x="-0.9" y="1.2" z="0.8" on="desk"/>
  <object id="apple" name="apple" color="red" shape="sphere" x="0.7" y="0.8" z="0.78" on="table"/>
  <object id="can" name="can" color="blue" shape="cylinder" x="0.95" y="1" z="0.77" on="table"/>
  <object id="milk" name="milk" color="white" shape="bottle" x="1.6" y="-1.3" z="0.5" on="fridge"/>
</semantic_map>
)";

// One slot of the map's own and one the world generated when it set the cup down.
const char* kGenerated = R"(<?xml version="1.0" encoding="UTF-8"?>
<semantic_map version="1" scene="spots" frame="world" unit="m">
  <robot id="robot" kind="fixed_manipulator" x="0" y="0" z="0"/>
  <location id="table" name="table" kind="furniture" x="0.5" y="0" z="0" size_x="0.6" size_y="0.6" size_z="0.7"/>
  <location id="spot_a" name="spot a" kind="slot" parent="table" x="0.4" y="0.1" z="0.7" size_x="0.1" size_y="0.1" size_z="0.1"/>
  <location id="spot_b" name="spot b" kind="slot" parent="table" x="0.6" y="-0.1" z="0.7" size_x="0.1" size_y="0.1" size_z="0.1" generated="true"/>
  <object id="cup" name="cup" color="green" shape="cylinder" x="0.6" y="-0.1" z="0.73" size_x="0.05" size_y="0.05" size_z="0.06" on="spot_b"/>
</semantic_map>
)";

// The elements of a picture that carry data-id, and the text of every label.
struct Picture {
  tinyxml2::XMLDocument doc;
  std::multimap<std::string, const tinyxml2::XMLElement*> drawn;  // by data-id
  std::map<std::string, std::string> labels;                      // data-label-for -> text
  std::set<std::string> notes;                                    // data-note-for
  double width = 0, height = 0;
};

std::string text_of(const tinyxml2::XMLElement* e) {
  std::string out;
  if (e->GetText()) out += e->GetText();
  for (const auto* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) out += text_of(c);
  return out;
}

void collect(const tinyxml2::XMLElement* e, Picture& p) {
  if (const char* id = e->Attribute("data-id")) p.drawn.emplace(id, e);
  if (const char* id = e->Attribute("data-label-for")) p.labels[id] = text_of(e);
  if (const char* id = e->Attribute("data-note-for")) p.notes.insert(id);
  for (const auto* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) collect(c, p);
}

// The picture parsed; a test failure when it is no XML.
void read_picture(const std::string& svg, Picture& p) {
  ASSERT_EQ(p.doc.Parse(svg.c_str(), svg.size()), tinyxml2::XML_SUCCESS) << svg.substr(0, 300);
  const tinyxml2::XMLElement* root = p.doc.RootElement();
  ASSERT_STREQ(root->Name(), "svg");
  p.width = root->DoubleAttribute("width");
  p.height = root->DoubleAttribute("height");
  collect(root, p);
}

// The first shape of the element drawn for `id` in `view` ("top", "detail", "side").
const tinyxml2::XMLElement* shape_of(const Picture& p, const std::string& id,
                                     const std::string& view) {
  const auto [from, to] = p.drawn.equal_range(id);
  for (auto it = from; it != to; ++it) {
    const char* drawn_in = it->second->Attribute("data-view");
    if (!drawn_in || view != drawn_in) continue;
    for (const auto* c = it->second->FirstChildElement(); c; c = c->NextSiblingElement())
      if (std::string(c->Name()) != "title") return c;
  }
  return nullptr;
}

// A label line's box, from its tspan: the width at 0.45 em a character, less than any id
// takes, so that an overlap found is a real one.
struct LineBox {
  std::string id;
  double x0, y0, x1, y1;
};

void label_lines(const tinyxml2::XMLElement* e, double dx, double dy, std::vector<LineBox>& out) {
  double x = 0, y = 0;
  if (const char* t = e->Attribute("transform");
      t && std::sscanf(t, "translate(%lf %lf)", &x, &y) == 2)
    dx += x, dy += y;
  if (const char* id = e->Attribute("data-label-for")) {
    const double size = e->DoubleAttribute("font-size");
    for (const auto* t = e->FirstChildElement("tspan"); t; t = t->NextSiblingElement("tspan")) {
      const double left = dx + t->DoubleAttribute("x"), base = dy + t->DoubleAttribute("y");
      const double width = 0.45 * size * static_cast<double>(std::string(t->GetText()).size());
      out.push_back({id, left, base - 0.7 * size, left + width, base + 0.2 * size});
    }
  }
  for (const auto* c = e->FirstChildElement(); c; c = c->NextSiblingElement())
    label_lines(c, dx, dy, out);
}

class MapRender : public llmbt_test::CliTest {
 protected:
  // Renders `map` to an SVG file and reads it back.
  void render(const std::string& map, Picture& p) {
    const fs::path out = dir_ / "plan.svg";
    const auto r = run("map render " + map + " -o " + out.string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    read_picture(llmbt_test::slurp(out), p);
  }

  // Every location, object and the robot is drawn and labelled somewhere.
  static void expect_everything_labelled(const std::string& map_path, const Picture& p) {
    const llmbt::map::SemanticMap m = llmbt::map::read_map_file(map_path);
    std::vector<std::string> ids{m.robot.id};
    for (const auto& l : m.locations) ids.push_back(l.id);
    for (const auto& o : m.objects) ids.push_back(o.id);
    for (const std::string& id : ids) {
      EXPECT_TRUE(p.drawn.count(id)) << id << " is not drawn";
      EXPECT_TRUE(p.labels.count(id)) << id << " has no label";
    }
    for (const auto& o : m.objects) {
      std::string text = p.labels.count(o.id) ? p.labels.at(o.id) : "";
      EXPECT_NE(text.find(o.id.substr(0, 4)), std::string::npos) << o.id << ": " << text;
    }
  }
};

TEST_F(MapRender, TheShippedScenesAreValidSvgWithEveryIdLabelled) {
  for (const char* scene : {"cargo_sorting", "household_service"}) {
    SCOPED_TRACE(scene);
    const std::string path = data("scenes/" + std::string(scene) + ".xml");
    Picture p;
    render(path, p);
    expect_everything_labelled(path, p);
    EXPECT_EQ(p.width, 1000);
    EXPECT_GT(p.height, 400);
  }
}

TEST_F(MapRender, NoLabelCoversAnother) {
  for (const std::string& map :
       {data("scenes/cargo_sorting.xml"), data("scenes/household_service.xml"),
        file("flat.xml", kSlotless)}) {
    SCOPED_TRACE(map);
    Picture p;
    render(map, p);
    std::vector<LineBox> lines;
    label_lines(p.doc.RootElement(), 0, 0, lines);
    EXPECT_GT(lines.size(), 10u);
    for (std::size_t i = 0; i < lines.size(); ++i)
      for (std::size_t j = i + 1; j < lines.size(); ++j) {
        const LineBox &a = lines[i], &b = lines[j];
        const bool apart = a.x1 <= b.x0 || b.x1 <= a.x0 || a.y1 <= b.y0 || b.y1 <= a.y0;
        EXPECT_TRUE(a.id == b.id || apart) << a.id << " and " << b.id;
      }
  }
}

TEST_F(MapRender, AShelfIsSeenFromTheSideAndTheSceneNameIsTheTitle) {
  Picture p;
  render(data("scenes/cargo_sorting.xml"), p);
  EXPECT_NE(shape_of(p, "layer_2", "side"), nullptr);
  EXPECT_NE(shape_of(p, "object_4", "side"), nullptr);      // on layer 1
  EXPECT_NE(shape_of(p, "position_1", "detail"), nullptr);  // the table, from above
  const std::string svg = llmbt_test::slurp(dir_ / "plan.svg");
  EXPECT_NE(svg.find(">cargo_sorting</text>"), std::string::npos);
}

TEST_F(MapRender, InferredExtentsAreDashedAndListed) {
  Picture p;
  render(data("scenes/household_service.xml"), p);  // its shelf layers have no size
  for (const char* layer : {"layer_1", "layer_2", "layer_3"}) {
    const auto* shape = shape_of(p, layer, "top");
    ASSERT_NE(shape, nullptr) << layer;
    EXPECT_STREQ(shape->Attribute("stroke-dasharray"), "6 3") << layer;
    EXPECT_TRUE(p.notes.count(layer)) << layer;
  }
  const auto* table = shape_of(p, "table", "top");
  ASSERT_NE(table, nullptr);
  EXPECT_EQ(table->Attribute("stroke-dasharray"), nullptr);
  EXPECT_FALSE(p.notes.count("table"));
}

TEST_F(MapRender, AMapWithoutSlotsOrSizesRenders) {
  const std::string path = file("flat.xml", kSlotless);
  Picture p;
  render(path, p);
  expect_everything_labelled(path, p);
  for (const char* id : {"study", "desk", "table", "sofa", "fridge"}) {
    const auto* shape = shape_of(p, id, "top");
    ASSERT_NE(shape, nullptr) << id;
    EXPECT_NE(shape->Attribute("stroke-dasharray"), nullptr) << id;
    EXPECT_TRUE(p.notes.count(id)) << id;
  }
  EXPECT_NE(p.labels.at("fridge").find("(open)"), std::string::npos);
}

TEST_F(MapRender, ObjectsHaveTheirColourAndShape) {
  Picture p;
  render(file("flat.xml", kSlotless), p);
  EXPECT_STREQ(shape_of(p, "apple", "top")->Attribute("fill"), "#d62728");         // red
  EXPECT_STREQ(shape_of(p, "mug", "top")->Attribute("fill"), "#8c8c8c");           // unknown: grey
  EXPECT_STREQ(shape_of(p, "laptop", "top")->Name(), "rect");                      // a box
  EXPECT_STREQ(shape_of(p, "can", "top")->Name(), "ellipse");                      // a cylinder
  EXPECT_STREQ(shape_of(p, "apple", "top")->Name(), "ellipse");                    // a ball...
  EXPECT_NE(shape_of(p, "apple", "top")->NextSiblingElement("ellipse"), nullptr);  // ...lit
  EXPECT_STREQ(shape_of(p, "robot", "top")->Name(), "ellipse");                    // a mobile base
}

TEST_F(MapRender, GeneratedSlotsAreDottedAndTheMapsOwnAreNot) {
  Picture p;
  render(file("spots.xml", kGenerated), p);
  const auto* own = shape_of(p, "spot_a", "detail");
  const auto* made = shape_of(p, "spot_b", "detail");
  ASSERT_NE(own, nullptr);
  ASSERT_NE(made, nullptr);
  EXPECT_EQ(own->Attribute("stroke-dasharray"), nullptr);
  EXPECT_STREQ(made->Attribute("stroke-dasharray"), "1.5 2.5");
  EXPECT_STRNE(made->Attribute("stroke"), own->Attribute("stroke"));
  EXPECT_TRUE(p.labels.count("spot_b"));
}

TEST_F(MapRender, WithoutOutputTheSvgGoesToStdout) {
  const auto r = run("map render " + data("scenes/cargo_sorting.xml"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  Picture p;
  read_picture(r.out, p);
  EXPECT_TRUE(p.labels.count("object_1"));
  EXPECT_EQ(r.err, "");
}

TEST_F(MapRender, APngHasTheSignatureAndTheRequestedSize) {
  const fs::path svg = dir_ / "plan.svg", png = dir_ / "plan.png";
  ASSERT_EQ(
      run("map render " + data("scenes/household_service.xml") + " -o " + svg.string()).exit_code,
      0);
  const auto r = run("map render " + data("scenes/household_service.xml") + " -o " + png.string() +
                     " --width 640");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  Picture p;
  read_picture(llmbt_test::slurp(svg), p);
  const std::string image = llmbt_test::slurp(png);
  ASSERT_GT(image.size(), 24u);
  EXPECT_EQ(image.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  auto be32 = [&](std::size_t at) {
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(image[at + i]);
    return v;
  };
  EXPECT_EQ(be32(16), 640u);  // IHDR width and height
  EXPECT_NEAR(static_cast<double>(be32(20)), 640 * p.height / p.width, 1.0);
  EXPECT_GT(image.size(), 20000u);  // something is drawn
}

TEST_F(MapRender, AnUnknownExtensionIsOneLineAndExitTwo) {
  const fs::path out = dir_ / "plan.jpg";
  const auto r = run("map render " + data("scenes/cargo_sorting.xml") + " -o " + out.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find("plan.jpg"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(".svg or .png"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(MapRender, ABadMapIsOneLineAndExitTwo) {
  const auto r = run("map render " + file("bad.xml", "<semantic_map version=\"1\">") + " -o " +
                     (dir_ / "plan.svg").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "plan.svg"));
}

}  // namespace
