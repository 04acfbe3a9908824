#include "models/openai_server.h"

#include <cctype>
#include <chrono>

#include "core/diagnostic.h"
#include "models/http.h"
#include "synth/prompt.h"

namespace mm {

namespace {

using json = nlohmann::json;

struct BadRequest {
  std::string param;
  std::string message;
};

json error_body(const std::string& message, const std::string& type, const std::string& param) {
  json e = {{"message", message}, {"type", type}, {"code", nullptr}};
  e["param"] = param.empty() ? json(nullptr) : json(param);
  return json{{"error", e}};
}

int64_t int_field(const json& j, const char* name, int64_t def, int64_t lo, int64_t hi) {
  if (!j.contains(name) || j[name].is_null()) return def;
  const json& v = j[name];
  if (!v.is_number_integer() && !v.is_number_unsigned())
    throw BadRequest{name, std::string("'") + name + "' must be an integer"};
  if (v.is_number_unsigned() && v.get<uint64_t>() > static_cast<uint64_t>(hi))
    throw BadRequest{name, std::string("'") + name + "' is out of range"};
  const int64_t x = v.get<int64_t>();
  if (x < lo || x > hi)
    throw BadRequest{name, std::string("'") + name + "' must be in [" + std::to_string(lo) + ", " +
                               std::to_string(hi) + "]"};
  return x;
}

double number_field(const json& j, const char* name, double def, double lo, double hi,
                    bool lo_open = false) {
  if (!j.contains(name) || j[name].is_null()) return def;
  if (!j[name].is_number()) throw BadRequest{name, std::string("'") + name + "' must be a number"};
  const double x = j[name].get<double>();
  if (!(lo_open ? x > lo : x >= lo) || !(x <= hi))
    throw BadRequest{name, std::string("'") + name + "' is out of range"};
  return x;
}

std::vector<std::string> stop_field(const json& j) {
  std::vector<std::string> stops;
  if (!j.contains("stop") || j["stop"].is_null()) return stops;
  const json& s = j["stop"];
  if (s.is_string()) {
    stops.push_back(s.get<std::string>());
  } else if (s.is_array() && s.size() <= 16) {
    for (const json& x : s) {
      if (!x.is_string()) throw BadRequest{"stop", "'stop' must be a string or strings"};
      stops.push_back(x.get<std::string>());
    }
  } else {
    throw BadRequest{"stop", "'stop' must be a string or an array of at most 16 strings"};
  }
  for (const auto& x : stops)
    if (x.empty()) throw BadRequest{"stop", "a stop sequence is empty"};
  return stops;
}

// Cuts at the earliest stop sequence; returns whether one was found.
bool apply_stop(std::string& text, const std::vector<std::string>& stops) {
  size_t cut = std::string::npos;
  for (const auto& s : stops) cut = std::min(cut, text.find(s));
  if (cut == std::string::npos) return false;
  text.resize(cut);
  return true;
}

bool word_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
}

}  // namespace

int count_serve_tokens(const std::string& text) {
  int n = 0;
  for (size_t i = 0; i < text.size();) {
    if (std::isspace(static_cast<unsigned char>(text[i]))) {
      ++i;
    } else if (word_char(text[i])) {
      while (i < text.size() && word_char(text[i])) ++i;
      ++n;
    } else {
      ++i;
      ++n;
    }
  }
  return n;
}

std::string truncate_serve_tokens(const std::string& text, int max_tokens, bool* truncated) {
  int n = 0;
  size_t i = 0, end = 0;  // end: just after the last token kept
  bool cut = false;
  while (i < text.size()) {
    if (std::isspace(static_cast<unsigned char>(text[i]))) {
      ++i;
      continue;
    }
    if (n == max_tokens) {
      cut = true;
      break;
    }
    if (word_char(text[i]))
      while (i < text.size() && word_char(text[i])) ++i;
    else
      ++i;
    ++n;
    end = i;
  }
  if (truncated) *truncated = cut;
  return cut ? text.substr(0, end) : text;
}

OpenAIServer::OpenAIServer(Model& model, OpenAIServerOptions options)
    : model_(model), o_(std::move(options)) {
  if (!o_.catalog) o_.catalog = &Catalog::builtin();
}

OpenAIServer::~OpenAIServer() {
  stop();
}

std::string OpenAIServer::url() const {
  return "http://" + o_.host + ":" + std::to_string(port_);
}

json OpenAIServer::models() const {
  return json{{"object", "list"},
              {"data", json::array({json{{"id", model_.name()},
                                         {"object", "model"},
                                         {"created", 0},
                                         {"owned_by", "multimat"}}})}};
}

std::pair<int, json> OpenAIServer::handle_chat(const std::string& body) {
  return handle(body, true);
}
std::pair<int, json> OpenAIServer::handle_completions(const std::string& body) {
  return handle(body, false);
}

std::pair<int, json> OpenAIServer::handle(const std::string& body, bool chat) {
  json req;
  try {
    req = json::parse(body);
  } catch (const json::exception&) {
    return {400, error_body("the request body is not valid JSON", "invalid_request_error", "")};
  }
  if (!req.is_object())
    return {400, error_body("the request body must be a JSON object", "invalid_request_error", "")};
  ParsedPrompt prompt;
  SampleOptions so;
  std::vector<std::string> stops;
  std::string grammar, prompt_text;
  try {
    so.n = static_cast<int>(int_field(req, "n", 1, 1, o_.max_n));
    so.temperature = number_field(req, "temperature", 0.8, 0, 2);
    so.top_p = number_field(req, "top_p", 0.95, 0, 1, true);
    so.seed = static_cast<uint64_t>(int_field(req, "seed", 0, 0, INT64_MAX));
    so.max_tokens = static_cast<int>(int_field(req, "max_tokens", 512, 1, 1 << 20));
    stops = stop_field(req);
    if (req.contains("grammar") && !req["grammar"].is_null()) {
      if (!req["grammar"].is_string()) throw BadRequest{"grammar", "'grammar' must be a string"};
      grammar = req["grammar"].get<std::string>();
    }
    if (req.contains("model") && !req["model"].is_string() && !req["model"].is_null())
      throw BadRequest{"model", "'model' must be a string"};
    const char* field = chat ? "messages" : "prompt";
    if (!req.contains(field)) throw BadRequest{field, std::string("'") + field + "' is required"};
    try {
      if (chat) {
        prompt = parse_prompt(req["messages"], *o_.catalog);
      } else {
        json p = req["prompt"];
        if (p.is_array() && p.size() == 1) p = p[0];
        if (!p.is_string()) throw BadRequest{"prompt", "'prompt' must be a string"};
        prompt_text = p.get<std::string>();
        prompt = parse_prompt_text(prompt_text, *o_.catalog);
      }
    } catch (const UserError& e) {
      throw BadRequest{field, "not a " + std::string(kPromptVersion) + " prompt: " + e.what()};
    }
  } catch (const BadRequest& b) {
    return {400, error_body(b.message, "invalid_request_error", b.param)};
  }

  GenerationContext ctx = prompt.context();
  // The prompt as received, for a served model that sends it on (transport, not rebuilt).
  if (chat)
    ctx.prompt.messages = req["messages"];
  else
    ctx.prompt.completion = prompt_text;
  ctx.prompt.grammar_gbnf = grammar;
  std::vector<Candidate> cands;
  try {
    std::lock_guard<std::mutex> lock(model_mutex_);
    cands = model_.next_nodes(ctx, so);
  } catch (const std::exception& e) {
    return {500, error_body(std::string("the model failed: ") + e.what(), "server_error", "")};
  }
  if (cands.size() > static_cast<size_t>(so.n)) cands.resize(so.n);

  json choices = json::array();
  int completion_tokens = 0;
  for (size_t i = 0; i < cands.size(); ++i) {
    std::string text = cands[i].text;
    bool truncated = false;
    apply_stop(text, stops);
    text = truncate_serve_tokens(text, so.max_tokens, &truncated);
    completion_tokens += count_serve_tokens(text);
    json c = {
        {"index", i}, {"finish_reason", truncated ? "length" : "stop"}, {"logprobs", nullptr}};
    if (chat)
      c["message"] = {{"role", "assistant"}, {"content", text}};
    else
      c["text"] = text;
    choices.push_back(std::move(c));
  }
  uint64_t id;
  {
    std::lock_guard<std::mutex> lock(model_mutex_);
    id = ++request_counter_;
  }
  const int prompt_tokens = count_serve_tokens(
      req.contains("messages") ? req["messages"].dump() : req.value("prompt", json()).dump());
  json res = {{"id", std::string(chat ? "chatcmpl-" : "cmpl-") + std::to_string(id)},
              {"object", chat ? "chat.completion" : "text_completion"},
              {"created", std::chrono::duration_cast<std::chrono::seconds>(
                              std::chrono::system_clock::now().time_since_epoch())
                              .count()},
              {"model", model_.name()},
              {"choices", std::move(choices)},
              {"usage",
               {{"prompt_tokens", prompt_tokens},
                {"completion_tokens", completion_tokens},
                {"total_tokens", prompt_tokens + completion_tokens}}}};
  return {200, std::move(res)};
}

int OpenAIServer::start() {
  if (server_) return port_;
  server_ = std::make_unique<httplib::Server>();
  auto reply = [](httplib::Response& res, const std::pair<int, json>& r) {
    res.status = r.first;
    res.set_content(r.second.dump(), "application/json");
  };
  server_->Post("/v1/chat/completions",
                [this, reply](const httplib::Request& req, httplib::Response& res) {
                  reply(res, handle_chat(req.body));
                });
  server_->Post("/v1/completions",
                [this, reply](const httplib::Request& req, httplib::Response& res) {
                  reply(res, handle_completions(req.body));
                });
  server_->Get("/v1/models", [this, reply](const httplib::Request&, httplib::Response& res) {
    reply(res, {200, models()});
  });
  server_->set_error_handler([](const httplib::Request& req, httplib::Response& res) {
    if (!res.body.empty()) return;
    const std::string msg = res.status == 404
                                ? "no route " + req.method + " " + req.path
                                : "request failed (HTTP " + std::to_string(res.status) + ")";
    res.set_content(error_body(msg, "invalid_request_error", "").dump(), "application/json");
  });
  server_->set_payload_max_length(64ull << 20);  // prompts carry images
  server_->set_read_timeout(30, 0);
  const int port = o_.port == 0 ? server_->bind_to_any_port(o_.host)
                                : (server_->bind_to_port(o_.host, o_.port) ? o_.port : -1);
  if (port <= 0) {
    server_.reset();
    throw UserError("", "port",
                    "cannot listen on " + o_.host + ":" + std::to_string(o_.port) +
                        " (address in use or not available)");
  }
  port_ = port;
  thread_ = std::thread([this] { server_->listen_after_bind(); });
  // Wait until the listener runs, so a client started right after connects.
  for (int i = 0; i < 2000 && !server_->is_running(); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  return port_;
}

void OpenAIServer::stop() {
  if (!server_) return;
  server_->stop();
  if (thread_.joinable()) thread_.join();
  server_.reset();
}

}  // namespace mm
