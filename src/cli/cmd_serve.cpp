// `multimat serve`: the embedded model on the OpenAI-compatible API, so any client (ours with
// --server, or an OpenAI SDK) can generate with it. Ctrl-C (SIGINT) or SIGTERM stops it cleanly.
#include <pthread.h>
#include <csignal>
#include <cstdio>

#include "cli/cli.h"
#include "models/load_model.h"
#include "models/openai_server.h"

namespace mm {
namespace {

int run_serve(const CliOptions& o) {
  if (!o.positional.empty()) throw UsageError("serve takes no positional arguments");
  // Serves an embedded model only: a served client of another server would be a proxy.
  ModelOptions mo;
  mo.model = o.model;
  std::unique_ptr<Model> model = load_model(mo);

  // Block the stop signals in every thread (the server's threads inherit the mask) and wait
  // for them here: no work in a signal handler.
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGINT);
  sigaddset(&stop_signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);

  OpenAIServerOptions so;
  so.host = o.host;
  so.port = o.port;
  OpenAIServer server(*model, so);
  server.start();
  std::printf("multimat serve: %s on %s/v1 (chat/completions, completions, models); Ctrl-C stops\n",
              model->name().c_str(), server.url().c_str());
  std::fflush(stdout);
  int sig = 0;
  sigwait(&stop_signals, &sig);
  server.stop();
  if (!o.quiet) std::fprintf(stderr, "multimat serve: stopped\n");
  return kExitOk;
}

Subcommand make_serve() {
  Subcommand c;
  c.name = "serve";
  c.summary = "serve the embedded model on an OpenAI-compatible API";
  c.usage = "[--host 127.0.0.1] [--port P] [--model PATH]";
  c.example = "multimat serve --port 8080";
  c.details =
      "Answers POST /v1/chat/completions and /v1/completions with prompts in the layout of "
      "docs/prompts.md (n, temperature, top_p, seed, max_tokens and stop are honoured) and GET "
      "/v1/models. Prints the URL it listens on; Ctrl-C stops it.";
  c.run = run_serve;
  return c;
}

}  // namespace

Subcommand serve_subcommand() {
  return make_serve();
}

}  // namespace mm
