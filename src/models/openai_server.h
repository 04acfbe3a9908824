#pragma once
// Serves any Model on the OpenAI-compatible API (`multimat serve`): /v1/chat/completions and
// /v1/completions take prompts in the layout of synth/prompt.h and answer with the model's
// candidates (n, temperature, top_p, seed, max_tokens and stop honoured); /v1/models lists the
// model. Bad requests get 400 with an OpenAI-shaped error body.
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

#include "catalog/catalog.h"
#include "synth/model.h"

namespace httplib {
class Server;
}

namespace mm {

struct OpenAIServerOptions {
  std::string host = "127.0.0.1";
  int port = 0;  // 0: any free port
  const Catalog* catalog = &Catalog::builtin();
  int max_n = 64;  // largest n a request may ask for
};

class OpenAIServer {
 public:
  OpenAIServer(Model& model, OpenAIServerOptions options = {});
  ~OpenAIServer();  // stops the server
  OpenAIServer(const OpenAIServer&) = delete;
  OpenAIServer& operator=(const OpenAIServer&) = delete;

  // Binds and starts answering on a background thread; returns the port. UserError when the
  // address cannot be bound.
  int start();
  void stop();  // idempotent; waits for the listener to finish
  int port() const { return port_; }
  std::string url() const;  // "http://host:port"

  // The handlers without HTTP (for tests): status code and JSON body.
  std::pair<int, nlohmann::json> handle_chat(const std::string& body);
  std::pair<int, nlohmann::json> handle_completions(const std::string& body);
  nlohmann::json models() const;

 private:
  std::pair<int, nlohmann::json> handle(const std::string& body, bool chat);
  Model& model_;
  OpenAIServerOptions o_;
  std::unique_ptr<httplib::Server> server_;
  std::thread thread_;
  std::mutex model_mutex_;  // a Model need not be thread-safe
  int port_ = 0;
  uint64_t request_counter_ = 0;
};

// The number of tokens `max_tokens` counts in a served text: maximal runs of letters, digits
// and '_' are one token each, every other non-space character is one token.
int count_serve_tokens(const std::string& text);
// `text` cut after `max_tokens` such tokens; sets *truncated when it cut.
std::string truncate_serve_tokens(const std::string& text, int max_tokens, bool* truncated);

}  // namespace mm
