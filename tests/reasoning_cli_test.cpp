// `llmbt reason` and `llmbt run --request`: the offline step writer, a mock OpenAI-compatible
// server on 127.0.0.1, record then replay giving the same trees, and server faults as one line.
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
    for (const char* v : {"LLMBT_LLM_URL", "LLMBT_LLM_MODEL", "OPENAI_API_KEY", "LLMBT_LLM_KEY"})
      unsetenv(v);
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
}

}  // namespace
