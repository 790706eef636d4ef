#include "llmbt/reasoning/openai_client.hpp"

#include <curl/curl.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <thread>

#include "../common/text.hpp"

namespace llmbt::reasoning {
namespace {

using Clock = std::chrono::steady_clock;
constexpr std::size_t kMaxReplyBytes = 8u << 20;

std::string env(const char* name) {
  const char* value = std::getenv(name);
  return value ? value : "";
}

struct Response {
  long status = 0;
  std::string body;
  std::optional<double> retry_after;  // seconds
  bool too_large = false;
};

std::size_t on_body(char* data, std::size_t size, std::size_t n, void* user) {
  auto* r = static_cast<Response*>(user);
  if (r->body.size() + size * n > kMaxReplyBytes) {
    r->too_large = true;
    return 0;  // makes curl stop with CURLE_WRITE_ERROR
  }
  r->body.append(data, size * n);
  return size * n;
}

std::size_t on_header(char* data, std::size_t size, std::size_t n, void* user) {
  const std::string line(data, size * n);
  const std::string name = "retry-after:";
  if (detail::lower(line.substr(0, std::min(line.size(), name.size()))) == name) {
    char* end = nullptr;
    const double seconds = std::strtod(line.c_str() + name.size(), &end);
    // An HTTP date instead of seconds is not parsed: the client's own backoff applies.
    if (end != line.c_str() + name.size() && std::isfinite(seconds) && seconds >= 0)
      static_cast<Response*>(user)->retry_after = seconds;
  }
  return size * n;
}

// One line of what the server said about an error, with the key blanked if it echoes it.
std::string server_message(const std::string& body, const std::string& key) {
  std::string message;
  try {
    const auto j = nlohmann::json::parse(body);
    if (j.contains("error")) {
      const auto& e = j["error"];
      message = e.is_string() ? e.get<std::string>()
                : e.is_object() && e.contains("message") && e["message"].is_string()
                    ? e["message"].get<std::string>()
                    : "";
    }
  } catch (const nlohmann::json::exception&) {
  }
  if (message.empty()) message = body.substr(0, body.find('\n'));
  if (message.size() > 200) message = message.substr(0, 200) + "...";
  if (!key.empty())
    for (std::size_t at; (at = message.find(key)) != std::string::npos;)
      message.replace(at, key.size(), "***");
  std::replace_if(
      message.begin(), message.end(), [](char c) { return c == '\r' || c == '\n'; }, ' ');
  return message;
}

// "0.3", "60", "300": seconds for a message.
std::string seconds_text(double seconds) {
  std::ostringstream out;
  out << std::setprecision(3) << seconds;
  return out.str();
}

struct CurlGlobal {
  CurlGlobal() { curl_global_init(CURL_GLOBAL_DEFAULT); }
  ~CurlGlobal() { curl_global_cleanup(); }
};

}  // namespace

ClientSettings settings_from_environment() {
  ClientSettings s;
  s.base_url = env("LLMBT_LLM_URL");
  s.model = env("LLMBT_LLM_MODEL");
  s.key = !env("LLMBT_LLM_KEY").empty() ? env("LLMBT_LLM_KEY") : env("OPENAI_API_KEY");
  if (s.base_url.empty())
    throw ModelError(
        "LLMBT_LLM_URL is not set: give the server's base URL (e.g. http://127.0.0.1:11434/v1 "
        "for Ollama), or use --llm offline");
  if (s.model.empty())
    throw ModelError("LLMBT_LLM_MODEL is not set: give the model's name on the server");
  return s;
}

OpenAIClient::OpenAIClient(ClientSettings settings) : settings_(std::move(settings)) {
  while (!settings_.base_url.empty() && settings_.base_url.back() == '/')
    settings_.base_url.pop_back();
  if (!settings_.sleep)
    settings_.sleep = [](std::chrono::milliseconds ms) { std::this_thread::sleep_for(ms); };
}

std::string OpenAIClient::describe() const {
  return "openai-compatible server at " + settings_.base_url + " (model " + settings_.model + ")";
}

std::string OpenAIClient::reply(const Chat& chat) {
  static CurlGlobal global;
  const std::string url = settings_.base_url + "/chat/completions";
  nlohmann::ordered_json request;
  request["model"] = chat.model.empty() ? settings_.model : chat.model;
  request["messages"] = nlohmann::ordered_json::array();
  for (const auto& m : chat.messages)
    request["messages"].push_back({{"role", m.role}, {"content", m.content}});
  request["temperature"] = chat.temperature;
  request["stream"] = false;
  const std::string body = request.dump();

  const auto deadline =
      Clock::now() + std::chrono::milliseconds(std::llround(settings_.deadline_seconds * 1000));
  auto ms_left = [&] {
    return std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
  };
  std::string last_fault;
  for (int attempt = 1; attempt <= settings_.attempts; ++attempt) {
    std::unique_ptr<CURL, decltype(&curl_easy_cleanup)> curl(curl_easy_init(), curl_easy_cleanup);
    if (!curl) throw ModelError("cannot start an HTTP request (libcurl)");
    curl_slist* headers = curl_slist_append(nullptr, "Content-Type: application/json");
    if (!settings_.key.empty())
      headers = curl_slist_append(headers, ("Authorization: Bearer " + settings_.key).c_str());
    std::unique_ptr<curl_slist, decltype(&curl_slist_free_all)> header_list(headers,
                                                                            curl_slist_free_all);
    Response response;
    const long timeout_ms = std::max<long>(
        1, std::min<long>(std::llround(settings_.timeout_seconds * 1000), ms_left()));
    curl_easy_setopt(curl.get(), CURLOPT_URL, url.c_str());
    curl_easy_setopt(curl.get(), CURLOPT_HTTPHEADER, headers);
    curl_easy_setopt(curl.get(), CURLOPT_POSTFIELDS, body.c_str());
    curl_easy_setopt(curl.get(), CURLOPT_POSTFIELDSIZE, static_cast<long>(body.size()));
    curl_easy_setopt(curl.get(), CURLOPT_TIMEOUT_MS, timeout_ms);
    curl_easy_setopt(curl.get(), CURLOPT_CONNECTTIMEOUT_MS, std::min<long>(timeout_ms, 10000));
    curl_easy_setopt(curl.get(), CURLOPT_NOSIGNAL, 1L);
    curl_easy_setopt(curl.get(), CURLOPT_WRITEFUNCTION, on_body);
    curl_easy_setopt(curl.get(), CURLOPT_WRITEDATA, &response);
    curl_easy_setopt(curl.get(), CURLOPT_HEADERFUNCTION, on_header);
    curl_easy_setopt(curl.get(), CURLOPT_HEADERDATA, &response);
    const CURLcode code = curl_easy_perform(curl.get());
    if (response.too_large) throw ModelError("the reply from " + url + " is larger than 8 MiB");
    if (code == CURLE_OPERATION_TIMEDOUT)
      throw ModelError("no reply from " + url + " within " + seconds_text(timeout_ms / 1000.0) +
                       " s (raise --llm-timeout for a slow model)");
    if (code != CURLE_OK)
      throw ModelError("cannot reach " + url + ": " + curl_easy_strerror(code) +
                       " (is the server running? see LLMBT_LLM_URL)");
    curl_easy_getinfo(curl.get(), CURLINFO_RESPONSE_CODE, &response.status);

    const long status = response.status;
    if (status == 200) {
      try {
        const auto j = nlohmann::json::parse(response.body);
        const auto& content = j.at("choices").at(0).at("message").at("content");
        if (!content.is_string()) throw ModelError("content is not text");
        return content.get<std::string>();
      } catch (const std::exception&) {
        throw ModelError("malformed reply from " + url +
                         ": not a chat completion (no choices[0].message.content text)");
      }
    }
    const std::string said = server_message(response.body, settings_.key);
    if (status == 401 || status == 403)
      throw ModelError("the server refused " +
                       std::string(settings_.key.empty() ? "a request without a key" : "the key") +
                       " (" + std::to_string(status) +
                       "): set OPENAI_API_KEY or LLMBT_LLM_KEY to a valid key");
    if (status == 404)
      throw ModelError("not found (404) at " + url + ": check LLMBT_LLM_URL and the model '" +
                       request["model"].get<std::string>() + "'" +
                       (said.empty() ? "" : " (" + said + ")"));
    if (status != 429 && status < 500)
      throw ModelError("the server answered " + std::to_string(status) + " at " + url +
                       (said.empty() ? "" : ": " + said));
    last_fault = std::to_string(status) + (said.empty() ? "" : " (" + said + ")");
    if (attempt == settings_.attempts) break;
    const double wait = std::min(
        settings_.max_wait_seconds,
        response.retry_after.value_or(settings_.backoff_seconds * std::pow(2.0, attempt - 1)));
    const auto wait_ms = std::chrono::milliseconds(std::llround(wait * 1000));
    if (wait_ms.count() >= ms_left())
      throw ModelError("the server answered " + last_fault + " and the next try would pass the " +
                       "overall bound of " + seconds_text(settings_.deadline_seconds) + " s");
    settings_.sleep(wait_ms);
  }
  throw ModelError("the server answered " + last_fault + " " + std::to_string(settings_.attempts) +
                   " times at " + url + "; giving up");
}

}  // namespace llmbt::reasoning
