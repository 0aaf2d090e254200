// murk-track: runs the cable tracker on murk frames and measures how often it
// finds the cable (docs/evaluation.md). Errors print one line per problem and
// exit non-zero; nothing escapes as an uncaught exception.

#include <exception>
#include <iostream>

#include "murk/client/track/commands.h"
#include "murk/core/scene/diagnostics.h"

namespace {
void usage(std::ostream& os) {
  os << "usage: murk-track <command> [arguments]\n"
        "\n"
        "commands:\n"
        "  offline DIR... [--params P.yaml] [-o REPORT_DIR] [--worst N]\n"
        "                 evaluate folders of frames with their ground truth (murk render's\n"
        "                 output; an optional labels.yaml per folder), print the detection\n"
        "                 rate and write the report\n"
        "  campaign CAMPAIGN.yaml [-o REPORT_DIR]\n"
        "                 request every sequence of a campaign from the server(s), evaluate\n"
        "                 them and write the report (needs the service client)\n"
        "  expand CAMPAIGN.yaml [-o DIR]\n"
        "                 check a campaign and list its sequences; with -o, write each one's\n"
        "                 scene.yaml, render.yaml and labels.yaml for murk solve / murk render\n"
        "  help           this text\n";
}
}  // namespace

int main(int argc, char** argv) {
  murk::track::Args args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "help" || args[0] == "--help" || args[0] == "-h") {
    usage(args.empty() ? std::cerr : std::cout);
    return args.empty() ? 2 : 0;
  }
  const std::string command = args[0];
  args.erase(args.begin());
  try {
    if (command == "offline") return murk::track::offline_command(args);
    if (command == "campaign") return murk::track::campaign_command(args);
    if (command == "expand") return murk::track::expand_command(args);
  } catch (const murk::scene::SceneError& e) {
    std::cerr << e.report();
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "murk-track " << command << ": " << e.what() << '\n';
    return 1;
  }
  std::cerr << "murk-track: unknown command '" << command << "'\n";
  usage(std::cerr);
  return 2;
}
