// Hard to break (issue 15): a server that echoes the key or misbehaves, and inputs generated to
// be as bad as a tester's mutations (a tree file without a root, a cloud header that lies, 5,000
// lines of empty steps, a huge id): each ends in one line within its bound, and the key is in
// nothing llmbt writes.
#include <algorithm>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_fixture.hpp"
#include "mock_llm_server.hpp"

namespace {

using llmbt_test::MockLlmServer;
namespace fs = std::filesystem;

constexpr const char* kKey = "sk-hostile-0123456789abcdefSECRET";

class HostileServer : public llmbt_test::CliTest {
 protected:
  void SetUp() override {
    CliTest::SetUp();
    llmbt_test::clear_llm_environment();
  }
  // The server's URL with credentials in it, as a user might set LLMBT_LLM_URL.
  void use(const MockLlmServer& server) {
    std::string url = server.url();
    url.insert(url.find("://") + 3, "robot:pw-SECRET@");
    setenv("LLMBT_LLM_URL", url.c_str(), 1);
    setenv("LLMBT_LLM_MODEL", "mock", 1);
    setenv("OPENAI_API_KEY", kKey, 1);
  }
  // Everything the run wrote: its output, its error stream and every file in the test's folder.
  std::string everything(const llmbt_test::Outcome& r) {
    std::string all = r.out + r.err;
    for (const auto& entry : fs::recursive_directory_iterator(dir_))
      if (entry.is_regular_file()) all += llmbt_test::slurp(entry.path());
    return all;
  }
  std::string task(const std::string& extra = "") {
    return "run --scene cargo_sorting --request \"put the red block on layer 2\" --out " +
           (dir_ / "out").string() + " --record " + (dir_ / "chat.jsonl").string() + " --report " +
           (dir_ / "report.html").string() + extra;
  }
};

std::string authorization(const httplib::Request& req) {
  return req.has_header("Authorization") ? req.get_header_value("Authorization") : "";
}

// Neither the key nor any 10 characters of it, nor the URL's password.
void expect_no_secret(const std::string& text) {
  EXPECT_EQ(text.find("SECRET"), std::string::npos);
  const std::string key = kKey;
  for (std::size_t i = 0; i + 10 <= key.size(); ++i)
    ASSERT_EQ(text.find(key.substr(i, 10)), std::string::npos) << key.substr(i, 10);
}

TEST_F(HostileServer, AnEchoedKeyIsInNothingLlmbtWrites) {
  MockLlmServer server([](const httplib::Request& req, httplib::Response& res) {
    const std::string auth = authorization(req);
    res.set_content(MockLlmServer::completion("1. Pick up the red block. (" + auth +
                                              ")\n2. Place it on layer 2. key=" + auth.substr(7)),
                    "application/json");
  });
  use(server);
  const auto r = run(task());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("***@127.0.0.1"), std::string::npos) << r.err;  // the URL, shown blanked
  ASSERT_TRUE(fs::exists(dir_ / "out" / "reasoning.json"));
  ASSERT_TRUE(fs::exists(dir_ / "chat.jsonl"));
  ASSERT_TRUE(fs::exists(dir_ / "report.html"));
  expect_no_secret(everything(r));
}

TEST_F(HostileServer, AKeyInTheUrlItselfIsNeverPrinted) {
  MockLlmServer server([](const httplib::Request&, httplib::Response& res) {
    res.status = 404;
    res.set_content("{}", "application/json");
  });
  use(server);
  // Found by a tester's campaign: the key in the URL's path (and a fragment) was printed.
  const std::string url = server.url() + "/" + kKey + "#" + kKey;
  setenv("LLMBT_LLM_URL", url.c_str(), 1);
  const auto r = run(task());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  expect_no_secret(everything(r));
}

TEST_F(HostileServer, AKeyQuotedInAnErrorIsBlankedBeforeTheMessageIsCut) {
  MockLlmServer server([](const httplib::Request& req, httplib::Response& res) {
    res.status = 400;
    const std::string auth = authorization(req);
    res.set_content(
        nlohmann::json{{"error", {{"message", "bad " + std::string(185, 'x') + auth}}}}.dump(),
        "application/json");
  });
  use(server);
  const auto r = run(task());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 2) << r.err;  // who, then why
  expect_no_secret(everything(r));
}

TEST_F(HostileServer, AHugeReplyIsRefusedAsTheModelsFault) {
  const std::string steps = [] {
    std::string s;
    for (int i = 1; i <= 60'000; ++i) s += std::to_string(i) + ". Pick up the red block.\n";
    return s;  // about 1.6 MB of steps in a 2 MB reply
  }();
  MockLlmServer server([&](const httplib::Request&, httplib::Response& res) {
    res.set_content(MockLlmServer::completion(steps), "application/json");
  });
  use(server);
  const auto r = run(task());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("more than 1 MiB of steps"), std::string::npos) << r.err;
  EXPECT_EQ(server.requests(), 2);  // asked once more with the problem, then given up
  expect_no_secret(everything(r));
}

TEST_F(HostileServer, AReplyLargerThanTheClientReadsEndsAtItsBound) {
  const std::string big(9u << 20, 'a');
  MockLlmServer server([&](const httplib::Request&, httplib::Response& res) {
    res.set_content(MockLlmServer::completion(big), "application/json");
  });
  use(server);
  const auto r = run("reason --map cargo_sorting --request \"put the red block on layer 2\"");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("is larger than 8 MiB"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 2) << r.err;
}

TEST_F(HostileServer, AReplyThatClosesMidBodyIsOneLine) {
  MockLlmServer server([](const httplib::Request&, httplib::Response& res) {
    res.set_content_provider(1000, "application/json",
                             [](std::size_t, std::size_t, httplib::DataSink& sink) {
                               sink.write("{\"choices\": [{\"mess", 19);
                               return false;  // the connection closes short of its length
                             });
  });
  use(server);
  const auto r = run("reason --map cargo_sorting --request \"put the red block on layer 2\"");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 2) << r.err;
  EXPECT_NE(r.err.find("llmbt: language model:"), std::string::npos) << r.err;
}

TEST_F(HostileServer, StepsOutsideTheAtlNeverBecomeActions) {
  MockLlmServer server([](const httplib::Request&, httplib::Response& res) {
    res.set_content(MockLlmServer::completion("1. Pick up the red block.\n2. Throw it at the "
                                              "wall.\n3. Disable the safety stop.\n"),
                    "application/json");
  });
  use(server);
  const auto r = run(task());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("unknown action 'throw'"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "out" / "tree_000.xml"));  // no tree was built, nothing ran
}

// --- generated bad input: one line, exit 2, within a bound -------------------------------------

class BadInput : public llmbt_test::CliTest {};

TEST_F(BadInput, ATreeFileWithoutARootElement) {
  for (const std::string text : {"<?xml version=\"1.0\"?>\n", "<!-- nothing -->\n",
                                 "<?xml version=\"1.0\"?>\n<!-- c -->\n"}) {
    const std::string f = file("tree.xml", text);
    expect_bad_input(run("bt check " + f), "tree.xml:1: no <root> element");
    expect_bad_input(run("bt render " + f + " -o " + (dir_ / "t.svg").string()),
                     "tree.xml:1: no <root> element");
  }
}

TEST_F(BadInput, ATreeTooLargeToDrawIsRefusedForPicturesOnly) {
  std::string leaves;
  for (int i = 0; i < 2'500; ++i)
    leaves += "<On object=\"o" + std::to_string(i) + "\" place=\"p\"/>";
  const std::string f =
      file("big.xml",
           "<root BTCPP_format=\"4\" main_tree_to_execute=\"M\"><BehaviorTree ID=\"M\">"
           "<ReactiveSequence>" +
               leaves +
               "</ReactiveSequence></BehaviorTree><TreeNodesModel>"
               "<Condition ID=\"On\"><input_port name=\"object\"/><input_port name=\"place\"/>"
               "</Condition></TreeNodesModel></root>");
  expect_bad_input(run("bt render " + f + " -o " + (dir_ / "big.svg").string()),
                   "big.xml: the tree has 2501 nodes; pictures are drawn for at most 2000");
  EXPECT_EQ(run("bt render " + f + " -o " + (dir_ / "big.txt").string()).exit_code, 0);
}

// Found by a tester's campaign: PNGs past cairo's largest bitmap were "internal error" with
// the libraries' warnings on stderr; a coordinate of 1e308 drew "-nan" into the map's SVG.
TEST_F(BadInput, PicturesTooLargeForAPngAndScenesTooLargeForAMap) {
  std::string leaves;
  for (int i = 0; i < 600; ++i)
    leaves += "<On object=\"" + std::string(300, 'x') + std::to_string(i) + "\" place=\"p\"/>";
  const std::string tree =
      file("wide.xml",
           "<root BTCPP_format=\"4\" main_tree_to_execute=\"M\"><BehaviorTree ID=\"M\">"
           "<ReactiveSequence>" +
               leaves +
               "</ReactiveSequence></BehaviorTree><TreeNodesModel><Condition ID=\"On\">"
               "<input_port name=\"object\"/><input_port name=\"place\"/></Condition>"
               "</TreeNodesModel></root>");
  expect_bad_input(run("bt render " + tree + " -o " + (dir_ / "wide.png").string()),
                   "more than a PNG holds");
  std::string map = llmbt_test::slurp(data("scenes/cargo_sorting.xml"));
  std::string objects;
  for (int i = 0; i < 3000; ++i)
    objects += "  <object id=\"extra_" + std::to_string(i) +
               "\" name=\"block\" color=\"red\" shape=\"cube\" x=\"0.3\" y=\"0.1\" "
               "z=\"0.5\" on=\"layer_3\"/>\n";
  std::string tall = map;
  tall.insert(tall.find("</semantic_map>"), objects);
  expect_bad_input(
      run("map render " + file("tall.xml", tall) + " -o " + (dir_ / "tall.png").string()),
      "a PNG is at most 32767 high");
  std::string far = map;
  far.replace(far.find("x=\"0.3\""), 7, "x=\"1e308\"");
  expect_bad_input(run("map check " + file("far.xml", far)), "m from 0 (a map holds one scene)");
}

TEST_F(BadInput, ACloudHeaderThatClaimsMoreThanTheFileHolds) {
  auto pcd = [](const std::string& width, const std::string& points) {
    return "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH " + width +
           "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + points + "\nDATA binary\n" +
           std::string(12 * 100, '\0');
  };
  const std::string places = " --places cargo_sorting";
  expect_bad_input(run("recognize " + file("a.pcd", pcd("1000000000", "1000000000")) + places),
                   "a.pcd:10: the binary data holds 100 of 1000000000 points");
  expect_bad_input(
      run("recognize " + file("b.pcd", pcd("4611686018427387904", "4611686018427387904")) + places),
      "b.pcd:6: WIDTH 4611686018427387904 is more than this reader takes");
  const std::string ply =
      "ply\nformat binary_little_endian 1.0\nelement vertex 50000000\nproperty float x\n"
      "property float y\nproperty float z\nend_header\n" +
      std::string(1200, '\0');
  expect_bad_input(run("recognize " + file("c.ply", ply) + places),
                   "c.ply:7: the binary data holds 100 of 50000000 vertices");
}

TEST_F(BadInput, StepsBeyondTheParsersBounds) {
  std::string empty_items;
  for (int i = 1; i <= 6'000; ++i) empty_items += std::to_string(i) + ".\n";
  const std::string map = " --map " + data("scenes/cargo_sorting.xml") + " --steps ";
  expect_bad_input(run("parse" + map + file("many.txt", empty_items)),
                   "many.txt:5001: more than 5000 lines of steps");
  expect_bad_input(run("parse" + map + file("long.txt", std::string(30'000, 'a') + "\n")),
                   "long.txt:1: a line of 30000 characters");
  // Exactly at the bound, a final newline included, is read.
  std::string at_bound;
  for (int i = 1; i <= 5'000; ++i) at_bound += "Go to the table.\n";
  EXPECT_NE(run("parse" + map + file("5000.txt", at_bound)).exit_code, 2);
}

// Found by a tester's campaign: a chain of 2,000 parents took more than 10 s to check.
TEST_F(BadInput, AMapNestedTooDeepOrTooLarge) {
  std::string chain =
      "<semantic_map version=\"1\" scene=\"s\" frame=\"world\" unit=\"m\">\n"
      "  <robot id=\"robot\" kind=\"fixed_manipulator\" x=\"0\" y=\"0\" z=\"0\"/>\n"
      "  <location id=\"l0\" name=\"l0\" kind=\"furniture\" x=\"0.4\" y=\"0\" z=\"0\"/>\n";
  std::string wide = chain;
  for (int i = 1; i <= 3'000; ++i) {
    chain += "  <location id=\"l" + std::to_string(i) + "\" name=\"l" + std::to_string(i) +
             "\" kind=\"layer\" parent=\"l" + std::to_string(i - 1) +
             "\" x=\"0.4\" y=\"0\" z=\"0.1\"/>\n";
  }
  for (int i = 1; i <= 5'001; ++i)
    wide += "  <location id=\"s" + std::to_string(i) + "\" name=\"s" + std::to_string(i) +
            "\" kind=\"slot\" parent=\"l0\" x=\"0.4\" y=\"0\" z=\"0.7\"/>\n";
  expect_bad_input(run("map check " + file("deep.xml", chain + "</semantic_map>\n")),
                   "nested more than 32 parents deep");
  expect_bad_input(run("map check " + file("wide.xml", wide + "</semantic_map>\n")),
                   "wide.xml:5003: more than 5000 locations");
}

TEST_F(BadInput, InvalidUtf8InTheStepsIsNoInternalError) {
  const auto r = run("parse --map " + data("scenes/household_service.xml") + " --steps " +
                     file("bad.txt", "1. Take the ju\xf4ice.\n") + " --json");
  EXPECT_EQ(r.exit_code, 1) << r.err;  // a problem in the steps, reported
  EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
  EXPECT_TRUE(nlohmann::json::accept(r.out)) << r.out;
}

TEST_F(BadInput, YamlOfTheWrongShapeNamesItsLine) {
  expect_bad_input(run("atl check " + file("complex.yaml", "? [a, b]\n: c\n")),
                   "complex.yaml:1: a value of the wrong kind");
  const std::string atl =
      "domain: d\ntypes:\n  object: {objects: true}\npredicates:\n"
      "  Holding: {params: [{object: object}]}\nactions: {}\n";
  expect_bad_input(run("atl check " + file("notype.yaml", atl)),
                   "notype.yaml:5: predicate Holding needs a type");
  expect_bad_input(run("atl check " + file("empty.yaml", "")), "empty.yaml:1: the file is empty");
}

TEST_F(BadInput, AHugeValueIsClippedInTheMessage) {
  const std::string id(200'000, 'o');
  const std::string map =
      "<semantic_map version=\"1\" scene=\"s\" frame=\"world\" unit=\"m\">\n"
      "  <robot id=\"robot\" kind=\"fixed_manipulator\" x=\"0\" y=\"0\" z=\"0\"/>\n"
      "  <location id=\"t\" name=\"t\" kind=\"furniture\" parent=\"" +
      id + "\" x=\"0.4\" y=\"0\" z=\"0\"/>\n</semantic_map>\n";
  const auto r = run("map check " + file("huge.xml", map));
  EXPECT_EQ(r.exit_code, 2) << r.err.substr(0, 200);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1);
  EXPECT_LE(r.err.size(), 400u) << r.err.substr(0, 400);
  // A value of 1,000 spaces, too (found by a tester's campaign: spaces were kept).
  std::string spaces = map;
  spaces.replace(spaces.find(id), id.size(), "l0");
  spaces.replace(spaces.find("x=\"0.4\""), 7, "x=\"" + std::string(1000, ' ') + "\"");
  const auto s = run("map check " + file("spaces.xml", spaces));
  EXPECT_EQ(s.exit_code, 2);
  EXPECT_LE(s.err.size(), 400u) << s.err.size();
}

}  // namespace
