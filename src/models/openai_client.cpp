#include "models/openai_client.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <mutex>
#include <thread>

#include "core/diagnostic.h"
#include "core/hash.h"
#include "models/http.h"

namespace mm {

namespace {

using json = nlohmann::json;

std::string snippet(const std::string& s, size_t n = 200) {
  std::string out = s.substr(0, n);
  for (char& c : out)
    if (c == '\n' || c == '\r') c = ' ';
  return s.size() > n ? out + "..." : out;
}

std::string trim(std::string s) {
  auto ws = [](char c) { return c == ' ' || c == '\n' || c == '\r' || c == '\t'; };
  while (!s.empty() && ws(s.back())) s.pop_back();
  size_t b = 0;
  while (b < s.size() && ws(s[b])) ++b;
  return s.substr(b);
}

// One failed attempt: whether retrying can help, and what happened.
struct AttemptError {
  bool retry = true;
  std::string what;
};

}  // namespace

const char* server_flavour_name(ServerFlavour f) {
  switch (f) {
    case ServerFlavour::LlamaCpp:
      return "llamacpp";
    case ServerFlavour::Vllm:
      return "vllm";
    case ServerFlavour::Sglang:
      return "sglang";
    case ServerFlavour::OpenAI:
      return "openai";
  }
  return "openai";
}

ServerFlavour parse_server_flavour(const std::string& s, const std::string& field) {
  if (s == "llamacpp" || s == "llama.cpp") return ServerFlavour::LlamaCpp;
  if (s == "vllm") return ServerFlavour::Vllm;
  if (s == "sglang") return ServerFlavour::Sglang;
  if (s == "openai" || s == "ollama") return ServerFlavour::OpenAI;
  throw UserError("", field,
                  "unknown server flavour '" + s + "' (expected llamacpp, vllm, sglang or openai)");
}

OpenAIClient::OpenAIClient(OpenAIClientOptions options) : o_(std::move(options)) {
  std::string url = o_.base_url;
  while (!url.empty() && url.back() == '/') url.pop_back();
  const size_t scheme = url.find("://");
  if (scheme == std::string::npos ||
      (url.compare(0, scheme, "http") != 0 && url.compare(0, scheme, "https") != 0))
    throw UserError("", "server",
                    "server URL '" + o_.base_url + "' must start with http:// or https://");
  const size_t path = url.find('/', scheme + 3);
  scheme_host_port_ = url.substr(0, path);
  path_prefix_ = path == std::string::npos ? "" : url.substr(path);
  if (path_prefix_.size() >= 3 && path_prefix_.compare(path_prefix_.size() - 3, 3, "/v1") == 0)
    path_prefix_.resize(path_prefix_.size() - 3);
  if (scheme_host_port_.size() <= scheme + 3)
    throw UserError("", "server", "server URL '" + o_.base_url + "' has no host");
  if (o_.max_in_flight < 1) o_.max_in_flight = 1;
  if (o_.max_retries < 0) o_.max_retries = 0;
}

std::string OpenAIClient::name() const {
  return (o_.model_name.empty() ? std::string("model") : o_.model_name) + "@" + o_.base_url;
}

bool OpenAIClient::completions_for(const GenerationContext& ctx) const {
  return o_.use_completions && ctx.mode == PromptMode::Text && !ctx.target;
}

std::string OpenAIClient::endpoint(const GenerationContext& ctx) const {
  return path_prefix_ + (completions_for(ctx) ? "/v1/completions" : "/v1/chat/completions");
}

PromptParts OpenAIClient::prompt_parts(const GenerationContext& ctx) const {
  PromptParts p;
  p.completion = completions_for(ctx);
  p.messages = !p.completion;
  p.grammar = o_.constrained && o_.flavour != ServerFlavour::OpenAI && ctx.graph;
  return p;
}

json OpenAIClient::request_body(const GenerationContext& ctx, const SampleOptions& options, int n,
                                uint64_t seed) const {
  const PromptParts parts = prompt_parts(ctx);
  const ModelPrompt& prompt = ctx.prompt;
  if ((parts.messages && prompt.messages.is_null()) ||
      (parts.completion && prompt.completion.empty()) ||
      (parts.grammar && prompt.grammar_gbnf.empty()))
    throw InternalError(
        "OpenAIClient: the step's prompt lacks a part the client sends (build it with "
        "build_model_prompt, synth/prompt.h)");
  json body;
  if (!o_.model_name.empty()) body["model"] = o_.model_name;
  if (parts.completion)
    body["prompt"] = prompt.completion;
  else
    body["messages"] = prompt.messages;
  body["n"] = n;
  body["temperature"] = options.temperature;
  body["top_p"] = options.top_p;
  body["max_tokens"] = options.max_tokens;
  // Servers take 32-bit seeds (llama.cpp a uint32, vLLM and hosted APIs an int): fold the 64-bit
  // search seed into a non-negative int32 so every server accepts it.
  body["seed"] = static_cast<int64_t>((seed ^ (seed >> 32)) & 0x7fffffffu);
  if (!o_.stop.empty()) body["stop"] = o_.stop;
  if (parts.grammar) {
    const std::string& gbnf = prompt.grammar_gbnf;
    switch (o_.flavour) {
      case ServerFlavour::LlamaCpp:
        body["grammar"] = gbnf;
        break;
      case ServerFlavour::Vllm:
        body["structured_outputs"] = {{"grammar", gbnf}};
        break;
      case ServerFlavour::Sglang:
        body["ebnf"] = gbnf;
        break;
      case ServerFlavour::OpenAI:
        break;
    }
  }
  return body;
}

double OpenAIClient::backoff_delay(uint64_t seed, int request, int attempt) const {
  const double base = o_.backoff_seconds * std::pow(2.0, std::max(0, attempt - 1));
  // Jitter in [0.5, 1.5) from the seed: reproducible runs, no synchronized retry storms.
  const double jitter =
      0.5 + hash_float(seed ^ 0x9e3779b97f4a7c15ull, uint64_t(request) * 64 + uint64_t(attempt));
  return std::min(o_.max_backoff_seconds, base * jitter);
}

std::vector<Candidate> parse_completion_response(const std::string& body, bool chat) {
  json j;
  try {
    j = json::parse(body);
  } catch (const json::exception&) {
    throw UserError("", "response", "not JSON (malformed or truncated): " + snippet(body));
  }
  if (!j.is_object()) throw UserError("", "response", "not a JSON object: " + snippet(body));
  if (j.contains("error")) throw UserError("", "response", "error: " + snippet(j["error"].dump()));
  if (!j.contains("choices") || !j["choices"].is_array())
    throw UserError("", "response", "no \"choices\" array: " + snippet(body));
  std::vector<Candidate> out;
  for (const json& c : j["choices"]) {
    const json* text = nullptr;
    if (chat) {
      if (c.is_object() && c.contains("message") && c["message"].is_object() &&
          c["message"].contains("content"))
        text = &c["message"]["content"];
    } else if (c.is_object() && c.contains("text")) {
      text = &c["text"];
    }
    if (!text || !(text->is_string() || text->is_null()))
      throw UserError("", "response",
                      std::string("a choice without ") + (chat ? "message.content" : "text") +
                          ": " + snippet(c.dump()));
    Candidate cand;
    cand.text = text->is_string() ? trim(text->get<std::string>()) : std::string();
    out.push_back(std::move(cand));
  }
  if (out.empty()) throw UserError("", "response", "\"choices\" is empty: " + snippet(body));
  return out;
}

std::vector<Candidate> OpenAIClient::run_request(const std::string& path, const std::string& body,
                                                 uint64_t seed, int request,
                                                 double read_timeout) const {
  const bool chat =
      path.size() >= 17 && path.compare(path.size() - 17, 17, "/chat/completions") == 0;
  httplib::Headers headers;
  if (!o_.api_key_env.empty())
    if (const char* key = std::getenv(o_.api_key_env.c_str()); key && *key)
      headers.emplace("Authorization", std::string("Bearer ") + key);
  auto secs = [](double s) {
    return std::chrono::microseconds(static_cast<int64_t>(std::max(0.001, s) * 1e6));
  };
  AttemptError last;
  for (int attempt = 0; attempt <= o_.max_retries; ++attempt) {
    if (attempt > 0)
      std::this_thread::sleep_for(
          std::chrono::duration<double>(backoff_delay(seed, request, attempt)));
    httplib::Client cli(scheme_host_port_);
    cli.set_connection_timeout(secs(o_.connect_timeout_seconds));
    cli.set_read_timeout(secs(read_timeout));
    cli.set_write_timeout(secs(read_timeout));
    cli.set_keep_alive(false);
    auto res = cli.Post(path, headers, body, "application/json");
    if (!res) {
      last = {true, "no response (" + httplib::to_string(res.error()) + ")"};
      continue;
    }
    const int status = res->status;
    if (status != 200) {
      // 408, 429 and 5xx are transient; any other status is the request's fault.
      const bool transient = status == 408 || status == 429 || status >= 500;
      last = {transient, "HTTP " + std::to_string(status) + ": " + snippet(res->body)};
      if (!transient) break;
      continue;
    }
    try {
      return parse_completion_response(res->body, chat);
    } catch (const UserError& e) {
      last = {true, e.diagnostic().message};
    }
  }
  throw UserError("", "server",
                  "server " + scheme_host_port_ + path + " failed" +
                      (last.retry ? " after " + std::to_string(o_.max_retries + 1) + " attempts"
                                  : std::string()) +
                      ": " + last.what);
}

std::vector<Candidate> OpenAIClient::next_nodes(const GenerationContext& ctx,
                                                const SampleOptions& options) {
  const int n = std::max(1, options.n);
  // llama.cpp's server answers one choice per request; the others take n per request, split
  // over up to max_in_flight requests so they run concurrently.
  const int requests = o_.flavour == ServerFlavour::LlamaCpp ? n : std::min(n, o_.max_in_flight);
  std::vector<int> counts(requests, n / requests);
  for (int i = 0; i < n % requests; ++i) ++counts[i];
  const std::string path = endpoint(ctx);
  std::vector<std::string> bodies(requests);
  std::vector<uint64_t> seeds(requests);
  for (int i = 0; i < requests; ++i) {
    seeds[i] = options.seed + uint64_t(i) * 1000003ull;
    bodies[i] = request_body(ctx, options, counts[i], seeds[i]).dump();
  }
  const double read_timeout = std::min(o_.read_timeout_seconds, options.timeout_seconds);
  std::vector<std::vector<Candidate>> results(requests);
  std::vector<std::string> errors(requests);
  std::vector<std::exception_ptr> internal(requests);  // rethrown after the join
  std::atomic<int> next{0};
  auto worker = [&] {
    for (int i = next++; i < requests; i = next++) {
      try {
        results[i] = run_request(path, bodies[i], seeds[i], i, read_timeout);
      } catch (const UserError& e) {
        errors[i] = e.diagnostic().message;
      } catch (const InternalError&) {
        internal[i] = std::current_exception();
      } catch (const std::exception& e) {
        errors[i] = std::string("client error: ") + e.what();
      }
    }
  };
  const int threads = std::min(requests, o_.max_in_flight);
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  for (const auto& e : internal)
    if (e) std::rethrow_exception(e);

  std::vector<Candidate> out;
  std::string first_error;
  for (int i = 0; i < requests; ++i) {
    if (!errors[i].empty() && first_error.empty()) first_error = errors[i];
    for (auto& c : results[i]) out.push_back(std::move(c));
  }
  // Partial answers are useful; only a step where every request failed is an error.
  if (out.empty())
    throw UserError("", "server", first_error.empty() ? "server returned nothing" : first_error);
  if (out.size() > static_cast<size_t>(n)) out.resize(n);
  return out;
}

}  // namespace mm
