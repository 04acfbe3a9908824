#pragma once
// A Model backed by any OpenAI-compatible server (vLLM, SGLang, llama.cpp server, Ollama, hosted
// APIs): it transports the step's prompt that synth built (GenerationContext::prompt: the chat
// messages for /v1/chat/completions or, for text mode without a target, optionally the string
// for /v1/completions; the node grammar in the server's own field, docs/constrained_decoding.md)
// as n samples over several requests in flight, with bounded retries, exponential backoff and
// deterministic jitter. It builds no prompt itself: prompt_parts says which parts it sends. A
// server that keeps failing gives a UserError naming its URL and what it returned; garbage text
// is returned as candidates (the search rejects it).
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "synth/model.h"

namespace mm {

enum class ServerFlavour { LlamaCpp, Vllm, Sglang, OpenAI };
const char* server_flavour_name(ServerFlavour f);  // "llamacpp", "vllm", "sglang", "openai"
ServerFlavour parse_server_flavour(const std::string& s, const std::string& field = "flavour");

struct OpenAIClientOptions {
  std::string base_url;    // "http://127.0.0.1:8080" or ".../v1"; https needs OpenSSL (built in)
  std::string model_name;  // the request's "model"
  ServerFlavour flavour = ServerFlavour::OpenAI;
  std::string api_key_env = "OPENAI_API_KEY";  // Bearer token from this variable when set
  bool use_completions = false;  // text mode without a target: /v1/completions with a string
  bool constrained = true;       // send the step's grammar (not for flavour openai)
  std::vector<std::string> stop = {"\n"};
  double connect_timeout_seconds = 10;
  double read_timeout_seconds = 120;  // also bounded by SampleOptions::timeout_seconds
  int max_retries = 3;                // attempts = 1 + max_retries per request
  double backoff_seconds = 0.5;       // base delay, doubled per retry, capped
  double max_backoff_seconds = 8;
  int max_in_flight = 4;  // concurrent requests for one next_nodes call
};

class OpenAIClient : public Model {
 public:
  explicit OpenAIClient(OpenAIClientOptions options);
  std::vector<Candidate> next_nodes(const GenerationContext& ctx,
                                    const SampleOptions& options) override;
  std::string name() const override;
  // The chat messages, or the completion string (use_completions, text mode without a target),
  // and the grammar when constrained for a flavour that takes one.
  PromptParts prompt_parts(const GenerationContext& ctx) const override;

  // The JSON body of one request (for tests and docs): `n` samples with `seed`. Throws
  // InternalError when ctx.prompt lacks a part prompt_parts asks for (nobody built it).
  nlohmann::json request_body(const GenerationContext& ctx, const SampleOptions& options, int n,
                              uint64_t seed) const;
  // "/v1/chat/completions" or "/v1/completions" under the base URL's path.
  std::string endpoint(const GenerationContext& ctx) const;
  // The delay before retry `attempt` (1-based) of request `request` (deterministic in the seed).
  double backoff_delay(uint64_t seed, int request, int attempt) const;

 private:
  bool completions_for(const GenerationContext& ctx) const;
  std::vector<Candidate> run_request(const std::string& path, const std::string& body,
                                     uint64_t seed, int request, double read_timeout) const;
  OpenAIClientOptions o_;
  std::string scheme_host_port_;  // "http://host:port"
  std::string path_prefix_;       // "" or "/something" before /v1
};

// The texts of the candidates in an OpenAI response body (chat: choices[].message.content;
// completions: choices[].text). Throws UserError describing what is missing.
std::vector<Candidate> parse_completion_response(const std::string& body, bool chat);

}  // namespace mm
