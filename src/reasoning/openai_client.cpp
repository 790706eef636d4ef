#include "llmbt/reasoning/openai_client.hpp"

#include <curl/curl.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <initializer_list>
#include <iomanip>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string_view>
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

// `text` with every copy of the key replaced by ***: whatever a server sends back (an echo of
// the request's header, an error that quotes it) never reaches an answer, a message or a file.
std::string redacted(std::string text, const std::string& key) {
  if (key.empty()) return text;
  for (std::size_t at; (at = text.find(key)) != std::string::npos;)
    text.replace(at, key.size(), "***");
  return text;
}

// The URL as llmbt prints it: credentials in it ("http://user:secret@host", "?api_key=...",
// a "#fragment", the key anywhere) replaced by ***.
std::string shown_url(const std::string& url, const std::string& key) {
  std::string out = redacted(url, key);
  const std::size_t scheme = out.find("://");
  const std::size_t host = scheme == std::string::npos ? 0 : scheme + 3;
  const std::size_t path = out.find('/', host);
  const std::size_t at = out.rfind('@', path == std::string::npos ? out.size() : path);
  if (at != std::string::npos && at >= host) out.replace(host, at - host, "***");
  if (const std::size_t query = out.find_first_of("?#"); query != std::string::npos)
    out.replace(query + 1, std::string::npos, "***");
  return out;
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
  message = redacted(std::move(message), key);  // before the cut: no part of the key is left
  if (message.size() > 200) message = message.substr(0, 200) + "...";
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

long ms_left(Clock::time_point deadline) {
  return static_cast<long>(
      std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count());
}

nlohmann::ordered_json request_json(const Chat& chat, const std::string& model) {
  nlohmann::ordered_json request;
  request["model"] = chat.model.empty() ? model : chat.model;
  request["messages"] = nlohmann::ordered_json::array();
  for (const auto& m : chat.messages)
    request["messages"].push_back({{"role", m.role}, {"content", m.content}});
  request["temperature"] = chat.temperature;
  request["stream"] = false;
  if (chat.json)
    request["response_format"] = {{"type", "json_schema"},
                                  {"json_schema",
                                   {{"name", chat.json->name},
                                    {"strict", true},
                                    {"schema", nlohmann::ordered_json::parse(chat.json->schema)}}}};
  return request;
}

// Whether the server refused response_format rather than the chat: a 400 or 422 that names a
// format ("response_format" included) or says "not supported", or a 5xx that names the field
// (some llama.cpp builds answer 500 "response_format type must be ... json_object").
bool refuses_format(long status, const std::string& said) {
  const std::string s = detail::lower(said);
  auto says = [&](std::initializer_list<std::string_view> words) {
    return std::any_of(words.begin(), words.end(),
                       [&](std::string_view w) { return s.find(w) != std::string::npos; });
  };
  if (status == 400 || status == 422) return says({"format", "json_schema", "not supported"});
  return status >= 500 && says({"response_format", "json_schema"});
}

// One POST; ModelError for a reply too large, a timeout or no connection.
Response perform(const ClientSettings& settings, const std::string& url, const std::string& body,
                 long timeout_ms) {
  std::unique_ptr<CURL, decltype(&curl_easy_cleanup)> curl(curl_easy_init(), curl_easy_cleanup);
  if (!curl) throw ModelError("cannot start an HTTP request (libcurl)");
  curl_slist* headers = curl_slist_append(nullptr, "Content-Type: application/json");
  if (!settings.key.empty())
    headers = curl_slist_append(headers, ("Authorization: Bearer " + settings.key).c_str());
  std::unique_ptr<curl_slist, decltype(&curl_slist_free_all)> header_list(headers,
                                                                          curl_slist_free_all);
  Response response;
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
  const std::string shown = shown_url(url, settings.key);
  if (response.too_large) throw ModelError("the reply from " + shown + " is larger than 8 MiB");
  if (code == CURLE_OPERATION_TIMEDOUT)
    throw ModelError("no reply from " + shown + " within " + seconds_text(timeout_ms / 1000.0) +
                     " s (raise --llm-timeout for a slow model)");
  if (code != CURLE_OK)
    throw ModelError("cannot reach " + shown + ": " + curl_easy_strerror(code) +
                     " (is the server running? see LLMBT_LLM_URL)");
  curl_easy_getinfo(curl.get(), CURLINFO_RESPONSE_CODE, &response.status);
  return response;
}

// POSTs `body` until an answer that is not retried: 429 and 5xx are tried `attempts` times
// (a 5xx refusing response_format, when `json`, is not). ModelError past the tries or the
// deadline.
Response post(const ClientSettings& settings, const std::string& url, const std::string& body,
              Clock::time_point deadline, bool json) {
  std::string last_fault;
  for (int attempt = 1; attempt <= settings.attempts; ++attempt) {
    const long timeout_ms = std::max<long>(
        1, std::min<long>(std::llround(settings.timeout_seconds * 1000), ms_left(deadline)));
    Response response = perform(settings, url, body, timeout_ms);
    const long status = response.status;
    if (status != 429 && status < 500) return response;
    const std::string said = server_message(response.body, settings.key);
    if (json && refuses_format(status, said)) return response;
    last_fault = std::to_string(status) + (said.empty() ? "" : " (" + said + ")");
    if (attempt == settings.attempts) break;
    const double wait = std::min(
        settings.max_wait_seconds,
        response.retry_after.value_or(settings.backoff_seconds * std::pow(2.0, attempt - 1)));
    const auto wait_ms = std::chrono::milliseconds(std::llround(wait * 1000));
    if (wait_ms.count() >= ms_left(deadline))
      throw ModelError("the server answered " + last_fault + " and the next try would pass the " +
                       "overall bound of " + seconds_text(settings.deadline_seconds) + " s");
    settings.sleep(wait_ms);
  }
  throw ModelError("the server answered " + last_fault + " " + std::to_string(settings.attempts) +
                   " times at " + shown_url(url, settings.key) + "; giving up");
}

// The answer of a 200; ModelError for anything else the server said.
std::string content_of(const Response& response, const std::string& url, const std::string& key,
                       const std::string& model) {
  const long status = response.status;
  if (status == 200) {
    if (auto content = completion_content(response.body)) return *content;
    throw ModelError("malformed reply from " + shown_url(url, key) +
                     ": not a chat completion (no choices[0].message.content text)");
  }
  const std::string said = server_message(response.body, key);
  if (status == 401 || status == 403)
    throw ModelError(
        "the server refused " + std::string(key.empty() ? "a request without a key" : "the key") +
        " (" + std::to_string(status) + "): set OPENAI_API_KEY or LLMBT_LLM_KEY to a valid key");
  if (status == 404)
    throw ModelError("not found (404) at " + shown_url(url, key) +
                     ": check LLMBT_LLM_URL and the model '" + model + "'" +
                     (said.empty() ? "" : " (" + said + ")"));
  throw ModelError("the server answered " + std::to_string(status) + " at " + shown_url(url, key) +
                   (said.empty() ? "" : ": " + said));
}

}  // namespace

std::optional<std::string> completion_content(const std::string& body) {
  const auto j = nlohmann::json::parse(body, nullptr, false);  // no exception: discarded
  if (j.is_discarded() || !j.is_object() || !j.contains("choices")) return std::nullopt;
  const auto& choices = j["choices"];
  if (!choices.is_array() || choices.empty() || !choices[0].is_object()) return std::nullopt;
  const auto& message = choices[0].value("message", nlohmann::json());
  if (!message.is_object() || !message.contains("content") || !message["content"].is_string())
    return std::nullopt;
  return message["content"].get<std::string>();
}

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
  // "http://host/v1/" and "http://host/v1/?token=x": no slash before the path's end.
  std::size_t end = settings_.base_url.find_first_of("?#");
  if (end == std::string::npos) end = settings_.base_url.size();
  while (end > 0 && settings_.base_url[end - 1] == '/') settings_.base_url.erase(--end, 1);
  if (!settings_.sleep)
    settings_.sleep = [](std::chrono::milliseconds ms) { std::this_thread::sleep_for(ms); };
}

std::string OpenAIClient::describe() const {
  return "openai-compatible server at " + shown_url(settings_.base_url, settings_.key) +
         " (model " + settings_.model + ")";
}

Reply OpenAIClient::reply(const Chat& chat) {
  static CurlGlobal global;
  // "/chat/completions" goes on the path, before a query the base URL may carry ("?token=").
  const std::size_t query = settings_.base_url.find_first_of("?#");
  const std::string url = query == std::string::npos
                              ? settings_.base_url + "/chat/completions"
                              : settings_.base_url.substr(0, query) + "/chat/completions" +
                                    settings_.base_url.substr(query);
  const auto deadline =
      Clock::now() + std::chrono::milliseconds(std::llround(settings_.deadline_seconds * 1000));
  nlohmann::ordered_json request = request_json(chat, settings_.model);
  const std::string model = request["model"];
  Response response =
      post(settings_, url, request.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace),
           deadline, chat.json.has_value());
  Reply reply;
  const std::string said =
      chat.json && response.status != 200 ? server_message(response.body, settings_.key) : "";
  // At most one fallback: the second request has no response_format to refuse.
  if (chat.json && refuses_format(response.status, said)) {
    reply.note = "the server refused response_format (" + std::to_string(response.status) +
                 (said.empty() ? "" : ": " + said) + "): asked again without it";
    request.erase("response_format");
    response =
        post(settings_, url, request.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace),
             deadline, false);
  }
  reply.content = redacted(content_of(response, url, settings_.key, model), settings_.key);
  return reply;
}

}  // namespace llmbt::reasoning
