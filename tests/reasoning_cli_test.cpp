// `llmbt reason` and `llmbt run --request`: the offline step writer, a mock OpenAI-compatible
// server on 127.0.0.1, record then replay giving the same trees, server faults as one line, and
// --llm-format json with a server that takes response_format and one that refuses it.
#include <algorithm>
#include <cstdlib>
#include <nlohmann/json.hpp>

#include "cli_fixture.hpp"
#include "mock_llm_server.hpp"

namespace {

using llmbt_test::MockLlmServer;
namespace fs = std::filesystem;

class ReasoningCli : public llmbt_test::CliTest {
 protected:
  void SetUp() override {
    CliTest::SetUp();
    llmbt_test::clear_llm_environment();
  }
  void use(const MockLlmServer& server) {
    setenv("LLMBT_LLM_URL", server.url().c_str(), 1);
    setenv("LLMBT_LLM_MODEL", "mock", 1);
    setenv("OPENAI_API_KEY", "sk-never-shown", 1);
  }
  std::string trees(const std::string& out) {
    std::string all;
    for (int i = 0; i < 50; ++i) {
      char name[32];
      std::snprintf(name, sizeof name, "tree_%03d.xml", i);
      const fs::path p = dir_ / out / name;
      if (fs::exists(p)) all += std::string(name) + "\n" + llmbt_test::slurp(p);
    }
    return all;
  }
};

TEST_F(ReasoningCli, TheOfflineWriterNeedsNoModel) {
  const auto r =
      run("reason --map cargo_sorting --request \"put the red block on layer 2\" --llm offline");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "1. Pick up the red block.\n2. Place it on layer 2.\n");
  EXPECT_NE(r.err.find("offline step writer (no language model"), std::string::npos) << r.err;
}

TEST_F(ReasoningCli, AnUnclearRequestFailsWithTheQuestion) {
  const auto r = run("reason --map household_service --request \"I am hungry\" --no-ask");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("llmbt: the request is unclear: Without a language model"),
            std::string::npos)
      << r.err;
}

TEST_F(ReasoningCli, RunFromARequestFinishesTheTaskOffline) {
  const auto r =
      run("run --scene household_service --request \"bring me the juice\" --llm offline "
          "--disturb random --seed 3");
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  EXPECT_NE(r.out.find("On(juice, desk_top)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("verdict: success"), std::string::npos) << r.out;
}

TEST_F(ReasoningCli, ARecordedRunReplaysToTheSameTrees) {
  const std::string answer =
      "Sure! Since the juice is in the closed fridge, here is the plan:\n\n"
      "1. **Go to the kitchen.**\n2. Open the fridge.\n3. Take the juice out of the fridge.\n"
      "4. Put the juice on the top of the desk.\n\nLet me know if you need anything else!";
  const std::string record = (dir_ / "run.jsonl").string();
  {
    MockLlmServer server([&](const httplib::Request&, httplib::Response& res) {
      res.set_content(MockLlmServer::completion(answer), "application/json");
    });
    use(server);
    const auto r =
        run("run --scene household_service --request \"I would like some juice\" "
            "--record " +
            record + " --out " + (dir_ / "recorded").string() + " --seed 4 --disturb random");
    ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
    EXPECT_EQ(server.requests(), 1);
    EXPECT_NE(r.out.find("verdict: success"), std::string::npos) << r.out;
    EXPECT_EQ((r.out + r.err).find("sk-never-shown"), std::string::npos);
  }
  unsetenv("LLMBT_LLM_URL");  // the replay must not need a server
  const auto replay =
      run("run --scene household_service --request \"I would like some juice\" "
          "--replay " +
          record + " --out " + (dir_ / "replayed").string() + " --seed 4 --disturb random");
  ASSERT_EQ(replay.exit_code, 0) << replay.err;
  EXPECT_FALSE(trees("recorded").empty());
  EXPECT_EQ(trees("recorded"), trees("replayed"));
  EXPECT_EQ(llmbt_test::slurp(dir_ / "recorded" / "reasoning.json"),
            llmbt_test::slurp(dir_ / "replayed" / "reasoning.json"));
  EXPECT_EQ(llmbt_test::slurp(record).find("sk-never-shown"), std::string::npos);

  const auto miss =
      run("reason --map household_service --request \"something else\" --replay " + record);
  EXPECT_EQ(miss.exit_code, 1);
  EXPECT_NE(miss.err.find("has no reply for this chat"), std::string::npos) << miss.err;
}

TEST_F(ReasoningCli, JsonFormatAsksForTheObjectAndReadsItsSteps) {
  std::vector<nlohmann::json> seen;
  MockLlmServer server([&](const httplib::Request& req, httplib::Response& res) {
    seen.push_back(nlohmann::json::parse(req.body));
    res.set_content(MockLlmServer::completion(
                        seen.back().contains("response_format")
                            ? R"({"steps": ["Pick up the red block.", "Place it on layer 2."],
                                  "question": ""})"
                            : "1. Pick up the red block.\n2. Place it on layer 2."),
                    "application/json");
  });
  use(server);
  const std::string request =
      "reason --map cargo_sorting --request \"put the red block on layer 2\"";
  for (const std::string format : {" --llm-format json", " --llm-format text", ""}) {
    const auto r = run(request + format);
    ASSERT_EQ(r.exit_code, 0) << format << ": " << r.err;
    EXPECT_EQ(r.out, "1. Pick up the red block.\n2. Place it on layer 2.\n") << format;
  }
  ASSERT_EQ(seen.size(), 3u);
  EXPECT_EQ(seen[0]["response_format"]["json_schema"]["name"], "descriptive_steps");
  EXPECT_FALSE(seen[1].contains("response_format"));
  EXPECT_FALSE(seen[2].contains("response_format"));
}

TEST_F(ReasoningCli, ARefusedJsonFormatFallsBackOnceAndTheRecordSaysSo) {
  const std::string steps = R"({"steps": ["Go to the kitchen.", "Open the fridge.",
      "Take the juice out of the fridge.", "Put the juice on the top of the desk."]})";
  const std::string record = (dir_ / "json.jsonl").string();
  const std::string task =
      "run --scene household_service --request \"I would like some juice\" --llm-format json ";
  {
    MockLlmServer server([&](const httplib::Request& req, httplib::Response& res) {
      if (nlohmann::json::parse(req.body).contains("response_format")) {
        res.status = 400;
        res.set_content(R"({"error":{"message":"response_format is not supported"}})",
                        "application/json");
      } else {
        res.set_content(MockLlmServer::completion(steps), "application/json");
      }
    });
    use(server);
    const auto r = run(task + "--record " + record + " --out " + (dir_ / "recorded").string());
    ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
    EXPECT_EQ(server.requests(), 2);
    const std::string note =
        "the server refused response_format (400: response_format is not supported): asked "
        "again without it";
    EXPECT_NE(r.err.find("reasoning: " + note + "\n"), std::string::npos) << r.err;
    const auto saved =
        nlohmann::json::parse(llmbt_test::slurp(dir_ / "recorded" / "reasoning.json"));
    EXPECT_EQ(saved["notes"], nlohmann::json::array({note})) << saved.dump();
    EXPECT_EQ((r.out + r.err + llmbt_test::slurp(record)).find("sk-never-shown"),
              std::string::npos);
  }
  unsetenv("LLMBT_LLM_URL");
  const auto replay = run(task + "--replay " + record + " --out " + (dir_ / "replayed").string());
  ASSERT_EQ(replay.exit_code, 0) << replay.err;
  EXPECT_EQ(llmbt_test::slurp(dir_ / "recorded" / "reasoning.json"),
            llmbt_test::slurp(dir_ / "replayed" / "reasoning.json"));
  // The format is part of the recorded chat: a text request is not answered from it.
  const auto as_text = run(
      "reason --map household_service --request \"I would like some juice\" --replay " + record);
  EXPECT_EQ(as_text.exit_code, 1);
  EXPECT_NE(as_text.err.find("has no reply for this chat"), std::string::npos) << as_text.err;
}

TEST_F(ReasoningCli, ServerFaultsAreOneLineAndNoHang) {
  MockLlmServer server([](const httplib::Request&, httplib::Response& res) {
    res.status = 500;
    res.set_header("Retry-After", "0");
    res.set_content(R"({"error":{"message":"out of memory"}})", "application/json");
  });
  use(server);
  const auto r = run("reason --map cargo_sorting --request \"put the red block on layer 2\"");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 2) << r.err;  // who, then why
  EXPECT_NE(r.err.find("llmbt: language model: the server answered 500 (out of memory) 4 times"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(r.err.find("sk-never-shown"), std::string::npos);
}

TEST_F(ReasoningCli, BadOptionsAreExitTwo) {
  EXPECT_EQ(run("reason --map cargo_sorting --request x --llm offline --record r.jsonl").exit_code,
            2);
  const auto missing = run("reason --map cargo_sorting --request x --replay nowhere.jsonl");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("nowhere.jsonl"), std::string::npos) << missing.err;
  EXPECT_EQ(run("reason --map cargo_sorting --request x --llm gpt").exit_code, 2);
  const auto format = run("run --scene cargo_sorting --request x --llm-format yaml");
  EXPECT_EQ(format.exit_code, 2);
  EXPECT_EQ(std::count(format.err.begin(), format.err.end(), '\n'), 1) << format.err;
  EXPECT_NE(format.err.find("--llm-format"), std::string::npos) << format.err;
  const auto offline =
      run("reason --map cargo_sorting --request x --llm offline --llm-format json");
  EXPECT_EQ(offline.exit_code, 2);
  EXPECT_NE(offline.err.find("llmbt: --llm-format: the offline step writer answers in text only"),
            std::string::npos)
      << offline.err;
}

}  // namespace
