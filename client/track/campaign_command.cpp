// murk-track expand: a campaign's sequences as scene, render and label files;
// murk-track campaign: the campaign run against the server(s).

#include <filesystem>
#include <fstream>
#include <iostream>

#include "murk/client/evaluation/campaign.h"
#include "murk/client/track/commands.h"

namespace murk::track {

namespace fs = std::filesystem;

namespace {

void write(const fs::path& p, const std::string& text) {
  std::ofstream os(p);
  os << text;
  if (!os) throw std::runtime_error(p.string() + ": cannot write");
}

std::string labels_yaml(const evaluation::SequenceLabels& l) {
  auto q = [](const std::string& s) { return "\"" + s + "\""; };
  std::string y = "scene: " + q(l.scene) + "\nwater: " + q(l.water) + "\ntrajectory: " + q(l.trajectory) +
                  "\nlights: " + q(l.lights) + "\nnoise: " + q(l.noise) + "\n";
  if (l.altitude_m) y += "altitude_m: " + std::to_string(*l.altitude_m) + "\n";
  return y;
}

}  // namespace

int expand_command(const Args& args) {
  std::string campaign_path, out_dir;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "-o" && i + 1 < args.size()) out_dir = args[++i];
    else if (campaign_path.empty() && !args[i].empty() && args[i][0] != '-') campaign_path = args[i];
    else {
      std::cerr << "murk-track expand: unexpected argument '" << args[i] << "'\n";
      return 2;
    }
  }
  if (campaign_path.empty()) {
    std::cerr << "usage: murk-track expand CAMPAIGN.yaml [-o DIR]\n";
    return 2;
  }
  const auto campaign = evaluation::load_campaign_file(campaign_path);
  const auto seqs = evaluation::expand_campaign(campaign);
  std::cout << campaign.name << ": " << seqs.size() << " sequences\n";
  for (const auto& s : seqs) {
    std::cout << "  " << s.name << '\n';
    if (out_dir.empty()) continue;
    const fs::path dir = fs::path(out_dir) / s.name;
    fs::create_directories(dir);
    write(dir / "scene.yaml", "# " + s.name + ": made by murk-track expand from " + s.scene_path + "\n" + s.scene_yaml);
    write(dir / "render.yaml", "# " + s.name + ": made by murk-track expand from " + s.render_path + "\n" + s.render_yaml);
    write(dir / "labels.yaml", labels_yaml(s.labels));
  }
  if (!out_dir.empty())
    std::cout << "each folder of " << out_dir << " has scene.yaml, render.yaml and labels.yaml:\n"
              << "  murk solve DIR/scene.yaml -o DIR/volume.murkvol && murk render DIR/volume.murkvol "
                 "--trajectory DIR/render.yaml -o DIR\n"
              << "then murk-track offline " << out_dir << "/* -o REPORT\n";
  return 0;
}

int campaign_command(const Args& args) {
  if (args.empty() || args[0].empty() || args[0][0] == '-') {
    std::cerr << "usage: murk-track campaign CAMPAIGN.yaml [-o REPORT_DIR] [--server HOST:PORT]...\n";
    return 2;
  }
  // Check the whole campaign before anything is requested.
  const auto campaign = evaluation::load_campaign_file(args[0]);
  const auto seqs = evaluation::expand_campaign(campaign);
#ifdef MURK_HAVE_SERVICE_CLIENT
  return run_campaign(campaign, seqs, Args(args.begin() + 1, args.end()));
#else
  std::cerr << "murk-track campaign: " << campaign.name << " has " << seqs.size()
            << " sequences, but this murk-track was built without the service client (client/service), which "
               "requests frames from the server; without a server, `murk-track expand "
            << args[0] << " -o DIR` writes each sequence's scene and render files for murk solve / murk render, "
                          "and `murk-track offline` evaluates the frames\n";
  return 1;
#endif
}

}  // namespace murk::track
