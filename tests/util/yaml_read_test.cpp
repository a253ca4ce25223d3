// The one strict YAML reader of timelines, speech lines and actor manifests.
#include "util/yaml_read.h"

#include <gtest/gtest.h>

#include <string>

#include "util/error.h"

namespace omokage {
namespace {

// The message of the InputError `read` throws, with its location.
template <typename Read>
std::string ErrorOf(Read read) {
  try {
    read();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(YamlRead, BadSyntaxAndRepeatedKeysAreLocated) {
  EXPECT_NE(ErrorOf([] { ParseYaml("a: [1, 2\n", "f.yaml"); }).find("f.yaml:"), std::string::npos);
  EXPECT_NE(ErrorOf([] { ParseYaml("a: [1, 2\n", "f.yaml"); }).find("not valid YAML"),
            std::string::npos);
  const std::string twice = ErrorOf([] { ParseYaml("a: 1\na: 2\n", "f.yaml"); });
  EXPECT_NE(twice.find("f.yaml:2"), std::string::npos) << twice;
}

TEST(YamlRead, WholeNumbersSayTheirRange) {
  const YamlReader yaml("f.yaml");
  const YAML::Node doc = ParseYaml("a: 3\nb: 2.5\nc: 99\nd: x\n", "f.yaml");
  EXPECT_EQ(yaml.Integer(doc["a"], "a", 0, 10), 3);
  for (const char* key : {"b", "c", "d"}) {
    const std::string what = ErrorOf([&] { yaml.Integer(doc[key], key, 0, 10); });
    EXPECT_NE(what.find(std::string(key) + " must be a whole number from 0 to 10, got"),
              std::string::npos)
        << what;
  }
}

TEST(YamlRead, NumbersRefuseNanByName) {
  const YamlReader yaml("f.yaml");
  const YAML::Node doc = ParseYaml("a: .nan\nb: -.5\n", "f.yaml");
  EXPECT_NE(ErrorOf([&] { yaml.Number(doc["a"], "a", -1, 1); }).find("a is NaN"),
            std::string::npos);
  EXPECT_EQ(yaml.Number(doc["b"], "b", -1, 1), -0.5);
}

TEST(YamlRead, KeysSuggestTheKnownOneAndRequiredNamesAnExample) {
  const YamlReader yaml("f.yaml");
  const YAML::Node doc = ParseYaml("{nmae: x}\n", "f.yaml");
  const std::string unknown = ErrorOf([&] { yaml.Keys(doc, "the map", {"name", "size"}); });
  EXPECT_NE(unknown.find("unknown key 'nmae' in the map; did you mean 'name'? (known keys: "
                         "name, size)"),
            std::string::npos)
      << unknown;
  const YAML::Node ok = ParseYaml("{name: x}\n", "f.yaml");
  const auto keys = yaml.Keys(ok, "the map", {"name", "size"});
  EXPECT_EQ(yaml.Required(ok, keys, "name", "name: N").Scalar(), "x");
  EXPECT_NE(ErrorOf([&] { yaml.Required(ok, keys, "size", "size: 3"); }).find("add 'size: 3'"),
            std::string::npos);
}

}  // namespace
}  // namespace omokage
