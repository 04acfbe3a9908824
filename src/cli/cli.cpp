#include "cli/cli.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <map>
#include <new>

#include "cli/cli_util.h"
#include "core/diagnostic.h"

namespace mm {

namespace {

std::map<std::string, Subcommand>& registry() {
  static std::map<std::string, Subcommand> r = [] {
    std::map<std::string, Subcommand> all;
    for (auto& c : builtin_subcommands()) {
      std::string name = c.name;
      MM_INTERNAL_ASSERT(!name.empty() && c.run && !all.count(name));
      all.emplace(std::move(name), std::move(c));
    }
    return all;
  }();
  return r;
}

std::string option_label(const CliOption& opt) {
  std::string s;
  for (const auto& n : opt.names) {
    if (!s.empty()) s += ", ";
    s += n;
  }
  if (!opt.value.empty()) s += " " + opt.value;
  return s;
}

std::string options_help(const std::string& command) {
  std::vector<std::pair<std::string, std::string>> rows;
  size_t width = 0;
  for (const auto& opt : cli_option_table()) {
    if (!opt.applies_to(command)) continue;
    rows.emplace_back(option_label(opt), opt.help);
    width = std::max(width, rows.back().first.size());
  }
  std::string out;
  for (const auto& [label, help] : rows)
    out += "  " + label + std::string(width - label.size() + 2, ' ') + help + "\n";
  return out;
}

void print_usage_error(const std::string& msg, const std::string& command) {
  std::fprintf(stderr, "multimat: error: %s\n", msg.c_str());
  if (!command.empty())
    std::fprintf(stderr, "usage: multimat %s %s  (see 'multimat %s --help')\n", command.c_str(),
                 find_subcommand(command) ? find_subcommand(command)->usage.c_str() : "",
                 command.c_str());
  else
    std::fprintf(stderr, "see 'multimat help'\n");
}

int report_internal(const std::string& what) {
  std::string msg = what;
  const std::string prefix = "internal error (a bug in multimat): ";
  if (msg.rfind(prefix, 0) == 0) msg = msg.substr(prefix.size());
  std::fprintf(stderr,
               "multimat: internal error: %s\nmultimat: this is a bug in multimat; please report "
               "it with the command line and input files\n",
               msg.c_str());
  return kExitInternal;
}

}  // namespace

void register_subcommand(Subcommand cmd) {
  std::string name = cmd.name;
  MM_INTERNAL_ASSERT(!name.empty() && cmd.run);
  MM_INTERNAL_ASSERT(registry().count(name) == 0);
  registry().emplace(std::move(name), std::move(cmd));
}

std::vector<const Subcommand*> subcommands() {
  std::vector<const Subcommand*> out;
  for (const auto& [name, cmd] : registry()) out.push_back(&cmd);
  return out;
}

const Subcommand* find_subcommand(const std::string& name) {
  auto it = registry().find(name);
  return it == registry().end() ? nullptr : &it->second;
}

std::string subcommand_help(const Subcommand& cmd) {
  std::string out = "usage: multimat " + cmd.name + " " + cmd.usage + "\n\n" + cmd.summary + "\n";
  if (!cmd.details.empty()) out += "\n" + cmd.details + "\n";
  out += "\noptions:\n" + options_help(cmd.name);
  if (!cmd.example.empty()) out += "\nexample:\n  " + cmd.example + "\n";
  return out;
}

std::string general_help() {
  std::string out = "multimat " MM_VERSION
                    " - read, execute, draw and synthesize procedural materials\n\n"
                    "usage: multimat <command> [options] [arguments]\n\ncommands:\n";
  size_t width = 4;
  for (const auto* c : subcommands()) width = std::max(width, c->name.size());
  out += "  help" + std::string(width - 4 + 2, ' ') + "show this overview, or 'help <command>'\n";
  for (const auto* c : subcommands())
    out += "  " + c->name + std::string(width - c->name.size() + 2, ' ') + c->summary + "\n";
  out += "\noptions of every command:\n" + options_help("");
  out +=
      "\nRun 'multimat <command> --help' for its options and an example.\n"
      "Exit status: 0 success, 1 bad input (or images differ), 2 bad usage, 3 internal error.\n";
  return out;
}

int cli_main(int argc, char** argv) {
  std::string command;
  try {
    if (argc < 2) {
      std::fprintf(stderr, "%s", general_help().c_str());
      std::fprintf(stderr, "multimat: error: no command given\n");
      return kExitUsage;
    }
    std::string first = argv[1];
    if (first == "--version") {
      std::printf("multimat %s\n", MM_VERSION);
      return kExitOk;
    }
    if (first == "help" || first == "--help" || first == "-h") {
      if (argc > 2) {
        const Subcommand* cmd = find_subcommand(argv[2]);
        if (!cmd) throw UsageError(std::string("unknown command '") + argv[2] + "'");
        std::printf("%s", subcommand_help(*cmd).c_str());
      } else {
        std::printf("%s", general_help().c_str());
      }
      return kExitOk;
    }
    if (!first.empty() && first[0] == '-') throw UsageError("unknown option '" + first + "'");
    const Subcommand* cmd = find_subcommand(first);
    if (!cmd) throw UsageError("unknown command '" + first + "'");
    command = first;
    CliOptions opts;
    parse_cli_args(command, argc, argv, 2, opts);
    if (opts.help) {
      std::printf("%s", subcommand_help(*cmd).c_str());
      return kExitOk;
    }
    if (opts.version) {
      std::printf("multimat %s\n", MM_VERSION);
      return kExitOk;
    }
    return cmd->run(opts);
  } catch (const UsageError& e) {
    print_usage_error(e.what(), command);
    return kExitUsage;
  } catch (const UserError& e) {
    cli::print_diagnostic(e.diagnostic());
    return kExitBadInput;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "multimat: error: out of memory\n");
    return kExitBadInput;
  } catch (const InternalError& e) {
    return report_internal(e.what());
  } catch (const std::exception& e) {
    return report_internal(e.what());
  }
}

}  // namespace mm
