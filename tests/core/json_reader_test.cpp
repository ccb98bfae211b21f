// core/json_reader.hpp: the one reader of outside JSON files names the
// origin, the field's path and the value in every message.
#include "../../core/json_reader.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <string>

#include "../../core/errors.hpp"
#include "../support/config_error.hpp"

namespace optbench {
namespace {

using nlohmann::json;
using testing::config_error_of;

const json document = json::parse(R"({"name": "x", "n": 3, "f": 2.5, "list": [1, "two"],
                                      "nested": {"a": {"b": true}}, "none": null})");

TEST(JsonReader, MessagesNameOriginPathAndValue) {
  const JsonReader root(document, "demo file 'd.json'", "demo");
  EXPECT_EQ(config_error_of([&] { (void)root.at("list")[1].finite_number(); }),
            "demo file 'd.json': demo.list[1] must be a number, got \"two\"");
  EXPECT_EQ(config_error_of([&] { (void)root.at("nested").at("a").at("c"); }),
            "demo file 'd.json': demo.nested.a.c is required but missing");
  EXPECT_EQ(config_error_of([&] { (void)root.at("f").integer(0, 10); }),
            "demo file 'd.json': demo.f must be an integer, got number 2.5");
  EXPECT_EQ(config_error_of([&] { (void)root.at("n").integer(4, 10); }),
            "demo file 'd.json': demo.n = 3 is out of range [4, 10]");
  EXPECT_EQ(config_error_of([&] { (void)root.at("n").string(); }),
            "demo file 'd.json': demo.n must be a string, got integer 3");
  EXPECT_EQ(config_error_of([&] { (void)root.at("name").object(); }),
            "demo file 'd.json': demo.name must be an object, got string \"x\"");
  EXPECT_EQ(config_error_of([&] { (void)root.at("nested").array(false); }),
            "demo file 'd.json': demo.nested must be an array, got {\"a\":{\"b\":true}}");
  // Without an origin the message starts at the path (callers add theirs).
  EXPECT_EQ(config_error_of([&] { JsonReader(document, "", "demo").fail(": bad"); }), "demo: bad");
}

TEST(JsonReader, OnlyKeysNamesTheUnknownKeyAndTheAllowedOnes) {
  const JsonReader root(document, "", "demo");
  EXPECT_EQ(config_error_of([&] {
              root.only_keys({"name", "n"});
            }),
            "demo: unknown key 'f' (allowed: name, n)");
  EXPECT_EQ(config_error_of([&] {
              root.only_keys({"name", "n", "f", "list", "nested", "none"});
            }),
            "(no ConfigError)");
  json with_metadata = {{"$schema", "s"}, {"_comment", "c"}, {"n", 1}};
  const JsonReader meta(with_metadata, "", "demo");
  EXPECT_EQ(config_error_of([&] { meta.only_keys({"n"}, true); }), "(no ConfigError)");
  EXPECT_NE(config_error_of([&] { meta.only_keys({"n"}); }).find("unknown key '$schema'"),
            std::string::npos);
}

TEST(JsonReader, ReadsValuesAndOptionalMembers) {
  const JsonReader root(document, "", "demo");
  EXPECT_EQ(root.at("name").string(), "x");
  EXPECT_EQ(root.at("n").integer(0, 10), 3);
  EXPECT_EQ(root.at("f").finite_number(), 2.5);
  EXPECT_EQ(root.at("list").array(true), 2u);
  EXPECT_FALSE(root.find("missing"));
  EXPECT_TRUE(root.find("none"));
  EXPECT_FALSE(root.find("none", true));
  ASSERT_TRUE(root.find("nested"));
  EXPECT_EQ(root.find("nested")->at("a").path(), "demo.nested.a");
  const auto members = root.at("nested").members();
  ASSERT_EQ(members.size(), 1u);
  EXPECT_EQ(members[0].second.path(), "demo.nested.a");
}

// Keys from the file are cut short in messages: a 1 MB key stays a short line.
TEST(JsonReader, LongKeysAndValuesAreQuotedShort) {
  const json big = {{std::string(1'000'000, 'k'), std::string(1'000'000, 'v')}};
  const JsonReader root(big, "o", "demo");
  EXPECT_LT(config_error_of([&] { root.only_keys({}); }).size(), 600u);
  EXPECT_LT(config_error_of([&] { (void)root.members()[0].second.integer(0, 1); }).size(), 600u);
}

}  // namespace
}  // namespace optbench
