// murk-track: runs the cable tracker on murk frames and measures how often it
// finds the cable (docs/evaluation.md). Errors print one line per problem and
// exit non-zero; nothing escapes as an uncaught exception.

#include <exception>
#include <iostream>

#include "murk/client/track/commands.h"
#include "murk/core/scene/diagnostics.h"

namespace {

struct Command {
  const char* name;
  int (*run)(const murk::track::Args&);
  const char* help;  // arguments, then what it does
};

// The usage text is made from this table, so the two cannot disagree.
const Command commands[] = {
    {"offline", murk::track::offline_command,
     "DIR... [--params P.yaml] [-o REPORT_DIR] [--worst N]\n"
     "evaluate folders of frames with their ground truth (murk render's output; an optional\n"
     "labels.yaml per folder), print the detection rate and write the report"},
    {"campaign", murk::track::campaign_command,
     "CAMPAIGN.yaml [-o REPORT_DIR] [--server HOST:PORT]... (murk-track campaign --help)\n"
     "request every sequence of a campaign from the server(s), evaluate them and write the report"},
    {"expand", murk::track::expand_command,
     "CAMPAIGN.yaml [-o DIR]\n"
     "check a campaign and list its sequences; with -o, write each one's scene.yaml,\n"
     "render.yaml and labels.yaml for murk solve / murk render"},
};

void usage(std::ostream& os) {
  os << "usage: murk-track <command> [arguments]\n\ncommands:\n";
  for (const auto& c : commands) {
    os << "  " << c.name << ' ';
    for (const char* p = c.help; *p; ++p) os << (*p == '\n' ? "\n      " : std::string(1, *p));
    os << '\n';
  }
  os << "  help\n      this text\n";
}

}  // namespace

int main(int argc, char** argv) {
  murk::track::Args args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "help" || args[0] == "--help" || args[0] == "-h") {
    usage(args.empty() ? std::cerr : std::cout);
    return args.empty() ? 2 : 0;
  }
  const std::string name = args[0];
  args.erase(args.begin());
  for (const auto& c : commands) {
    if (name != c.name) continue;
    try {
      return c.run(args);
    } catch (const murk::scene::SceneError& e) {
      std::cerr << e.report();
    } catch (const std::exception& e) {
      std::cerr << "murk-track " << name << ": " << e.what() << '\n';
    }
    return 1;
  }
  std::cerr << "murk-track: unknown command '" << name << "'\n";
  usage(std::cerr);
  return 2;
}
