// Reasoning: the text filter on answer shapes, the OpenAI-compatible client against a mock
// server on 127.0.0.1 (normal, 429, 500s, timeout, malformed, wrong key, 404, refused),
// record/replay, prompts, the offline step writer, and the repair/question loop.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <tuple>

#include "llmbt/atl/atl.hpp"
#include "llmbt/error.hpp"
#include "llmbt/map/map_xml.hpp"
#include "llmbt/parser/keywords.hpp"
#include "llmbt/parser/parser.hpp"
#include "llmbt/reasoning/offline_writer.hpp"
#include "llmbt/reasoning/openai_client.hpp"
#include "llmbt/reasoning/reasoner.hpp"
#include "llmbt/reasoning/record_replay.hpp"
#include "mock_llm_server.hpp"

namespace llmbt::reasoning {
namespace {
namespace fs = std::filesystem;
using llmbt_test::MockLlmServer;
using Strings = std::vector<std::string>;

std::string data(const std::string& rel) { return std::string(LLMBT_DATA) + "/" + rel; }

const parser::KeywordParser& keywords() {
  static const parser::KeywordParser k(data("parser/keywords.yaml"));
  return k;
}
TextFilter make_filter() {
  return TextFilter(data("reasoning/filter.yaml"),
                    [](const std::string& w) { return keywords().means_an_action(w); });
}
// A shipped scene, or a test map of tests/data/maps/ (common_words).
const map::SemanticMap& scene(const std::string& name) {
  static std::map<std::string, map::SemanticMap> maps;
  if (!maps.count(name)) {
    const fs::path shipped = data("scenes/" + name + ".xml");
    maps[name] = map::read_map_file(fs::exists(shipped)
                                        ? shipped.string()
                                        : std::string(LLMBT_TEST_DATA) + "/maps/" + name + ".xml");
  }
  return maps[name];
}
fs::path scratch(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("llmbt_reasoning_" + name);
  fs::remove(p);
  return p;
}

// --- text filter ---------------------------------------------------------------------------

TEST(TextFilter, KeepsTheStepsOfEveryAnswerShape) {
  const TextFilter filter = make_filter();
  const YAML::Node shapes =
      YAML::LoadFile(std::string(LLMBT_TEST_DATA) + "/reasoning/filter_answers.yaml");
  ASSERT_GE(shapes.size(), 20u);
  for (const auto& shape : shapes) {
    const std::string id = shape["id"].as<std::string>();
    const FilteredAnswer got = filter.filter(shape["answer"].as<std::string>());
    if (shape["question"]) {
      EXPECT_EQ(got.question.value_or("(none)"), shape["question"].as<std::string>()) << id;
      EXPECT_TRUE(got.steps.empty()) << id;
    } else {
      EXPECT_EQ(got.steps, shape["steps"].as<Strings>()) << id;
      EXPECT_FALSE(got.question) << id << ": " << *got.question;
    }
  }
}

TEST(TextFilter, NumberedIsWhatTheParserReads) {
  EXPECT_EQ(numbered({"Grab the milk.", "Put it on the desk."}),
            "1. Grab the milk.\n2. Put it on the desk.\n");
}

TEST(TextFilter, ABadWordFileIsAnInputError) {
  const fs::path p = scratch("filter.yaml");
  std::ofstream(p) << "marker_words: step\n";
  EXPECT_THROW(TextFilter(p.string(), [](const std::string&) { return false; }), InputError);
}

// --- the client against a mock server ------------------------------------------------------

ClientSettings settings_for(const MockLlmServer& server, std::vector<long>* waits = nullptr) {
  ClientSettings s;
  s.base_url = server.url();
  s.model = "test-model";
  s.key = "sk-secret-123";
  s.timeout_seconds = 5;
  s.attempts = 3;
  s.backoff_seconds = 0.25;
  s.sleep = [waits](std::chrono::milliseconds ms) {
    if (waits) waits->push_back(ms.count());
  };
  return s;
}
Chat hello() { return Chat{"", {{"user", "Put the milk on the desk."}}, 0}; }

std::string error_of(OpenAIClient& client) {
  try {
    client.reply(hello());
  } catch (const ModelError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(OpenAIClient, SendsTheChatAndReturnsTheAnswer) {
  nlohmann::json seen;
  std::string auth;
  MockLlmServer server([&](const httplib::Request& req, httplib::Response& res) {
    seen = nlohmann::json::parse(req.body);
    auth = req.get_header_value("Authorization");
    res.set_content(MockLlmServer::completion("1. Pick up the milk."), "application/json");
  });
  OpenAIClient client(settings_for(server));
  EXPECT_EQ(client.reply(hello()), "1. Pick up the milk.");
  EXPECT_EQ(seen["model"], "test-model");
  EXPECT_EQ(seen["messages"][0]["role"], "user");
  EXPECT_EQ(seen["messages"][0]["content"], "Put the milk on the desk.");
  EXPECT_EQ(seen["temperature"], 0);
  EXPECT_EQ(auth, "Bearer sk-secret-123");
  EXPECT_EQ(client.describe().find("sk-secret"), std::string::npos);
}

TEST(OpenAIClient, RetriesA429AfterItsRetryAfter) {
  MockLlmServer server([&](const httplib::Request&, httplib::Response& res) {
    if (server.requests() == 1) {
      res.status = 429;
      res.set_header("Retry-After", "2");
      res.set_content(R"({"error":{"message":"rate limited"}})", "application/json");
    } else {
      res.set_content(MockLlmServer::completion("ok"), "application/json");
    }
  });
  std::vector<long> waits;
  OpenAIClient client(settings_for(server, &waits));
  EXPECT_EQ(client.reply(hello()), "ok");
  EXPECT_EQ(server.requests(), 2);
  EXPECT_EQ(waits, std::vector<long>{2000});
}

TEST(OpenAIClient, GivesUpAfterThree500sWithBackoff) {
  MockLlmServer server([](const httplib::Request&, httplib::Response& res) {
    res.status = 500;
    res.set_content(R"({"error":{"message":"model crashed"}})", "application/json");
  });
  std::vector<long> waits;
  OpenAIClient client(settings_for(server, &waits));
  const std::string e = error_of(client);
  EXPECT_NE(e.find("500 (model crashed) 3 times"), std::string::npos) << e;
  EXPECT_EQ(server.requests(), 3);
  EXPECT_EQ(waits, (std::vector<long>{250, 500}));
}

TEST(OpenAIClient, AWaitPastTheOverallBoundEndsAtOnce) {
  MockLlmServer server([](const httplib::Request&, httplib::Response& res) {
    res.status = 503;
    res.set_header("Retry-After", "20");
  });
  std::vector<long> waits;
  ClientSettings s = settings_for(server, &waits);
  s.deadline_seconds = 5;
  OpenAIClient client(s);
  const std::string e = error_of(client);
  EXPECT_NE(e.find("overall bound"), std::string::npos) << e;
  EXPECT_TRUE(waits.empty());
}

TEST(OpenAIClient, ATimeoutIsAClearError) {
  MockLlmServer server([&](const httplib::Request&, httplib::Response& res) {
    server.hold();  // answers only after the client has given up
    res.set_content(MockLlmServer::completion("late"), "application/json");
  });
  ClientSettings s = settings_for(server);
  s.timeout_seconds = 0.3;
  OpenAIClient client(s);
  const std::string e = error_of(client);
  server.release();
  EXPECT_NE(e.find("no reply from " + server.url() + "/chat/completions within 0.3"),
            std::string::npos)
      << e;
}

TEST(OpenAIClient, AMalformedBodyIsAClearError) {
  for (const std::string body : {"<html>busy</html>", R"({"choices":[]})",
                                 R"({"choices":[{"message":{"content":null}}]})"}) {
    MockLlmServer server([&](const httplib::Request&, httplib::Response& res) {
      res.set_content(body, "application/json");
    });
    OpenAIClient client(settings_for(server));
    EXPECT_NE(error_of(client).find("malformed reply"), std::string::npos) << body;
  }
}

TEST(OpenAIClient, AWrongKeyIsNamedButNeverShown) {
  MockLlmServer server([](const httplib::Request& req, httplib::Response& res) {
    res.status = 401;
    res.set_content(R"({"error":{"message":"Incorrect API key provided: )" +
                        req.get_header_value("Authorization").substr(7) + "\"}}",
                    "application/json");
  });
  OpenAIClient client(settings_for(server));
  const std::string e = error_of(client);
  EXPECT_NE(e.find("refused the key (401)"), std::string::npos) << e;
  EXPECT_NE(e.find("OPENAI_API_KEY"), std::string::npos) << e;
  EXPECT_EQ(e.find("sk-secret-123"), std::string::npos) << e;
  EXPECT_EQ(server.requests(), 1);  // no retry on a refused key
}

TEST(OpenAIClient, NotFoundNamesTheUrlAndModel) {
  MockLlmServer server([](const httplib::Request&, httplib::Response& res) {
    res.status = 404;
    res.set_content(R"({"error":"model 'test-model' not found"})", "application/json");
  });
  OpenAIClient client(settings_for(server));
  const std::string e = error_of(client);
  EXPECT_NE(e.find("not found (404)"), std::string::npos) << e;
  EXPECT_NE(e.find("'test-model'"), std::string::npos) << e;
}

TEST(OpenAIClient, NoServerIsAClearError) {
  std::string url;
  {
    MockLlmServer gone([](const httplib::Request&, httplib::Response&) {});
    url = gone.url();
  }
  ClientSettings s;
  s.base_url = url;
  s.model = "m";
  OpenAIClient client(s);
  const std::string e = error_of(client);
  EXPECT_NE(e.find("cannot reach"), std::string::npos) << e;
}

TEST(OpenAIClient, SettingsComeFromTheEnvironment) {
  unsetenv("LLMBT_LLM_URL");
  try {
    settings_from_environment();
    ADD_FAILURE() << "no error without LLMBT_LLM_URL";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("LLMBT_LLM_URL"), std::string::npos);
  }
  setenv("LLMBT_LLM_URL", "http://127.0.0.1:9/v1", 1);
  setenv("LLMBT_LLM_MODEL", "llama3", 1);
  setenv("OPENAI_API_KEY", "sk-a", 1);
  setenv("LLMBT_LLM_KEY", "sk-b", 1);
  const ClientSettings s = settings_from_environment();
  EXPECT_EQ(s.model, "llama3");
  EXPECT_EQ(s.key, "sk-b");  // llmbt's own variable wins
  for (const char* v : {"LLMBT_LLM_URL", "LLMBT_LLM_MODEL", "OPENAI_API_KEY", "LLMBT_LLM_KEY"})
    unsetenv(v);
}

// --- record and replay ---------------------------------------------------------------------

TEST(RecordReplay, AReplayAnswersWhatWasRecordedWithoutTheServer) {
  const fs::path file = scratch("record.jsonl");
  {
    MockLlmServer server([](const httplib::Request& req, httplib::Response& res) {
      const auto j = nlohmann::json::parse(req.body);
      res.set_content(
          MockLlmServer::completion("answer to " + j["messages"][0]["content"].get<std::string>()),
          "application/json");
    });
    OpenAIClient client(settings_for(server));
    RecordingModel recording(client, file.string());
    EXPECT_EQ(recording.reply(hello()), "answer to Put the milk on the desk.");
  }
  std::ifstream in(file);
  const std::string recorded((std::istreambuf_iterator<char>(in)), {});
  EXPECT_EQ(recorded.find("sk-secret"), std::string::npos) << recorded;
  EXPECT_EQ(recorded.find("127.0.0.1"), std::string::npos) << recorded;

  ReplayModel replay(file.string());
  EXPECT_EQ(replay.reply(hello()), "answer to Put the milk on the desk.");
  Chat other = hello();
  other.messages[0].content = "Something else.";
  try {
    replay.reply(other);
    ADD_FAILURE() << "a chat that was never recorded was answered";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("has no reply for this chat"), std::string::npos);
  }
}

TEST(RecordReplay, TheKeyDependsOnTheChatOnly) {
  Chat a = hello(), b = hello();
  EXPECT_EQ(chat_key(a), chat_key(b));
  EXPECT_EQ(chat_key(a).size(), 16u);
  b.temperature = 0.7;
  EXPECT_NE(chat_key(a), chat_key(b));
}

TEST(RecordReplay, AMalformedFileNamesItsLine) {
  const fs::path file = scratch("bad.jsonl");
  std::ofstream(file) << R"({"key":"a","reply":"x"})"
                      << "\n\nnot json\n";
  try {
    ReplayModel replay(file.string());
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(":3:"), std::string::npos) << e.what();
  }
}

// --- prompts -------------------------------------------------------------------------------

TEST(Prompts, TheMapShownToTheModelHasEveryIdAndTheRequestComesLast) {
  const Prompts prompts = load_prompts(data("prompts"));
  const map::SemanticMap& map = scene("household_service");
  const Chat chat = prompts.first_chat(map, "bring me the milk");
  ASSERT_GE(chat.messages.size(), 2u);
  EXPECT_EQ(chat.messages.front().role, "system");
  const std::string& last = chat.messages.back().content;
  for (const auto& o : map.objects) EXPECT_NE(last.find("(id " + o.id), std::string::npos) << o.id;
  for (const auto& l : map.locations)
    EXPECT_NE(last.find("(id " + l.id + ","), std::string::npos) << l.id;
  EXPECT_NE(last.find("fridge (id fridge, container, part of kitchen, closed)"), std::string::npos);
  EXPECT_NE(last.find("Request: bring me the milk"), std::string::npos);
  EXPECT_EQ(last.find('{'), std::string::npos) << "a placeholder was left unfilled";
}

TEST(Prompts, TheModelIsToldWhereTheUserIsInTheirScene) {
  Prompts prompts = load_prompts(data("prompts"));
  const map::SemanticMap& map = scene("household_service");
  EXPECT_EQ(prompts.first_chat(map, "x").messages.back().content.find("The user is at"),
            std::string::npos);
  prompts.user_places = load_user_places(data("scenes/users.yaml"));
  EXPECT_NE(
      prompts.first_chat(map, "x").messages.back().content.find("The user is at top of the desk."),
      std::string::npos);
  EXPECT_EQ(prompts.first_chat(scene("cargo_sorting"), "x")
                .messages.back()
                .content.find("The user is at"),
            std::string::npos);
}

TEST(Prompts, AUserPlacesFileThatIsNotAMappingOfIdsIsRefusedWithItsLine) {
  const fs::path file = fs::temp_directory_path() / "llmbt_users.yaml";
  std::ofstream(file) << "household_service: desk_top\ncargo_sorting: [a, b]\n";
  try {
    load_user_places(file.string());
    ADD_FAILURE() << "accepted a list";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(":2:"), std::string::npos) << e.what();
  }
}

TEST(Prompts, AnUnknownPlaceholderIsCaughtAtLoad) {
  const fs::path dir = fs::temp_directory_path() / "llmbt_reasoning_prompts";
  fs::remove_all(dir);
  fs::copy(data("prompts"), dir);
  std::ofstream(dir / "turns.yaml") << "request: \"{map} {reqest}\"\nrepair: x\nanswer: y\n";
  try {
    load_prompts(dir.string());
    ADD_FAILURE() << "accepted {reqest}";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown placeholder {reqest}"), std::string::npos);
  }
}

// --- the offline step writer ---------------------------------------------------------------

// The shipped user places, and the desk in the common-words test map.
UserPlaces user_places() {
  UserPlaces places = load_user_places(data("scenes/users.yaml"));
  places["common_words"] = "desk";
  return places;
}

OfflineStepWriter offline_writer() {
  return OfflineStepWriter(data("reasoning/offline.yaml"), keywords().grounding_words(),
                           user_places());
}

std::string offline(const std::string& scene_name, const std::string& request) {
  return offline_writer().answer({request, {}}, scene(scene_name));
}

// "1. Pick up X.\n2. Place it on Y.\n" for each (X, Y) in turn.
std::string moved(const std::vector<std::pair<std::string, std::string>>& moves) {
  std::string out;
  for (std::size_t i = 0; i < moves.size(); ++i)
    out += std::to_string(2 * i + 1) + ". Pick up " + moves[i].first + ".\n" +
           std::to_string(2 * i + 2) + ". Place it on " + moves[i].second + ".\n";
  return out;
}

TEST(OfflineStepWriter, WritesTheStepsOfDirectRequests) {
  EXPECT_EQ(offline("cargo_sorting", "Please put the red block on layer 2."),
            "1. Pick up the red block.\n2. Place it on layer 2.\n");
  EXPECT_EQ(offline("cargo_sorting", "move object 1 to position 12"),
            "1. Pick up the green block.\n2. Place it on position 2 of layer 1.\n");
  EXPECT_EQ(offline("household_service", "bring me the milk"),
            "1. Pick up the milk.\n2. Place it on the top of the desk.\n");
  EXPECT_EQ(offline("household_service", "could you open the fridge"), "1. Open the fridge.\n");
  EXPECT_EQ(offline("household_service", "go to the kitchen"), "1. Go to the kitchen.\n");
  EXPECT_EQ(offline("household_service", "move to the kitchen"), "1. Go to the kitchen.\n");
  EXPECT_EQ(offline("household_service", "take the coke"), "1. Pick up the coke.\n");
  // "me": to the user, so "in the fridge" tells which juice, not where it goes.
  EXPECT_EQ(offline("household_service", "get me the juice in the fridge"),
            moved({{"the juice", "the top of the desk"}}));
  EXPECT_EQ(offline("cargo_sorting", "I need the blue cylinder on position 3 of layer 2."),
            moved({{"the blue cylinder", "position 3 of layer 2"}}));
  EXPECT_EQ(offline("cargo_sorting", "get the yellow block"), "1. Pick up the yellow block.\n");
}

TEST(OfflineStepWriter, DropsPolitenessWhereverItStands) {
  const std::string milk_to_desk = moved({{"the milk", "the top of the desk"}});
  EXPECT_EQ(offline("household_service", "put the milk please on the table"),
            moved({{"the milk", "the table"}}));
  EXPECT_EQ(offline("household_service", "bring me the milk, please"), milk_to_desk);
  EXPECT_EQ(offline("household_service", "could you please bring me the milk if you can"),
            milk_to_desk);
  EXPECT_EQ(offline("household_service", "get the juice for me thanks"),
            moved({{"the juice", "the top of the desk"}}));
  EXPECT_EQ(offline("cargo_sorting", "Could you please put the red block on layer 2, thanks!"),
            moved({{"the red block", "layer 2"}}));
  // Politeness words that are part of a name stay: the toy robot, the thank you card.
  EXPECT_EQ(offline("common_words", "hey robot, bring me the toy robot please"),
            moved({{"the toy robot", "the desk"}}));
  EXPECT_EQ(offline("common_words", "hey robot, bring me the robot"),
            moved({{"the robot", "the desk"}}));
  EXPECT_EQ(offline("common_words", "Thank you! Bring me the thank you card, thank you."),
            moved({{"the thank you card", "the desk"}}));
}

TEST(OfflineStepWriter, DeliversWhereTheUserSaysTheyAre) {
  EXPECT_EQ(offline("household_service", "I'm at the desk, bring me the milk"),
            moved({{"the milk", "the desk"}}));
  EXPECT_EQ(offline("household_service", "bring me the milk, I\u2019m in the kitchen"),
            moved({{"the milk", "the kitchen"}}));
  EXPECT_EQ(offline("household_service", "I'm in the kitchen bring me the milk"),
            moved({{"the milk", "the kitchen"}}));
  EXPECT_EQ(offline("household_service", "bring me the milk I am at the desk"),
            moved({{"the milk", "the desk"}}));
  EXPECT_EQ(
      offline("household_service", "I am sitting at the table. Could you bring me the juice?"),
      moved({{"the juice", "the table"}}));
  EXPECT_EQ(offline("cargo_sorting", "i'm at the table and i'd like the yellow block"),
            moved({{"the yellow block", "the table"}}));
  EXPECT_EQ(offline("common_words", "I'm in the kitchen, get me the light"),
            moved({{"the light", "the kitchen"}}));
  // "to me": where the user is.
  EXPECT_EQ(offline("household_service", "Bring the red drink to me."),
            moved({{"the coke", "the top of the desk"}}));
  EXPECT_EQ(
      offline("household_service", "Would you bring the nut and the potato chips over to me?"),
      moved({{"the nut", "the top of the desk"}, {"the potato chips", "the top of the desk"}}));
  EXPECT_EQ(
      offline("household_service",
              "I'd really like something cold. Could you grab the juice from the fridge for me?"),
      moved({{"the juice", "the top of the desk"}}));
  EXPECT_EQ(offline("household_service", "put the milk for me on the table"),
            moved({{"the milk", "the table"}}));
  EXPECT_EQ(offline("household_service", "open the fridge for me, please"),
            "1. Open the fridge.\n");
  EXPECT_EQ(offline("cargo_sorting", "bring the red block to me"),
            "QUESTION: Where should the red block go?");
  // A place named in the request is where it goes, wherever the user is.
  EXPECT_EQ(offline("household_service", "I'm at the desk, put the milk on the bar"),
            moved({{"the milk", "the bar"}}));
  EXPECT_NE(offline("household_service", "I'm at the kitchen table, bring me the milk")
                .find("QUESTION: The map has nothing called 'the kitchen table'"),
            std::string::npos);
  EXPECT_NE(offline("household_service", "I'm at the desk").find("QUESTION: Without"),
            std::string::npos);
}

TEST(OfflineStepWriter, FindsObjectsNamedWithCommonWords) {
  EXPECT_EQ(offline("common_words", "can you bring me the can"), moved({{"the can", "the desk"}}));
  EXPECT_EQ(offline("common_words", "bring me the soda can, can you?"),
            moved({{"the soda can", "the desk"}}));
  EXPECT_EQ(offline("common_words", "can I have the orange"), moved({{"the orange", "the desk"}}));
  EXPECT_EQ(offline("common_words", "get me the orange juice"),
            moved({{"the orange juice", "the desk"}}));
  EXPECT_EQ(offline("common_words", "put the cup on the table"), moved({{"the cup", "the table"}}));
  EXPECT_EQ(offline("common_words", "put the box in the fridge"),
            moved({{"the box", "the fridge"}}));
  EXPECT_EQ(offline("common_words", "take the glass"), "1. Pick up the glass.\n");
  // The shipped scenes: the box is not the box of cookies; "can" asks, it names no ball.
  EXPECT_EQ(offline("household_service", "can you bring me the box"),
            moved({{"the box", "the top of the desk"}}));
  EXPECT_NE(offline("cargo_sorting", "can you put the ball on layer 2").find("QUESTION: Which one"),
            std::string::npos);
  EXPECT_EQ(offline("cargo_sorting", "can you put the green ball on layer 1"),
            moved({{"the green ball", "layer 1"}}));
  EXPECT_EQ(offline("common_words", "bring the light to the counter"),
            moved({{"the light", "the counter"}}));
}

TEST(OfflineStepWriter, DoesSeveralThingsInTurn) {
  EXPECT_EQ(offline("cargo_sorting", "put the red block and the blue block on layer 2"),
            moved({{"the red block", "layer 2"}, {"the blue block", "layer 2"}}));
  EXPECT_EQ(offline("household_service", "bring me the milk and the juice"),
            moved({{"the milk", "the top of the desk"}, {"the juice", "the top of the desk"}}));
  EXPECT_EQ(offline("household_service", "put the milk on the table and the coke on the bar"),
            moved({{"the milk", "the table"}, {"the coke", "the bar"}}));
  EXPECT_EQ(
      offline("common_words", "put the cup, the glass and the can on the table"),
      moved({{"the cup", "the table"}, {"the glass", "the table"}, {"the can", "the table"}}));
  EXPECT_EQ(offline("household_service", "open the fridge and bring me the milk"),
            "1. Open the fridge.\n2. Pick up the milk.\n3. Place it on the top of the desk.\n");
  EXPECT_EQ(offline("household_service", "go to the kitchen and then open the fridge"),
            "1. Go to the kitchen.\n2. Open the fridge.\n");
  // "it": the last object the request before moved, written once.
  EXPECT_EQ(offline("household_service", "grab the milk and put it on the table"),
            moved({{"the milk", "the table"}}));
  EXPECT_EQ(offline("cargo_sorting",
                    "Hey robot, grab the green block and put it on layer 2, then put the red "
                    "cylinder on position 5 of layer 1."),
            moved({{"the green block", "layer 2"}, {"the red cylinder", "position 5 of layer 1"}}));
  EXPECT_EQ(offline("household_service", "open the fridge and bring it to me"),
            "QUESTION: The map has nothing called 'it': which object or place do you mean?");
  // One slot holds one object; one hand holds one object.
  EXPECT_EQ(offline("common_words", "put the cup and the glass on the lamp spot"),
            "QUESTION: Only one object fits on lamp spot: which of the cup and the glass should go "
            "there, and where should the others go?");
  EXPECT_EQ(offline("household_service", "take the milk and the juice"),
            "QUESTION: Where should the milk and the juice go?");
  EXPECT_EQ(offline("household_service", "put the milk on the table and the juice"),
            "QUESTION: Where should the juice go?");
}

TEST(OfflineStepWriter, ReadsPlacesNamedWithWhatTheyArePartOf) {
  EXPECT_EQ(offline("household_service", "Take the box of cookies to the kitchen counter."),
            moved({{"the box of cookies", "the counter"}}));
  EXPECT_EQ(offline("household_service", "Please put the green block on layer 3 of the shelf."),
            moved({{"the green block", "layer 3"}}));
  EXPECT_EQ(offline("household_service", "head over to the living room table, plz"),
            "1. Go to the table.\n");
  // Only what the map has there: the table is not in the kitchen.
  EXPECT_NE(
      offline("household_service", "put the milk on the kitchen table").find("nothing called"),
      std::string::npos);
}

TEST(OfflineStepWriter, PassesOverWhatAsksNothingBesideARequest) {
  EXPECT_EQ(offline("household_service", "I'm hungry, can you get me the bread?"),
            moved({{"the bread", "the top of the desk"}}));
  EXPECT_EQ(offline("household_service", "Snack time! Bring me the cookie and the candy, thanks!"),
            moved({{"the cookie", "the top of the desk"}, {"the candy", "the top of the desk"}}));
  // What names something of the map may matter: asked about, not passed over.
  EXPECT_NE(offline("household_service", "my desk is empty, could I have a coke?")
                .find("QUESTION: Without a language model"),
            std::string::npos);
}

TEST(OfflineStepWriter, AsksWhatItCannotTell) {
  EXPECT_NE(offline("household_service", "I am hungry").find("QUESTION: Without a language model"),
            std::string::npos);
  EXPECT_NE(offline("cargo_sorting", "put the block on layer 2").find("QUESTION: Which one"),
            std::string::npos);
  EXPECT_NE(offline("household_service", "bring me the banana").find("nothing called 'the banana'"),
            std::string::npos);
  EXPECT_NE(offline("household_service", "bring me the milk and the banana")
                .find("nothing called 'the banana'"),
            std::string::npos);
  EXPECT_NE(offline("household_service", "open the fridge and eat the cake").find("nothing called"),
            std::string::npos);
  // "bring me" has no place in a scene without a user place: where to is asked.
  EXPECT_NE(offline("cargo_sorting", "bring me object 3").find("QUESTION: Where should"),
            std::string::npos);
}

TEST(OfflineStepWriter, ABadWordFileIsAnInputError) {
  const fs::path p = scratch("offline.yaml");
  std::ofstream(p) << "politeness: [please]\njoiners: [\",\"]\nsentence_ends: [\".\"]\n";
  try {
    OfflineStepWriter(p.string(), keywords().grounding_words(), {});
    ADD_FAILURE() << "accepted a file without destination_words";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'destination_words' must be a list"), std::string::npos)
        << e.what();
  }
  std::ofstream(p) << "politeness: [please]\njoiners: [\"as well as\"]\nsentence_ends: [\".\"]\n";
  try {
    OfflineStepWriter(p.string(), keywords().grounding_words(), {});
    ADD_FAILURE() << "accepted a joiner of three words";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(":2: 'joiners' must be single words"), std::string::npos)
        << e.what();
  }
}

// --- the offline writer's steps, read back by the parser -----------------------------------

const parser::Parser& steps_parser() {
  static const parser::Parser p(parser::Tagger::load(data("models/parser")),
                                parser::KeywordParser(data("parser/keywords.yaml")));
  return p;
}

// The goals the parser reads from the steps the offline writer gives, "A(x); B(y, z)".
std::string round_trip(const std::string& scene_name, const std::string& request) {
  const map::SemanticMap& m = scene(scene_name);
  static std::map<std::string, atl::Library> libraries;
  const std::string kind = map::to_string(m.robot.kind);
  if (!libraries.count(kind))
    libraries.emplace(kind, atl::load_library(data("atl/" + kind + ".yaml")));
  const std::string steps = offline(scene_name, request);
  const parser::ParseResult r = steps_parser().parse(steps, m, libraries.at(kind));
  std::string goals;
  for (const auto& e : r.errors) goals += "error: " + e + "; ";
  for (const auto& g : r.goals) goals += (goals.empty() ? "" : "; ") + g.condition.text();
  return goals;
}

TEST(OfflineStepWriter, TheParserReadsItsStepsBackAsTheIntendedGoals) {
  for (const auto& [scene_name, request, goals] :
       std::vector<std::tuple<std::string, std::string, std::string>>{
           {"cargo_sorting", "put the red block and the blue block on layer 2",
            "On(object_5, layer_2); On(object_10, layer_2)"},
           {"household_service", "bring me the milk and the juice, please",
            "On(milk, desk_top); On(juice, desk_top)"},
           {"household_service", "open the fridge and bring me the milk",
            "Open(fridge); On(milk, desk_top)"},
           {"household_service", "I'm at the table, could you bring me the coke",
            "On(coke, table)"},
           {"household_service", "bring me the milk, I'm in the kitchen", "On(milk, kitchen)"},
           {"household_service", "put the milk please on the table and the coke on the bar",
            "On(milk, table); On(coke, bar)"},
           {"household_service", "Would you bring the nut and the potato chips over to me?",
            "On(nut, desk_top); On(potato_chips, desk_top)"},
           {"cargo_sorting",
            "grab the green block and put it on layer 2, then put the red cylinder on position 5 "
            "of layer 1",
            "On(object_1, layer_2); On(object_2, position_15)"},
           {"common_words", "can I have the orange", "On(orange, desk)"},
           {"common_words", "put the glass and the orange on the table, thanks",
            "On(glass, table); On(orange, table)"},
           {"common_words", "hey robot, bring me the light and the orange juice please",
            "On(light, desk); On(orange_juice, desk)"},
           {"common_words", "I'm in the kitchen, get me the box", "On(box, kitchen)"},
           {"common_words", "take the glass", "Holding(glass)"},
       })
    EXPECT_EQ(round_trip(scene_name, request), goals) << request;
}

// --- the loop: filter, check, repair once, ask once ----------------------------------------

// A model that answers from a script and keeps what it was sent.
class ScriptedModel : public LanguageModel {
 public:
  explicit ScriptedModel(Strings answers) : answers_(std::move(answers)) {}
  std::string reply(const Chat& chat) override {
    chats.push_back(chat);
    if (chats.size() > answers_.size()) throw ModelError("script ran out");
    return answers_[chats.size() - 1];
  }
  std::string describe() const override { return "scripted"; }
  std::vector<Chat> chats;

 private:
  Strings answers_;
};

// Steps with "banana" in them have a problem.
ReasonHooks hooks(std::optional<std::string> user_answer = std::nullopt) {
  ReasonHooks h;
  h.check = [](const std::string& steps) -> std::optional<std::string> {
    if (steps.find("banana") != std::string::npos) return "the map has nothing called 'banana'";
    return std::nullopt;
  };
  h.ask = [user_answer](const std::string&) { return user_answer; };
  return h;
}

TEST(Reasoner, ChatterIsFilteredAway) {
  ScriptedModel model(
      {"Of course! Here you go:\n1. Grab the milk.\n2. Put it on the desk.\nEnjoy!"});
  ModelStepWriter writer(model, load_prompts(data("prompts")));
  const Reasoning r =
      reason(writer, make_filter(), "milk please", scene("household_service"), hooks());
  EXPECT_FALSE(r.failure);
  EXPECT_EQ(r.steps, (Strings{"Grab the milk.", "Put it on the desk."}));
}

TEST(Reasoner, BadStepsAreReAskedOnceWithTheProblem) {
  ScriptedModel model({"1. Grab the banana.", "1. Grab the milk."});
  ModelStepWriter writer(model, load_prompts(data("prompts")));
  const Reasoning r = reason(writer, make_filter(), "snack", scene("household_service"), hooks());
  EXPECT_EQ(r.steps, Strings{"Grab the milk."});
  ASSERT_EQ(model.chats.size(), 2u);
  const auto& second = model.chats[1].messages;
  EXPECT_EQ(second[second.size() - 2].content, "1. Grab the banana.");
  EXPECT_NE(second.back().content.find("nothing called 'banana'"), std::string::npos);

  ScriptedModel stubborn({"1. Grab the banana.", "1. Take the banana."});
  ModelStepWriter again(stubborn, load_prompts(data("prompts")));
  const Reasoning failed =
      reason(again, make_filter(), "snack", scene("household_service"), hooks());
  ASSERT_TRUE(failed.failure);
  EXPECT_NE(failed.failure->find("after one repair"), std::string::npos);
  EXPECT_EQ(stubborn.chats.size(), 2u);
}

TEST(Reasoner, AnUnclearRequestAsksTheUserOnceOrFailsWithTheQuestion) {
  ScriptedModel model({"QUESTION: Which snack would you like?", "1. Grab the candy."});
  ModelStepWriter writer(model, load_prompts(data("prompts")));
  const Reasoning r =
      reason(writer, make_filter(), "I am hungry", scene("household_service"), hooks("the candy"));
  EXPECT_EQ(r.steps, Strings{"Grab the candy."});
  EXPECT_EQ(model.chats[1].messages.back().content, "the candy");

  ScriptedModel asks({"QUESTION: Which snack would you like?"});
  ModelStepWriter no_one(asks, load_prompts(data("prompts")));
  const Reasoning failed =
      reason(no_one, make_filter(), "I am hungry", scene("household_service"), hooks(std::nullopt));
  ASSERT_TRUE(failed.failure);
  EXPECT_EQ(*failed.failure, "the request is unclear: Which snack would you like?");
}

TEST(Reasoner, TheOfflineWriterTakesTheUsersAnswerAsTheRequest) {
  OfflineStepWriter writer = offline_writer();
  const Reasoning r = reason(writer, make_filter(), "I am hungry", scene("household_service"),
                             hooks("bring me the chocolate"));
  EXPECT_EQ(r.steps, (Strings{"Pick up the chocolate.", "Place it on the top of the desk."}));
}

TEST(Reasoner, AnAnswerSayingWhereTheUserIsCompletesTheOfflineRequest) {
  OfflineStepWriter writer = offline_writer();
  const Reasoning r = reason(writer, make_filter(), "bring me the yellow block",
                             scene("cargo_sorting"), hooks("I'm at the table"));
  EXPECT_EQ(r.notes.size(), 1u);
  EXPECT_EQ(r.steps, (Strings{"Pick up the yellow block.", "Place it on the table."}));
}

}  // namespace
}  // namespace llmbt::reasoning
