// The stages' dependency graph as the sources draw it: src/CMakeLists.txt lists the
// stages in order, each may use only stages before it, and each stage's CMake links
// exactly the stages its files include. An include pointing down the list (a stage
// reaching for a later one) or a link nobody includes fails here.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

const fs::path kSource = fs::path(OMOKAGE_SOURCE_DIR) / "src";

std::string ReadText(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The stages in build order, from src/CMakeLists.txt's foreach(stage ...).
std::vector<std::string> StageOrder() {
  const std::string text = ReadText(kSource / "CMakeLists.txt");
  std::smatch match;
  if (!std::regex_search(text, match, std::regex(R"(foreach\(stage([^)]*)\))"))) return {};
  std::istringstream words(match[1].str());
  std::vector<std::string> stages;
  for (std::string word; words >> word;) stages.push_back(word);
  return stages;
}

// The stages that `stage`'s own files include ("other/x.h"), itself left out.
std::set<std::string> IncludedStages(const std::string& stage, const std::set<std::string>& all) {
  static const std::regex include(R"re(#include\s+"([a-z_]+)/)re");
  std::set<std::string> used;
  for (const fs::directory_entry& file : fs::directory_iterator(kSource / stage)) {
    const std::string ext = file.path().extension().string();
    if (ext != ".h" && ext != ".cpp") continue;
    const std::string text = ReadText(file.path());
    for (std::sregex_iterator it(text.begin(), text.end(), include), end; it != end; ++it) {
      const std::string target = (*it)[1].str();
      if (target != stage && all.count(target)) used.insert(target);
    }
  }
  return used;
}

// The stages `stage`'s library links (omokage_NAME in its target_link_libraries).
std::set<std::string> LinkedStages(const std::string& stage) {
  const std::string text = ReadText(kSource / stage / "CMakeLists.txt");
  std::smatch match;
  const std::regex links("target_link_libraries\\(omokage_" + stage + R"(\s([^)]*)\))");
  if (!std::regex_search(text, match, links)) return {};
  static const std::regex library(R"(omokage_([a-z_]+))");
  std::set<std::string> linked;
  const std::string list = match[1].str();
  for (std::sregex_iterator it(list.begin(), list.end(), library), end; it != end; ++it) {
    linked.insert((*it)[1].str());
  }
  return linked;
}

std::string Joined(const std::set<std::string>& names) {
  std::string out;
  for (const std::string& name : names) out += (out.empty() ? "" : " ") + name;
  return out.empty() ? "(none)" : out;
}

TEST(StageGraph, EveryStageFolderIsInTheOrderedList) {
  const std::vector<std::string> order = StageOrder();
  ASSERT_GE(order.size(), 5u) << "src/CMakeLists.txt has no foreach(stage ...) list";
  const std::set<std::string> listed(order.begin(), order.end());
  for (const fs::directory_entry& entry : fs::directory_iterator(kSource)) {
    if (!entry.is_directory()) continue;
    EXPECT_TRUE(listed.count(entry.path().filename().string()))
        << entry.path().filename() << " is a folder of src/ but not a stage in src/CMakeLists.txt";
  }
}

TEST(StageGraph, IncludesPointOnlyToEarlierStages) {
  const std::vector<std::string> order = StageOrder();
  std::map<std::string, size_t> rank;
  for (size_t i = 0; i < order.size(); ++i) rank[order[i]] = i;
  const std::set<std::string> all(order.begin(), order.end());
  for (const std::string& stage : order) {
    for (const std::string& used : IncludedStages(stage, all)) {
      EXPECT_LT(rank[used], rank[stage])
          << "src/" << stage << " includes " << used << "/, which comes after it";
    }
  }
}

TEST(StageGraph, EachStageLinksExactlyTheStagesItIncludes) {
  const std::vector<std::string> order = StageOrder();
  const std::set<std::string> all(order.begin(), order.end());
  for (const std::string& stage : order) {
    const std::set<std::string> used = IncludedStages(stage, all);
    const std::set<std::string> linked = LinkedStages(stage);
    EXPECT_EQ(Joined(used), Joined(linked))
        << "src/" << stage << "/CMakeLists.txt should link the stages its files include";
  }
}

}  // namespace
