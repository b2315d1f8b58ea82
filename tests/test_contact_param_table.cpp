// The table of the contact parameters (kernels/contact_param_table.hpp) drives every list of
// them: each test walks the table and checks that one list holds each of its rows, so that a
// member the batch's comparison, the scene's mapping or the golden data misses fails here.
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "golden/contact_golden_file.hpp"
#include "host/scene/scene.hpp"

namespace cohdem {
namespace {

const std::string kProgram = "[program]\nP_star = 0.01\n";  // the one required table

std::vector<ContactParamRow> rows() {
  std::vector<ContactParamRow> r;
  for_each_contact_param([&](const ContactParamRow& row) { r.push_back(row); });
  return r;
}

TEST(ContactParamTable, NamesAndKeysAreUnique) {
  std::set<std::string> names, keys;
  for (const ContactParamRow& row : rows()) {
    EXPECT_TRUE(names.insert(row.name).second) << row.name;
    EXPECT_TRUE(keys.insert(row.scene_key).second) << row.scene_key;
  }
}

// Samples that compare equal share the first one's parameters in a batch: two laws that differ
// in any one member must not.
TEST(ContactParamTable, EqualityComparesEveryMember) {
  const ContactParams a;
  for (const ContactParamRow& row : rows()) {
    ContactParams b = a;
    b.*row.value += 0.5;
    EXPECT_FALSE(a == b) << row.name << " is not compared: batched samples would share it";
    EXPECT_TRUE(a != b) << row.name;
  }
  EXPECT_TRUE(a == ContactParams{});
}

// A value in range for each row's scene key, unlike the scene's default.
const std::map<std::string, double> kSceneValues = {
    {"material.K_N", 1.25e5},
    {"material.K_T", 5e4},
    {"material.K_R", 12.0},
    {"material.mu", 0.4},
    {"material.mu_R", 0.004},
    {"material.e_N", 0.1},
    {"material.tangential_damping", 0.1},
    {"material.rolling_damping", 0.2},
    {"material.F0", 1.5},
    {"material.D0", 2e-3},
};

// Each key, given alone, reaches its member: as given where the row copies it.
TEST(ContactParamTable, SceneSetsEveryMemberFromItsKey) {
  const ContactParams defaults = parse_scene(kProgram, "defaults.toml").contact_params();
  for (const ContactParamRow& row : rows()) {
    const std::string key = row.scene_key;
    const auto value = kSceneValues.find(key);
    ASSERT_NE(value, kSceneValues.end()) << "no test value for " << key << " (row " << row.name << ")";
    const std::size_t dot = key.find('.');
    ASSERT_NE(dot, std::string::npos) << key;
    std::ostringstream text;
    text.precision(17);
    text << "[" << key.substr(0, dot) << "]\n" << key.substr(dot + 1) << " = " << value->second << "\n" << kProgram;
    const ContactParams p = parse_scene(text.str(), "one_key.toml").contact_params();
    EXPECT_NE(p.*row.value, defaults.*row.value) << key << " does not set " << row.name;
    if (!row.derived) {
      EXPECT_EQ(p.*row.value, value->second) << key << " is not copied to " << row.name;
    }
  }
}

// The golden data gives every parameter, and nothing else, in each case.
TEST(ContactParamTable, GoldenFileNamesEveryMember) {
  std::set<std::string> names;
  for (const ContactParamRow& row : rows()) names.insert(row.name);
  const std::vector<test::GoldenCase> cases = test::read_contact_golden(COHDEM_CONTACT_GOLDEN);
  ASSERT_FALSE(cases.empty());
  for (const test::GoldenCase& c : cases) {
    std::set<std::string> given;
    for (const auto& [name, value] : c.params) given.insert(name);
    EXPECT_EQ(given, names) << c.name;
    const ContactParams p = c.contact_params();
    for (const ContactParamRow& row : rows()) EXPECT_EQ(p.*row.value, c.param(row.name)) << c.name << " " << row.name;
  }
}

}  // namespace
}  // namespace cohdem
