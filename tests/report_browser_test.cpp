// The HTML reports in headless Chromium (Debian's `chromium`, installed by setup.sh): they load
// with no console message, their layout fits the window (no horizontal overflow, every picture
// laid out with a height, the scene before and after side by side), and a screenshot of the
// expected size comes out.
#include <sys/wait.h>

#include <algorithm>
#include <cstdint>
#include <nlohmann/json.hpp>

#include "cli_fixture.hpp"

namespace {

namespace fs = std::filesystem;

class ReportBrowser : public llmbt_test::CliTest {
 protected:
  // Chromium's stdout and stderr for `flags` on `page`; fresh profile, no network, as the
  // machine notes advise.
  llmbt_test::Outcome chromium(const std::string& flags, const fs::path& page) {
    const std::string profile = (dir_ / ("profile" + std::to_string(++runs_))).string();
    const std::string out = (dir_ / "chromium.out").string(),
                      err = (dir_ / "chromium.err").string();
    const std::string command =
        "timeout 120 chromium --headless --no-sandbox --disable-gpu --disable-quic "
        "--no-first-run --disable-background-networking --disable-component-update "
        "--disable-sync --user-data-dir=" +
        profile + " " + flags + " file://" + page.string() + " >" + out + " 2>" + err;
    const int status = std::system(command.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, llmbt_test::slurp(out),
            llmbt_test::slurp(err)};
  }

  // Loads `page` with a measuring script added and returns what it measured.
  nlohmann::json layout(const fs::path& page) {
    std::string html = llmbt_test::slurp(page);
    const std::string probe = R"(<script>
window.addEventListener('load', () => {
  document.querySelectorAll('details').forEach(d => d.open = true);  // every run unfolded
  const m = document.createElement('pre');
  const svgs = [...document.querySelectorAll('svg')];
  const box = e => e.getBoundingClientRect();
  const pairs = [...document.querySelectorAll('.scenes')].map(p => p.querySelectorAll('svg'));
  m.textContent = 'LAYOUT ' + JSON.stringify({
    scroll_width: document.documentElement.scrollWidth, window_width: window.innerWidth,
    tables: document.querySelectorAll('table').length, pictures: svgs.length,
    flat_pictures: svgs.filter(s => box(s).height < 10).length,
    scenes: pairs.length,
    scenes_side_by_side: pairs.filter(p => p.length == 2 && box(p[0]).right <= box(p[1]).left &&
                                           Math.abs(box(p[0]).top - box(p[1]).top) < 2).length,
    narrow_scenes: pairs.filter(p => [...p].some(s => box(s).width < 400)).length});
  document.body.appendChild(m);
});
</script></body>)";
    html.replace(html.rfind("</body>"), 7, probe);
    const fs::path probed = dir_ / ("probed_" + page.filename().string());
    std::ofstream(probed) << html;
    const auto r =
        chromium("--window-size=1200,1600 --virtual-time-budget=3000 --dump-dom", probed);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    // The measured line, not the script's own text (which has "LAYOUT ' + ...").
    const std::size_t at = r.out.find("LAYOUT {");
    const std::size_t end = at == std::string::npos ? at : r.out.find('}', at);
    if (end == std::string::npos) {
      ADD_FAILURE() << "no layout measured: " << r.out.substr(0, 300);
      return {};
    }
    return nlohmann::json::parse(r.out.substr(at + 7, end - at - 6));
  }

  // `shows`: text the rendered page must hold; `scenes`: before/after pairs of map pictures.
  void check(const fs::path& page, const std::string& shows, int tables, int pictures, int scenes) {
    ASSERT_EQ(std::system("command -v chromium >/dev/null"), 0)
        << "chromium is not installed: run ./setup.sh";
    const auto console = chromium("--enable-logging=stderr --v=0 --dump-dom", page);
    EXPECT_EQ(console.exit_code, 0) << console.err;
    EXPECT_NE(console.out.find(shows), std::string::npos) << shows;
    EXPECT_EQ(console.err.find("CONSOLE"), std::string::npos) << console.err;

    const nlohmann::json l = layout(page);
    ASSERT_FALSE(l.is_null());
    EXPECT_LE(l["scroll_width"].get<int>(), l["window_width"].get<int>()) << l.dump();
    EXPECT_GE(l["tables"].get<int>(), tables) << l.dump();
    EXPECT_GE(l["pictures"].get<int>(), pictures) << l.dump();
    EXPECT_EQ(l["flat_pictures"], 0) << l.dump();
    EXPECT_GE(l["scenes"].get<int>(), scenes) << l.dump();
    EXPECT_EQ(l["scenes_side_by_side"], l["scenes"]) << l.dump();  // in a 1200 px window
    EXPECT_EQ(l["narrow_scenes"], 0) << l.dump();

    const fs::path png = dir_ / (page.stem().string() + ".png");
    const auto shot = chromium("--window-size=1200,1600 --screenshot=" + png.string(), page);
    EXPECT_EQ(shot.exit_code, 0) << shot.err;
    const std::string image = llmbt_test::slurp(png);
    ASSERT_GT(image.size(), 24u);
    auto be32 = [&](std::size_t at) {
      std::uint32_t v = 0;
      for (int i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(image[at + i]);
      return v;
    };
    EXPECT_EQ(image.substr(1, 3), "PNG");
    EXPECT_EQ(be32(16), 1200u);  // IHDR width and height
    EXPECT_EQ(be32(20), 1600u);
    EXPECT_GT(image.size(), 20000u);  // not a blank page
  }

  int runs_ = 0;
};

TEST_F(ReportBrowser, TheBenchReportRendersCleanly) {
  const fs::path page = dir_ / "bench.html";
  ASSERT_EQ(run("bench --suite all --llm offline --report " + page.string()).exit_code, 0);
  // Both tables, both charts, and the scene before and after at least one run of each scene.
  check(page, "Table III", 2, 2, 2);
}

TEST_F(ReportBrowser, TheRunReportRendersCleanly) {
  const fs::path page = dir_ / "run.html";
  ASSERT_EQ(run("run --scene cargo_sorting --goals \"On(object_1, position_12)\" --disturb "
                "obstacle_on:position_12@start:Place --report " +
                page.string())
                .exit_code,
            0);
  // The first tree, the updates, the last, and the scene before and after.
  check(page, "success: all 1 goal holds", 0, 5, 1);
}

}  // namespace
