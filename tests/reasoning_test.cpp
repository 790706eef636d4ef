// Reasoning: the text filter on answer shapes, the OpenAI-compatible client against a mock
// server on 127.0.0.1 (normal, 429, 500s, timeout, malformed, wrong key, 404, refused, a JSON
// answer and a refused response_format), record/replay, prompts, the JSON answer, the offline
// step writer, and the repair/question loop.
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
#include "llmbt/reasoning/json_answer.hpp"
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
std::string contents(const fs::path& p) {
  std::ifstream in(p);
  return std::string((std::istreambuf_iterator<char>(in)), {});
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
Chat hello() { return Chat{"", {{"user", "Put the milk on the desk."}}, 0, std::nullopt}; }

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
  EXPECT_EQ(client.reply(hello()).content, "1. Pick up the milk.");
  EXPECT_EQ(seen["model"], "test-model");
  EXPECT_EQ(seen["messages"][0]["role"], "user");
  EXPECT_EQ(seen["messages"][0]["content"], "Put the milk on the desk.");
  EXPECT_EQ(seen["temperature"], 0);
  EXPECT_EQ(auth, "Bearer sk-secret-123");
  EXPECT_EQ(client.describe().find("sk-secret"), std::string::npos);
}

// Found by a tester's campaign: a query in the base URL took the path inside it.
TEST(OpenAIClient, AQueryInTheBaseUrlStaysAfterThePath) {
  std::string path, token;
  MockLlmServer server([&](const httplib::Request& req, httplib::Response& res) {
    path = req.path;
    token = req.has_param("token") ? req.get_param_value("token") : "";
    res.set_content(MockLlmServer::completion("ok"), "application/json");
  });
  ClientSettings s = settings_for(server);
  s.base_url += "/?token=t1";
  OpenAIClient client(s);
  EXPECT_EQ(client.reply(hello()).content, "ok");
  EXPECT_EQ(path, "/v1/chat/completions");
  EXPECT_EQ(token, "t1");
  EXPECT_EQ(client.describe().find("t1"), std::string::npos);  // shown as ?***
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
  EXPECT_EQ(client.reply(hello()).content, "ok");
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

Chat hello_json() {
  Chat chat = hello();
  chat.json = steps_format();
  return chat;
}

TEST(OpenAIClient, AJsonChatAsksForTheSchemaAndATextChatDoesNot) {
  nlohmann::json seen;
  MockLlmServer server([&](const httplib::Request& req, httplib::Response& res) {
    seen = nlohmann::json::parse(req.body);
    res.set_content(MockLlmServer::completion(R"({"steps":["Pick up the milk."],"question":""})"),
                    "application/json");
  });
  OpenAIClient client(settings_for(server));
  const Reply reply = client.reply(hello_json());
  EXPECT_EQ(reply.content, R"({"steps":["Pick up the milk."],"question":""})");
  EXPECT_FALSE(reply.note);
  const auto& format = seen["response_format"];
  EXPECT_EQ(format["type"], "json_schema");
  EXPECT_EQ(format["json_schema"]["name"], "descriptive_steps");
  EXPECT_EQ(format["json_schema"]["strict"], true);
  const auto& schema = format["json_schema"]["schema"];
  EXPECT_EQ(schema, nlohmann::json::parse(steps_format().schema));
  // What OpenAI's strict mode takes: an object, every property required, no other property.
  EXPECT_EQ(schema["type"], "object");
  EXPECT_EQ(schema["required"], (nlohmann::json{"steps", "question"}));
  EXPECT_EQ(schema["additionalProperties"], false);
  EXPECT_EQ(schema["properties"]["steps"]["items"]["type"], "string");

  client.reply(hello());
  EXPECT_FALSE(seen.contains("response_format")) << seen.dump();
}

TEST(OpenAIClient, ARefusedResponseFormatIsAskedOnceMoreWithoutIt) {
  const std::vector<std::pair<int, std::string>> refusals{
      {400, "response_format is not supported"},
      {422, "unknown field: json_schema"},
      {500, "response_format type must be one of \"text\" or \"json_object\""}};
  for (const auto& [status, message] : refusals) {
    std::vector<bool> with_format;
    MockLlmServer server([&](const httplib::Request& req, httplib::Response& res) {
      with_format.push_back(nlohmann::json::parse(req.body).contains("response_format"));
      if (with_format.back()) {
        res.status = status;
        res.set_content(nlohmann::json{{"error", {{"message", message}}}}.dump(),
                        "application/json");
      } else {
        res.set_content(MockLlmServer::completion("1. Pick up the milk."), "application/json");
      }
    });
    std::vector<long> waits;
    OpenAIClient client(settings_for(server, &waits));
    const Reply reply = client.reply(hello_json());
    EXPECT_EQ(reply.content, "1. Pick up the milk.") << status;
    EXPECT_EQ(with_format, (std::vector<bool>{true, false})) << status;
    EXPECT_TRUE(waits.empty()) << status << ": a refusal is not retried as a fault";
    ASSERT_TRUE(reply.note) << status;
    EXPECT_EQ(*reply.note, "the server refused response_format (" + std::to_string(status) + ": " +
                               message + "): asked again without it");
  }
}

TEST(OpenAIClient, TheFallbackIsOnceAndOnlyForARefusedFormat) {
  MockLlmServer server([](const httplib::Request&, httplib::Response& res) {
    res.status = 400;
    res.set_content(R"({"error":{"message":"response_format is not supported"}})",
                    "application/json");
  });
  OpenAIClient client(settings_for(server));
  try {
    client.reply(hello_json());
    ADD_FAILURE() << "a second 400 was taken";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("answered 400"), std::string::npos) << e.what();
  }
  EXPECT_EQ(server.requests(), 2);

  MockLlmServer other([](const httplib::Request&, httplib::Response& res) {
    res.status = 400;
    res.set_content(R"({"error":{"message":"messages must not be empty"}})", "application/json");
  });
  OpenAIClient plain(settings_for(other));
  EXPECT_THROW(plain.reply(hello_json()), ModelError);
  EXPECT_EQ(other.requests(), 1);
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
    EXPECT_EQ(recording.reply(hello()).content, "answer to Put the milk on the desk.");
  }
  const std::string recorded = contents(file);
  EXPECT_EQ(recorded.find("sk-secret"), std::string::npos) << recorded;
  EXPECT_EQ(recorded.find("127.0.0.1"), std::string::npos) << recorded;

  ReplayModel replay(file.string());
  EXPECT_EQ(replay.reply(hello()).content, "answer to Put the milk on the desk.");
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

TEST(RecordReplay, AJsonChatIsKeyedApartAndItsNoteIsReplayed) {
  EXPECT_NE(chat_key(hello()), chat_key(hello_json()));
  const fs::path file = scratch("record_json.jsonl");
  {
    MockLlmServer server([](const httplib::Request& req, httplib::Response& res) {
      if (nlohmann::json::parse(req.body).contains("response_format")) {
        res.status = 400;
        res.set_content(R"({"error":{"message":"response_format is not supported"}})",
                        "application/json");
      } else {
        res.set_content(MockLlmServer::completion("1. Pick up the milk."), "application/json");
      }
    });
    OpenAIClient client(settings_for(server));
    RecordingModel recording(client, file.string());
    recording.reply(hello_json());
  }
  const std::string recorded = contents(file);
  EXPECT_NE(recorded.find(R"("json_schema":{"name":"descriptive_steps")"), std::string::npos)
      << recorded;
  EXPECT_EQ(recorded.find("sk-secret"), std::string::npos) << recorded;
  ReplayModel replay(file.string());
  const Reply again = replay.reply(hello_json());
  EXPECT_EQ(again.content, "1. Pick up the milk.");
  ASSERT_TRUE(again.note);
  EXPECT_NE(again.note->find("refused response_format"), std::string::npos);
  EXPECT_THROW(replay.reply(hello()), ModelError);  // a text chat is not the JSON one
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

// --- the JSON answer -----------------------------------------------------------------------

// The steps, or "?" and the question, of a JSON answer; "(not it)" when it is not the object.
std::string read_json(const std::string& answer) {
  const auto read = read_json_answer(answer, make_filter());
  if (!read) return "(not it)";
  return read->question ? "? " + *read->question : numbered(read->steps);
}

TEST(JsonAnswer, GivesTheStepsOrTheQuestionOfTheObject) {
  EXPECT_EQ(read_json(R"({"steps": ["Go to the kitchen.", "Open the fridge."], "question": ""})"),
            "1. Go to the kitchen.\n2. Open the fridge.\n");
  EXPECT_EQ(read_json(R"({"steps": [], "question": "Which block do you mean?"})"),
            "? Which block do you mean?");
  EXPECT_EQ(read_json(R"({"steps": ["Go to the kitchen."], "question": "Which one?"})"),
            "? Which one?");
  EXPECT_EQ(read_json(R"({"question": "Which one?", "reason": "two blocks"})"), "? Which one?");
  // A fence around it, a step over two lines, an empty one; the model's own markers and notes.
  EXPECT_EQ(read_json("```json\n{\"steps\": [\"Pick up\\nthe milk.\", \" \"]}\n```"),
            "1. Pick up the milk.\n");
  EXPECT_EQ(read_json(R"({"steps": ["1. Go to the kitchen.", "Step 2: **Open** the fridge.",
                                    "- Pick up the juice.", "Note: it is cold."]})"),
            "1. Go to the kitchen.\n2. Open the fridge.\n3. Pick up the juice.\n");
}

TEST(JsonAnswer, AnythingElseIsNotIt) {
  for (const std::string answer :
       {"1. Pick up the milk.", "", "```\n```", R"(["Pick up the milk."])", R"({"plan": []})",
        R"({"steps": "Pick up the milk."})", R"({"steps": [1, 2]})", R"({"question": null})",
        R"({"steps": ["Pick up the milk."])"})
    EXPECT_EQ(read_json(answer), "(not it)") << answer;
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
  return offline_writer().answer({request, {}}, scene(scene_name)).text;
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
  // ... with the commas around it, and "too" at the end.
  EXPECT_EQ(offline("household_service", "Take the bread, if you can, to position 9 of the table."),
            moved({{"the bread", "position 9 of the table"}}));
  EXPECT_EQ(
      offline("cargo_sorting", "put the red block on layer 2 and the blue ball on layer 2 too"),
      moved({{"the red block", "layer 2"}, {"the blue ball", "layer 2"}}));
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
  // At a piece of furniture with one surface: on that surface, as users.yaml's places are.
  EXPECT_EQ(offline("household_service", "I'm at the desk, bring me the milk"),
            moved({{"the milk", "the top of the desk"}}));
  EXPECT_EQ(offline("household_service", "bring me the milk, I\u2019m in the kitchen"),
            moved({{"the milk", "the kitchen"}}));
  EXPECT_EQ(offline("household_service", "I'm in the kitchen bring me the milk"),
            moved({{"the milk", "the kitchen"}}));
  EXPECT_EQ(offline("household_service", "bring me the milk I am at the desk"),
            moved({{"the milk", "the top of the desk"}}));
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
           // Names the tagger has never seen, found by keyword parsing in the map.
           {"common_words", "can you bring me the can", "On(can, desk)"},
           {"common_words", "put the soda can and the cup on the table",
            "On(soda_can, table); On(cup, table)"},
           {"common_words", "I'm at the table, bring me the toy robot", "On(toy_robot, table)"},
       })
    EXPECT_EQ(round_trip(scene_name, request), goals) << request;
}

// --- the loop: filter, check, repair once, ask once ----------------------------------------

// A model that answers from a script and keeps what it was sent.
class ScriptedModel : public LanguageModel {
 public:
  explicit ScriptedModel(Strings answers) : answers_(std::move(answers)) {}
  Reply reply(const Chat& chat) override {
    chats.push_back(chat);
    if (chats.size() > answers_.size()) throw ModelError("script ran out");
    return {answers_[chats.size() - 1], std::nullopt};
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

TEST(Reasoner, AJsonWriterAsksForTheObjectAndTheTextWriterDoesNot) {
  const Prompts prompts = load_prompts(data("prompts"));
  ScriptedModel model(Strings{});
  const Conversation c{"milk please", {}};
  const Chat text = ModelStepWriter(model, prompts).chat(c, scene("household_service"));
  EXPECT_FALSE(text.json);
  EXPECT_EQ(text.messages.front().content, prompts.system);
  const Chat json =
      ModelStepWriter(model, prompts, AnswerFormat::Json).chat(c, scene("household_service"));
  ASSERT_TRUE(json.json);
  EXPECT_EQ(json.json->name, "descriptive_steps");
  EXPECT_EQ(json.messages.front().content, prompts.system + "\n" + prompts.json_answer);
  EXPECT_NE(prompts.json_answer.find("\"steps\""), std::string::npos);
  EXPECT_EQ(json.messages.size(), text.messages.size());
}

// What `reason` makes of one answer of a JSON writer.
Reasoning reason_json(const Strings& answers) {
  ScriptedModel model(answers);
  ModelStepWriter writer(model, load_prompts(data("prompts")), AnswerFormat::Json);
  return reason(writer, make_filter(), "milk please", scene("household_service"), hooks());
}

TEST(Reasoner, JsonStepsOrAJsonQuestionAreReadAsTheirText) {
  const Reasoning steps =
      reason_json({R"({"steps": ["Grab the milk.", "Put it on the desk."], "question": ""})"});
  EXPECT_FALSE(steps.failure);
  EXPECT_EQ(steps.steps, (Strings{"Grab the milk.", "Put it on the desk."}));
  EXPECT_TRUE(steps.notes.empty());
  EXPECT_EQ(steps.answers.front().front(), '{');  // the record keeps the answer as given

  const Reasoning question = reason_json({R"({"steps": [], "question": "Which milk?"})"});
  ASSERT_TRUE(question.failure);
  EXPECT_EQ(*question.failure, "the request is unclear: Which milk?");

  const Reasoning fenced =
      reason_json({"```json\n{\"steps\": [\"Grab the milk.\"], \"question\": \"\"}\n```"});
  EXPECT_EQ(fenced.steps, Strings{"Grab the milk."});
  EXPECT_TRUE(fenced.notes.empty());
}

TEST(Reasoner, AJsonAnswerThatIsNotTheObjectIsReadAsText) {
  const Reasoning r =
      reason_json({"Sure! Here you go:\n1. Grab the milk.\n2. Put it on the desk."});
  EXPECT_FALSE(r.failure);
  EXPECT_EQ(r.steps, (Strings{"Grab the milk.", "Put it on the desk."}));
  EXPECT_EQ(r.notes, Strings{"the answer is not the JSON object asked for: read as text"});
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
