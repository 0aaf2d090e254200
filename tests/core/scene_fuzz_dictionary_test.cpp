// The scene fuzzer's dictionary (tests/data/fuzz/scene.dict) must name every key
// the shipped scenes and renders use, or the fuzzer spends its inputs guessing
// spellings. It must also be a dictionary libFuzzer reads: name="value" lines.

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "murk/core/scene/map_reader.h"
#include "murk/core/scene/yaml_document.h"

namespace murk::scene {
namespace {

std::set<std::string> dictionary_values() {
  std::ifstream in(std::string(MURK_SOURCE_DIR) + "/tests/data/fuzz/scene.dict");
  EXPECT_TRUE(in) << "tests/data/fuzz/scene.dict is missing";
  const std::regex entry(R"re(^[A-Za-z0-9_]+="(.*)"$)re");
  std::set<std::string> values;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (line.empty() || line[0] == '#') continue;
    std::smatch m;
    EXPECT_TRUE(std::regex_match(line, m, entry)) << "scene.dict line " << n << " is not name=\"value\": " << line;
    if (!m.empty()) values.insert(m[1].str());
  }
  return values;
}

void collect_keys(const Node& n, std::set<std::string>& keys) {
  if (n.is_map()) {
    for (const auto& e : n.entries()) {
      keys.insert(e.key);
      collect_keys(e.value, keys);
    }
  } else if (n.is_sequence()) {
    for (const auto& item : n.items()) collect_keys(item, keys);
  }
}

TEST(SceneFuzzDictionary, NamesEveryKeyOfTheShippedScenes) {
  const std::set<std::string> values = dictionary_values();
  ASSERT_GT(values.size(), 100u) << "the dictionary lost its keys";
  int files = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(std::string(MURK_SOURCE_DIR) + "/scenes")) {
    // Campaign files are read by murk-campaign, not the scene schema; their renders are.
    const std::string name = e.path().filename().string();
    const bool campaign = e.path().parent_path().filename() == "campaigns";
    if (e.path().extension() != ".yaml" || (campaign && name.find(".render.") == std::string::npos)) continue;
    ++files;
    std::set<std::string> keys;
    collect_keys(parse_yaml(read_text_file(e.path().string(), "scene"), e.path().string()), keys);
    for (const auto& k : keys)
      EXPECT_TRUE(values.count(k + ": ")) << e.path().filename() << " uses key \"" << k
                                           << "\", which tests/data/fuzz/scene.dict does not name";
  }
  EXPECT_GE(files, 5) << "scenes/ should hold the example scenes";
}

}  // namespace
}  // namespace murk::scene
