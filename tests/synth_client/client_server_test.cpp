// The OpenAI client against `multimat serve`'s server in-process, over real HTTP on an ephemeral
// port, for the three prompt modes; and against small faulty servers (timeouts, 500s, malformed
// JSON, truncated bodies, missing fields, garbage node text). Every case is bounded to seconds.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <thread>

#include "compact/compact.h"
#include "core/diagnostic.h"
#include "core/file_util.h"
#include "models/embedded.h"
#include "models/http.h"
#include "models/openai_client.h"
#include "models/openai_server.h"
#include "support/test_images.h"
#include "synth/grammar.h"
#include "synth/prompt.h"
#include "synth_client/prompt_fixture.h"

namespace mm {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// A deterministic model that says what it saw: its candidates encode the mode, the node count,
// whether there was a target, and the sampling settings.
class EchoModel : public Model {
 public:
  std::vector<Candidate> next_nodes(const GenerationContext& ctx, const SampleOptions& o) override {
    last_mode = ctx.mode;
    last_nodes = ctx.graph ? ctx.graph->nodes.size() : 0;
    last_target = ctx.target != nullptr;
    last_grammar = ctx.prompt.grammar_gbnf;
    last_temperature = o.temperature;
    last_top_p = o.top_p;
    last_seed = o.seed;
    if (!ctx.nodes.empty()) last_first_preview = ctx.nodes[0].preview != nullptr;
    std::vector<Candidate> out;
    const std::string id = ctx.graph ? fresh_node_id(*ctx.graph) : "n1";
    for (int i = 0; i < o.n; ++i)
      out.push_back({"- {id: " + id + ", type: uniform, comment: s" + std::to_string(o.seed) + "i" +
                     std::to_string(i) + "}\nsecond line"});
    return out;
  }
  std::string name() const override { return "echo"; }
  PromptMode last_mode = PromptMode::Text;
  size_t last_nodes = 0;
  bool last_target = false, last_first_preview = false;
  std::string last_grammar;
  double last_temperature = 0, last_top_p = 0;
  uint64_t last_seed = 0;
};

using Scene = test::PromptScene;

Scene make_scene() {
  return test::brick_wall_scene(
      5, 32, [](int x, int, int k) { return k == 3 ? 1.f : x / 31.f; },
      [](int, int x, int y, int k) { return k == 3 ? 1.f : (x ^ y) / 255.f; },
      [](int) { return false; });
}

// The context with the prompt parts `client` sends, built as the search builds them.
GenerationContext prompted(const Model& client, GenerationContext ctx) {
  build_model_prompt(ctx, client.prompt_parts(ctx));
  return ctx;
}

// The context with the chat messages and the grammar built (what any chat client sends).
GenerationContext with_chat_prompt(GenerationContext ctx) {
  build_model_prompt(ctx, {.messages = true, .grammar = true});
  return ctx;
}

OpenAIClientOptions fast_client(const std::string& url) {
  OpenAIClientOptions o;
  o.base_url = url;
  o.model_name = "test";
  o.connect_timeout_seconds = 1;
  o.read_timeout_seconds = 2;
  o.max_retries = 2;
  o.backoff_seconds = 0.01;
  o.max_backoff_seconds = 0.05;
  return o;
}

TEST(ClientServer, ThreeModesOverHttp) {
  EchoModel model;
  OpenAIServer server(model);
  const int port = server.start();
  ASSERT_GT(port, 0);
  const Scene scene = make_scene();
  OpenAIClientOptions co = fast_client(server.url());
  co.flavour = ServerFlavour::LlamaCpp;  // n requests of one sample, grammar sent
  OpenAIClient client(co);
  for (PromptMode mode : {PromptMode::Text, PromptMode::Mixed, PromptMode::Graph}) {
    SampleOptions so;
    so.n = 3;
    so.seed = 40;
    so.temperature = 0.5;
    const auto cands = client.next_nodes(prompted(client, scene.ctx(mode, true)), so);
    ASSERT_EQ(cands.size(), 3u) << prompt_mode_name(mode);
    EXPECT_EQ(model.last_mode, mode);
    EXPECT_EQ(model.last_nodes, 5u);
    EXPECT_TRUE(model.last_target);
    EXPECT_DOUBLE_EQ(model.last_temperature, 0.5);
    EXPECT_DOUBLE_EQ(model.last_top_p, 0.95);
    EXPECT_NE(model.last_grammar.find("root ::= "), std::string::npos);
    // The default stop "\n" cut the second line; llama.cpp flavour: one request per sample,
    // seeds seed + i * 1000003.
    std::set<std::string> texts;
    for (const auto& c : cands) {
      EXPECT_EQ(c.text.find('\n'), std::string::npos);
      EXPECT_EQ(c.text.rfind("- {id: n1, type: uniform, comment: s", 0), 0u) << c.text;
      texts.insert(c.text);
    }
    EXPECT_TRUE(texts.count("- {id: n1, type: uniform, comment: s40i0}"));
    EXPECT_TRUE(texts.count("- {id: n1, type: uniform, comment: s1000043i0}"));
    if (mode == PromptMode::Mixed) EXPECT_TRUE(model.last_first_preview);
  }
  // Completions endpoint (text mode, no target), n in one request (vLLM flavour).
  co.flavour = ServerFlavour::Vllm;
  co.use_completions = true;
  co.max_in_flight = 1;
  OpenAIClient completions(co);
  EXPECT_EQ(completions.endpoint(scene.ctx(PromptMode::Text, false)), "/v1/completions");
  SampleOptions so;
  so.n = 2;
  so.seed = 7;
  const auto cands =
      completions.next_nodes(prompted(completions, scene.ctx(PromptMode::Text, false)), so);
  ASSERT_EQ(cands.size(), 2u);
  EXPECT_EQ(cands[1].text, "- {id: n1, type: uniform, comment: s7i1}");
  EXPECT_EQ(model.last_mode, PromptMode::Text);
  EXPECT_FALSE(model.last_target);
  // /v1/models lists the model.
  httplib::Client raw(server.url());
  auto res = raw.Get("/v1/models");
  ASSERT_TRUE(res);
  EXPECT_EQ(json::parse(res->body)["data"][0]["id"], "echo");
  server.stop();
}

TEST(ClientServer, ServerHonoursStopMaxTokensAndRejectsBadRequests) {
  EchoModel model;
  OpenAIServer server(model);
  const Scene scene = make_scene();
  json req = {{"messages", build_prompt_messages(scene.ctx(PromptMode::Text, false))},
              {"n", 2},
              {"seed", 5},
              {"max_tokens", 4}};
  auto [st, body] = server.handle_chat(req.dump());
  ASSERT_EQ(st, 200) << body.dump();
  ASSERT_EQ(body["choices"].size(), 2u);
  EXPECT_EQ(body["choices"][0]["message"]["content"], "- {id:");  // 4 tokens: - { id :
  EXPECT_EQ(body["choices"][0]["finish_reason"], "length");
  EXPECT_EQ(body["object"], "chat.completion");
  req["max_tokens"] = 100;
  req["stop"] = json::array({", type"});
  std::tie(st, body) = server.handle_chat(req.dump());
  EXPECT_EQ(body["choices"][1]["message"]["content"], "- {id: n1");
  EXPECT_EQ(body["choices"][1]["finish_reason"], "stop");
  EXPECT_EQ(model.last_seed, 5u);

  auto bad = [&](const std::string& b, const std::string& param) {
    auto [s, j] = server.handle_chat(b);
    EXPECT_EQ(s, 400) << b;
    ASSERT_TRUE(j.contains("error")) << j.dump();
    EXPECT_EQ(j["error"]["type"], "invalid_request_error");
    EXPECT_TRUE(j["error"]["message"].is_string());
    if (!param.empty()) EXPECT_EQ(j["error"]["param"], param) << j.dump();
  };
  bad("{not json", "");
  bad("[1, 2]", "");
  bad(json{{"n", 1}}.dump(), "messages");
  json r = req;
  r["n"] = 0;
  bad(r.dump(), "n");
  r = req;
  r["temperature"] = "hot";
  bad(r.dump(), "temperature");
  r = req;
  r["top_p"] = 0;
  bad(r.dump(), "top_p");
  r = req;
  r["stop"] = json::array({1});
  bad(r.dump(), "stop");
  r = req;
  r["messages"] = json::array({{{"role", "user"}, {"content", "hello"}}});
  bad(r.dump(), "messages");
  auto [s2, j2] = server.handle_completions(json{{"prompt", "hello"}}.dump());
  EXPECT_EQ(s2, 400);
  EXPECT_EQ(j2["error"]["param"], "prompt");
}

// ---- fault injection ----

struct FaultServer {
  httplib::Server srv;
  std::thread thread;
  int port = 0;
  std::atomic<int> requests{0};
  std::atomic<int> in_flight{0}, max_in_flight{0};
  std::string last_auth;
  std::mutex mu;
  std::vector<json> bodies;
  explicit FaultServer(std::function<void(int, const httplib::Request&, httplib::Response&)> fn) {
    srv.Post("/v1/chat/completions",
             [this, fn](const httplib::Request& req, httplib::Response& res) {
               const int k = requests++;
               const int now = ++in_flight;
               int m = max_in_flight.load();
               while (now > m && !max_in_flight.compare_exchange_weak(m, now)) {
               }
               {
                 std::lock_guard<std::mutex> l(mu);
                 last_auth = req.get_header_value("Authorization");
                 bodies.push_back(json::parse(req.body, nullptr, false));
               }
               fn(k, req, res);
               --in_flight;
             });
    port = srv.bind_to_any_port("127.0.0.1");
    thread = std::thread([this] { srv.listen_after_bind(); });
    while (!srv.is_running()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  ~FaultServer() {
    srv.stop();
    thread.join();
  }
  std::string url() const { return "http://127.0.0.1:" + std::to_string(port); }
};

std::string ok_body(const std::vector<std::string>& texts) {
  json choices = json::array();
  for (size_t i = 0; i < texts.size(); ++i)
    choices.push_back({{"index", i}, {"message", {{"role", "assistant"}, {"content", texts[i]}}}});
  return json{{"choices", choices}}.dump();
}

std::string expect_user_error(OpenAIClient& c, const GenerationContext& ctx,
                              const SampleOptions& so) {
  try {
    c.next_nodes(ctx, so);
  } catch (const UserError& e) {
    return e.diagnostic().message;
  }
  ADD_FAILURE() << "no UserError";
  return {};
}

TEST(ClientFaults, RetriesThenNamesTheServer) {
  const Scene scene = make_scene();
  const auto ctx = with_chat_prompt(scene.ctx(PromptMode::Text, false));
  SampleOptions so;
  {  // Always 500: 1 + max_retries attempts, then a UserError naming the URL and the status.
    FaultServer fs([](int, const httplib::Request&, httplib::Response& r) {
      r.status = 500;
      r.set_content("overloaded", "text/plain");
    });
    OpenAIClient c(fast_client(fs.url()));
    const auto t0 = Clock::now();
    const std::string msg = expect_user_error(c, ctx, so);
    EXPECT_LT(seconds_since(t0), 3.0);
    EXPECT_EQ(fs.requests, 3);
    EXPECT_NE(msg.find(fs.url() + "/v1/chat/completions"), std::string::npos) << msg;
    EXPECT_NE(msg.find("HTTP 500: overloaded"), std::string::npos) << msg;
  }
  {  // 500 twice, then an answer: the retry succeeds.
    FaultServer fs([](int k, const httplib::Request&, httplib::Response& r) {
      if (k < 2) {
        r.status = 503;
        return;
      }
      r.set_content(ok_body({"- {id: n6, type: uniform}"}), "application/json");
    });
    OpenAIClient c(fast_client(fs.url()));
    const auto cands = c.next_nodes(ctx, so);
    ASSERT_EQ(cands.size(), 1u);
    EXPECT_EQ(cands[0].text, "- {id: n6, type: uniform}");
    EXPECT_EQ(fs.requests, 3);
  }
  {  // 400: the request is at fault, no retry.
    FaultServer fs([](int, const httplib::Request&, httplib::Response& r) {
      r.status = 400;
      r.set_content(R"({"error": {"message": "bad grammar"}})", "application/json");
    });
    OpenAIClient c(fast_client(fs.url()));
    const std::string msg = expect_user_error(c, ctx, so);
    EXPECT_EQ(fs.requests, 1);
    EXPECT_NE(msg.find("HTTP 400"), std::string::npos) << msg;
  }
  {  // Nobody listens: connection errors, bounded.
    int free_port;
    {
      httplib::Server tmp;
      free_port = tmp.bind_to_any_port("127.0.0.1");
    }
    OpenAIClientOptions o = fast_client("http://127.0.0.1:" + std::to_string(free_port));
    o.max_retries = 1;
    OpenAIClient c(o);
    const auto t0 = Clock::now();
    const std::string msg = expect_user_error(c, ctx, so);
    EXPECT_LT(seconds_since(t0), 10.0);
    EXPECT_NE(msg.find("no response"), std::string::npos) << msg;
  }
}

TEST(ClientFaults, TimeoutMalformedTruncatedMissingFields) {
  const Scene scene = make_scene();
  const auto ctx = with_chat_prompt(scene.ctx(PromptMode::Text, false));
  SampleOptions so;
  {  // A server slower than the read timeout.
    FaultServer fs([](int, const httplib::Request&, httplib::Response& r) {
      std::this_thread::sleep_for(std::chrono::milliseconds(700));
      r.set_content(ok_body({"late"}), "application/json");
    });
    OpenAIClientOptions o = fast_client(fs.url());
    o.read_timeout_seconds = 0.2;
    o.max_retries = 1;
    OpenAIClient c(o);
    const auto t0 = Clock::now();
    const std::string msg = expect_user_error(c, ctx, so);
    EXPECT_LT(seconds_since(t0), 3.0);
    EXPECT_EQ(fs.requests, 2);
    EXPECT_NE(msg.find("no response"), std::string::npos) << msg;
  }
  {  // Malformed JSON.
    FaultServer fs([](int, const httplib::Request&, httplib::Response& r) {
      r.set_content("{\"choices\": [", "application/json");
    });
    OpenAIClient c(fast_client(fs.url()));
    const std::string msg = expect_user_error(c, ctx, so);
    EXPECT_EQ(fs.requests, 3);
    EXPECT_NE(msg.find("not JSON"), std::string::npos) << msg;
  }
  {  // A body cut short of its Content-Length (the connection drops mid-body).
    FaultServer fs([](int, const httplib::Request&, httplib::Response& r) {
      r.set_content_provider(
          1000, "application/json", [](size_t offset, size_t, httplib::DataSink& sink) {
            if (offset > 0) return false;
            const std::string part = R"({"choices": [{"message": {"content": "- {id)";
            sink.write(part.data(), part.size());
            return false;
          });
    });
    OpenAIClient c(fast_client(fs.url()));
    const auto t0 = Clock::now();
    const std::string msg = expect_user_error(c, ctx, so);
    EXPECT_LT(seconds_since(t0), 5.0);
    EXPECT_EQ(fs.requests, 3);
  }
  {  // Missing fields.
    FaultServer fs([](int k, const httplib::Request&, httplib::Response& r) {
      r.set_content(k == 0 ? R"({"id": "x"})" : R"({"choices": [{"message": {}}]})",
                    "application/json");
    });
    OpenAIClient c(fast_client(fs.url()));
    const std::string msg = expect_user_error(c, ctx, so);
    EXPECT_NE(msg.find("message.content"), std::string::npos) << msg;
  }
  {  // Garbage node text is an answer: returned as candidates for the search to reject.
    FaultServer fs([](int, const httplib::Request&, httplib::Response& r) {
      r.set_content(ok_body({"lorem ipsum {{{", "", "- {id: n6, type: no_such_type}"}),
                    "application/json");
    });
    OpenAIClientOptions o = fast_client(fs.url());
    o.max_in_flight = 1;  // one request asks for the three samples
    OpenAIClient c(o);
    so.n = 3;
    const auto cands = c.next_nodes(ctx, so);
    ASSERT_EQ(cands.size(), 3u);
    EXPECT_EQ(cands[0].text, "lorem ipsum {{{");
    EXPECT_EQ(fs.requests, 1);
  }
}

TEST(ClientFaults, FlavourFieldsKeyInFlightAndBackoff) {
  const Scene scene = make_scene();
  const auto ctx = with_chat_prompt(scene.ctx(PromptMode::Text, false));
  SampleOptions so;
  so.n = 4;
  setenv("MM_TEST_API_KEY", "sekret", 1);
  FaultServer fs([](int, const httplib::Request& req, httplib::Response& r) {
    std::this_thread::sleep_for(std::chrono::milliseconds(250));
    const json b = json::parse(req.body);
    std::vector<std::string> t(b["n"].get<int>(), "x");
    r.set_content(ok_body(t), "application/json");
  });
  OpenAIClientOptions o = fast_client(fs.url() + "/v1");
  o.flavour = ServerFlavour::Sglang;
  o.api_key_env = "MM_TEST_API_KEY";
  o.max_in_flight = 4;
  OpenAIClient c(o);
  EXPECT_EQ(c.next_nodes(ctx, so).size(), 4u);
  EXPECT_EQ(fs.requests, 4);              // split over 4 requests of one
  EXPECT_GE(fs.max_in_flight.load(), 2);  // ran concurrently
  EXPECT_EQ(fs.last_auth, "Bearer sekret");
  for (const json& b : fs.bodies) {
    EXPECT_TRUE(b.contains("ebnf"));
    EXPECT_EQ(b["temperature"], 0.8);
    EXPECT_EQ(b["top_p"], 0.95);
    EXPECT_EQ(b["stop"], json::array({"\n"}));
  }
  // The grammar field per flavour.
  auto body_for = [&](ServerFlavour f) {
    OpenAIClientOptions x = fast_client("http://127.0.0.1:1");
    x.flavour = f;
    return OpenAIClient(x).request_body(ctx, so, 1, 0);
  };
  EXPECT_TRUE(body_for(ServerFlavour::LlamaCpp)["grammar"].is_string());
  EXPECT_TRUE(body_for(ServerFlavour::Vllm)["structured_outputs"]["grammar"].is_string());
  EXPECT_FALSE(body_for(ServerFlavour::OpenAI).contains("grammar"));
  EXPECT_FALSE(body_for(ServerFlavour::OpenAI).contains("structured_outputs"));
  // 64-bit search seeds are sent as non-negative 32-bit ints (what every server accepts), and
  // still differ for different seeds.
  OpenAIClientOptions sc = fast_client("http://127.0.0.1:1");
  const json big = OpenAIClient(sc).request_body(ctx, so, 1, 0xfedcba9876543210ull);
  ASSERT_TRUE(big["seed"].is_number_integer());
  EXPECT_GE(big["seed"].get<int64_t>(), 0);
  EXPECT_LE(big["seed"].get<int64_t>(), 0x7fffffff);
  EXPECT_NE(big["seed"], OpenAIClient(sc).request_body(ctx, so, 1, 0xfedcba9876543211ull)["seed"]);
  // Backoff: deterministic in the seed, exponential, jittered within [0.5, 1.5), capped.
  OpenAIClientOptions b = fast_client("http://127.0.0.1:1");
  b.backoff_seconds = 1;
  b.max_backoff_seconds = 3;
  OpenAIClient c1(b), c2(b);
  for (int a = 1; a <= 3; ++a) {
    EXPECT_EQ(c1.backoff_delay(9, 0, a), c2.backoff_delay(9, 0, a));
    const double base = std::pow(2.0, a - 1);
    EXPECT_GE(c1.backoff_delay(9, 0, a), std::min(3.0, 0.5 * base));
    EXPECT_LE(c1.backoff_delay(9, 0, a), std::min(3.0, 1.5 * base));
  }
  EXPECT_NE(c1.backoff_delay(9, 0, 1), c1.backoff_delay(10, 0, 1));
  EXPECT_THROW(OpenAIClient(fast_client("ftp://x")), UserError);
}

// The embedded model behind the server, when the build has trained it.
TEST(ClientServer, EmbeddedModelOverHttp) {
  const std::string path = default_embedded_model_path();
  if (!fs::exists(path)) GTEST_SKIP() << "no default embedded model at " << path;
  std::unique_ptr<Model> model = load_embedded_model(path);
  OpenAIServer server(*model);
  server.start();
  const Scene scene = make_scene();
  OpenAIClientOptions o = fast_client(server.url());
  o.read_timeout_seconds = 20;
  o.stop.clear();
  OpenAIClient client(o);
  SampleOptions so;
  so.n = 4;
  for (PromptMode mode : {PromptMode::Text, PromptMode::Mixed}) {
    const auto cands = client.next_nodes(prompted(client, scene.ctx(mode, false)), so);
    ASSERT_FALSE(cands.empty());
    int parsed = 0;
    for (const auto& c : cands) {
      if (c.text == kEndOfGraph) continue;
      try {
        read_compact_node(c.text);
        ++parsed;
      } catch (const UserError&) {
      }
    }
    EXPECT_GT(parsed, 0) << prompt_mode_name(mode) << ": " << cands[0].text;
  }
}

}  // namespace
}  // namespace mm
