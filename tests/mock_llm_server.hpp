#pragma once
// An OpenAI-compatible chat-completions server on 127.0.0.1 (cpp-httplib) for the tests: each
// request to /v1/chat/completions is answered by the test's handler, in a thread of its own.
//
//   MockLlmServer server([](const Request& req, Response& res) {
//     res.set_content(MockLlmServer::completion("1. Pick up the milk."), "application/json");
//   });
//   settings.base_url = server.url();   // http://127.0.0.1:PORT/v1
#include <httplib.h>

#include <atomic>
#include <condition_variable>
#include <cstdlib>
#include <functional>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

namespace llmbt_test {

// No model server settings from the machine running the tests: each test sets its own.
inline void clear_llm_environment() {
  for (const char* v : {"LLMBT_LLM_URL", "LLMBT_LLM_MODEL", "OPENAI_API_KEY", "LLMBT_LLM_KEY"})
    unsetenv(v);
}

class MockLlmServer {
 public:
  using Handler = std::function<void(const httplib::Request&, httplib::Response&)>;

  explicit MockLlmServer(Handler handler) : handler_(std::move(handler)) {
    server_.Post("/v1/chat/completions",
                 [this](const httplib::Request& req, httplib::Response& res) {
                   ++requests_;
                   handler_(req, res);
                 });
    // Bound and listening before the thread starts: a client can connect at once.
    port_ = server_.bind_to_any_port("127.0.0.1");
    thread_ = std::thread([this] { server_.listen_after_bind(); });
    // stop() only ends a server whose accept loop has started: wait for it (bounded).
    for (long i = 0; i < 100'000'000 && !server_.is_running(); ++i) std::this_thread::yield();
  }
  ~MockLlmServer() {
    release();
    server_.stop();
    thread_.join();
  }
  MockLlmServer(const MockLlmServer&) = delete;
  MockLlmServer& operator=(const MockLlmServer&) = delete;

  std::string url() const { return "http://127.0.0.1:" + std::to_string(port_) + "/v1"; }
  int requests() const { return requests_; }

  // A handler that must not answer in time waits here until the test is done with it
  // (bounded, so a broken test cannot hang).
  void hold() {
    std::unique_lock lock(mutex_);
    released_cv_.wait_for(lock, std::chrono::seconds(10), [this] { return released_; });
  }
  void release() {
    {
      std::lock_guard lock(mutex_);
      released_ = true;
    }
    released_cv_.notify_all();
  }

  // The body of a chat completion whose answer is `content`.
  static std::string completion(const std::string& content) {
    return nlohmann::json{{"id", "chatcmpl-test"},
                          {"object", "chat.completion"},
                          {"choices",
                           {{{"index", 0},
                             {"message", {{"role", "assistant"}, {"content", content}}},
                             {"finish_reason", "stop"}}}}}
        .dump();
  }

 private:
  Handler handler_;
  httplib::Server server_;
  int port_ = 0;
  std::thread thread_;
  std::atomic<int> requests_{0};
  std::mutex mutex_;
  std::condition_variable released_cv_;
  bool released_ = false;
};

}  // namespace llmbt_test
